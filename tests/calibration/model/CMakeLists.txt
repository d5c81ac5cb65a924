spudlab_test(calibration_model_test SOURCES model_calibration_test.cpp
  LIBS spudlab_calibration LABELS calibration)
spudlab_test(calibration_model_cli_test SOURCES calibrate_model_cli_test.cpp
  LIBS spudlab_calibration LABELS "calibration;cli")
add_dependencies(calibration_model_cli_test spudlab-cli)
