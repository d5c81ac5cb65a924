# The bad-input corpus of issue 10 (tests/data/bad/, one quirk per file): every file
# through its reader with the exact message, and through spudlab-cli (non-zero exit).
spudlab_test(reliability_bad_input_test
  SOURCES bad_input_test.cpp
  LIBS spudlab_vlab spudlab_calibration spudlab_acquisition spudlab_core
  LABELS reliability)
add_dependencies(reliability_bad_input_test spudlab-cli)
