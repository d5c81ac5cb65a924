# Front ends. spudlab_plot (QtGui only: QPainter into QImage/QPdfWriter) is shared by the
# headless spudlab-cli and the Qt Widgets application, so a plot drawn by the CLI and in
# a window comes from the same code.
find_package(Qt6 REQUIRED COMPONENTS Gui)
add_subdirectory(plot)
add_subdirectory(report)
add_subdirectory(cli)
option(SPUDLAB_BUILD_GUI "Build the Qt Widgets desktop application (spudlab)" ON)
if(SPUDLAB_BUILD_GUI)
  add_subdirectory(gui)
endif()
