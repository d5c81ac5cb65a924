# libFuzzer targets (issue 10), built only with -DSPUDLAB_FUZZ=ON (clang): the top-level
# CMakeLists adds this folder; the test glob in tests/CMakeLists.txt skips it.
# With SPUDLAB_FUZZ every source is compiled with -fsanitize=fuzzer-no-link,address,undefined;
# these executables link with -fsanitize=fuzzer,address,undefined (libFuzzer's main).
#
# The targets link spudlab_fuzz_readers: the reader sources and what they call, compiled
# from the library folders, so that the fuzz build (CI, 2 cores) does not compile the
# analyses, identification and Ceres code the readers never reach. A reader that gains a
# dependency shows up here as a link error: add its source to the list.
# Run: build-fuzz/tests/fuzz/fuzz_scope_csv -max_total_time=60 NEW_CORPUS_DIR SEED_DIRS...
# (scripts/reliability.sh does it for every target with the seed folders listed below).
function(spudlab_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SPUDLAB_FUZZ_ENTRY)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(spudlab_fuzz ${name})
endfunction()

add_custom_target(spudlab_fuzz)
set(_src ${PROJECT_SOURCE_DIR})
file(GLOB _scope_srcs CONFIGURE_DEPENDS ${_src}/acquisition/scope/*.cpp)
add_library(spudlab_fuzz_readers STATIC
  ${_scope_srcs}
  ${_src}/acquisition/excitation/wav_file.cpp
  ${_src}/acquisition/excitation/wav_report.cpp
  ${_src}/acquisition/excitation/signal_stats.cpp
  ${_src}/acquisition/excitation/excitation_options.cpp
  ${_src}/calibration/static/csv_table.cpp
  ${_src}/calibration/static/springs_csv.cpp
  ${_src}/calibration/static/legs_csv.cpp
  ${_src}/core/util/atomic_file.cpp
  ${_src}/core/session/json_fields.cpp
  ${_src}/core/session/rig_json.cpp
  ${_src}/core/session/session_json.cpp
  ${_src}/core/model/rig.cpp
  ${_src}/core/model/builtin_rigs.cpp
  ${_src}/core/model/frame_model.cpp
  ${_src}/core/model/beam_element.cpp
  ${_src}/core/model/damping.cpp
  ${_src}/core/analysis/modal.cpp
  ${_src}/core/dsp/fft.cpp
  ${_src}/core/dsp/welch.cpp
  ${_src}/core/dsp/windows.cpp
  ${_src}/tools/virtual_lab/vlab_case.cpp)
target_include_directories(spudlab_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(spudlab_fuzz_readers PUBLIC SPUDLAB_VERSION="${PROJECT_VERSION}" EIGEN_MPL2_ONLY)
target_link_libraries(spudlab_fuzz_readers PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PkgConfig::FFTW3
                                                  PkgConfig::SNDFILE Threads::Threads)
spudlab_fuzzer(fuzz_scope_csv fuzz_scope_csv.cpp spudlab_fuzz_readers)
spudlab_fuzzer(fuzz_session_json fuzz_session_json.cpp spudlab_fuzz_readers)
spudlab_fuzzer(fuzz_static_tables fuzz_static_tables.cpp spudlab_fuzz_readers)
spudlab_fuzzer(fuzz_wav fuzz_wav.cpp spudlab_fuzz_readers)
spudlab_fuzzer(fuzz_vlab_case fuzz_vlab_case.cpp spudlab_fuzz_readers)
