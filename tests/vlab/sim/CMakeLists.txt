# Virtual lab (tools/virtual_lab): analytic references, PSD vs H S_F H^H, effects, the
# written session read back through the importer and channel map, the case library.
spudlab_test(vlab_test
  SOURCES analytic_test.cpp spectra_test.cpp effects_test.cpp session_test.cpp
  LIBS spudlab_vlab spudlab_calibration
  LABELS vlab)
target_compile_definitions(vlab_test PRIVATE SPUDLAB_VLAB_CASES="${CMAKE_CURRENT_SOURCE_DIR}/../cases")
set_tests_properties(${vlab_test_TESTS} PROPERTIES TIMEOUT 120)
