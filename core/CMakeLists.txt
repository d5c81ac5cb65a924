# Qt-free structural core: model, analyses, DSP primitives, session I/O, identification.
spudlab_library(spudlab_core ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spudlab_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                                          PkgConfig::FFTW3 Threads::Threads Ceres::ceres)
# pagmo2 (the library optimisers of ga/global_search.cpp) is used by that one file only.
target_link_libraries(spudlab_core PRIVATE Pagmo::pagmo)
target_compile_definitions(spudlab_core PUBLIC EIGEN_MPL2_ONLY)
spudlab_hot_kernels(identification/objectives.cpp identification/reduced_substructure.cpp identification/rank_one_eigen.cpp)
