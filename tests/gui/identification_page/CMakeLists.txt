# Qt Test: the Identification page driven offscreen on the demo campaign session.
spudlab_gui_test(gui_identification_page_test SOURCES identification_page_test.cpp LABEL identification_page TIMEOUT 300)
