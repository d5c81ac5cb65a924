spudlab_test(calibration_impact_test
  SOURCES peak_estimators_test.cpp hit_detection_test.cpp impact_analysis_test.cpp frf_test.cpp
  LIBS spudlab_calibration LABELS calibration)
