# Qt Test: the calibration page on the demo session (compared with the CLI's numbers).
spudlab_gui_test(gui_calibration_page_test SOURCES calibration_page_test.cpp LABEL calibration_page TIMEOUT 1500 NEEDS_CLI)
