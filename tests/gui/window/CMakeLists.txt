# Qt Test: the main window driven offscreen (the Campaign page runs spudlab-cli).
spudlab_gui_test(gui_window_test SOURCES main_window_test.cpp LABEL window TIMEOUT 400 NEEDS_CLI)
