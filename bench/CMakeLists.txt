# Google Benchmark suite (run on Release builds). Each bench_*.cpp is one area's benchmarks.
file(GLOB _benches CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
if(_benches)
  add_executable(spudlab-bench ${_benches})
  target_link_libraries(spudlab-bench PRIVATE spudlab_core spudlab_acquisition spudlab_calibration benchmark::benchmark_main)
endif()

# The prototype numerical study (thesis chapter 3; a study of minutes, not a benchmark).
add_executable(spudlab-prototype-study prototype_study.cpp)
target_link_libraries(spudlab-prototype-study PRIVATE spudlab_core)

# Regenerates core/dsp/fft_wisdom.inc (the time-domain objective's tuned FFT plans).
add_executable(spudlab-fft-wisdom fft_wisdom.cpp)
target_link_libraries(spudlab-fft-wisdom PRIVATE PkgConfig::FFTW3)
