find_package(Qt6 REQUIRED COMPONENTS Gui)
spudlab_test(gui_plot_test SOURCES plot_render_test.cpp
  LIBS spudlab_plot spudlab_acquisition spudlab_core Qt6::Gui LABELS "gui;plot" ENV "QT_QPA_PLATFORM=offscreen")
target_include_directories(gui_plot_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
