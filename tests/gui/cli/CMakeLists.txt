# One label only: with CMake 3.25, gtest_discover_tests splits a label list and the
# properties after it (ENVIRONMENT) are lost.
find_package(Qt6 REQUIRED COMPONENTS Gui)
spudlab_test(gui_cli_plot_test SOURCES cli_plot_test.cpp
  LIBS Qt6::Gui LABELS "gui" ENV "QT_QPA_PLATFORM=offscreen")
target_include_directories(gui_cli_plot_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(gui_cli_plot_test spudlab-cli)
