# Qt Test: the diagnosis page on the demo session (compared with `spudlab-cli diagnose --json`).
spudlab_gui_test(gui_diagnosis_page_test SOURCES diagnosis_page_test.cpp LABEL diagnosis_page TIMEOUT 1500 NEEDS_CLI)
