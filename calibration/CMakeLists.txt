# Static-test and impact-test fits, model updating (Ceres; no Qt).
spudlab_library(spudlab_calibration ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spudlab_calibration PUBLIC spudlab_core spudlab_acquisition Ceres::ceres)
spudlab_hot_kernels(diagnosis/instrument_residual.cpp)
