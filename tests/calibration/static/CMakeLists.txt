spudlab_test(calibration_static_test
  SOURCES distributions_test.cpp static_csv_test.cpp static_fit_test.cpp spring_calibration_test.cpp
          leg_calibration_test.cpp coverage_test.cpp
  LIBS spudlab_calibration LABELS calibration)
