# spudlab_plot: plots drawn with QPainter (no plotting library, no Qt Widgets), rendered
# to QImage/PNG and PDF offscreen and painted by the GUI's widgets alike.
file(GLOB _plot_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(spudlab_plot STATIC ${_plot_srcs})
target_include_directories(spudlab_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spudlab_plot PUBLIC Qt6::Gui spudlab_core spudlab_acquisition)
