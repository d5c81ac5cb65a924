# Crash recovery: a child SpudLab window autosaves an edit and is killed; the next window
# offers the edit back (Qt Test, offscreen).
spudlab_gui_test(gui_recovery_test SOURCES recovery_test.cpp LABEL recovery TIMEOUT 120)
