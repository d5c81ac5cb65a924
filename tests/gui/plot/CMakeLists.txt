# One label only: with CMake 3.25, gtest_discover_tests splits a label list and the
# properties after it (ENVIRONMENT) are lost.
find_package(Qt6 REQUIRED COMPONENTS Gui)
spudlab_test(gui_plot_test SOURCES plot_render_test.cpp
  LIBS spudlab_plot spudlab_acquisition spudlab_core Qt6::Gui LABELS "gui" ENV "QT_QPA_PLATFORM=offscreen")
target_include_directories(gui_plot_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
