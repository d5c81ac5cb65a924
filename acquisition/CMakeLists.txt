# Instrument side: oscilloscope CSV import, channel map, excitation signals (no Qt).
spudlab_library(spudlab_acquisition ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spudlab_acquisition PUBLIC spudlab_core PkgConfig::SNDFILE)
