# Regression tests of the fuzz findings (issue 10): every crash input in inputs/<target>/
# and every seed in tests/fuzz/corpus/<target>/ replayed through the fuzz targets' bodies
# (tests/fuzz/fuzz_*.cpp, compiled here without libFuzzer), plus the exact message each
# crash input now gives.
set(_fuzz ${PROJECT_SOURCE_DIR}/tests/fuzz)
spudlab_test(reliability_fuzz_regressions_test
  SOURCES fuzz_regressions_test.cpp ${_fuzz}/fuzz_scope_csv.cpp ${_fuzz}/fuzz_session_json.cpp
          ${_fuzz}/fuzz_static_tables.cpp ${_fuzz}/fuzz_wav.cpp ${_fuzz}/fuzz_vlab_case.cpp
  LIBS spudlab_vlab spudlab_calibration spudlab_acquisition spudlab_core
  LABELS reliability)
target_compile_definitions(reliability_fuzz_regressions_test PRIVATE
  SPUDLAB_FUZZ_CORPUS_DIR="${_fuzz}/corpus"
  SPUDLAB_FUZZ_REGRESSION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/inputs")
