spudlab_test(calibration_diagnosis_test SOURCES instrument_residual_test.cpp effect_library_test.cpp diagnosis_numerics_test.cpp
  mode_pairing_test.cpp
  LIBS spudlab_calibration LABELS calibration)
spudlab_test(calibration_diagnose_cli_test SOURCES diagnose_cli_test.cpp
  LIBS spudlab_core LABELS calibration)
