spudlab_test(calibration_cli_test SOURCES calibrate_cli_test.cpp
  LIBS spudlab_core LABELS calibration)
