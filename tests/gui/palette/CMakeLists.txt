# The light and dark palettes: every status colour readable on each (WCAG contrast), and
# the pages' error text following the active palette (Qt Test, offscreen).
spudlab_gui_test(gui_palette_test SOURCES palette_test.cpp LABEL palette TIMEOUT 120)
