# spudlab: the Qt Widgets desktop application. The window's classes live in the static
# library spudlab_gui so that the GUI tests drive the same objects as the executable.
# AUTOMOC is switched on for these two targets only (the core stays Qt-free).
find_package(Qt6 REQUIRED COMPONENTS Widgets)
file(GLOB _gui_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
list(REMOVE_ITEM _gui_srcs "${CMAKE_CURRENT_SOURCE_DIR}/main.cpp")
add_library(spudlab_gui STATIC ${_gui_srcs})
set_target_properties(spudlab_gui PROPERTIES AUTOMOC ON)
target_include_directories(spudlab_gui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spudlab_gui PUBLIC Qt6::Widgets spudlab_plot spudlab_report spudlab_calibration spudlab_core spudlab_acquisition)
target_compile_definitions(spudlab_gui PUBLIC SPUDLAB_RESOURCE_DIR="${SPUDLAB_RESOURCE_DIR}")
add_executable(spudlab main.cpp)
set_target_properties(spudlab PROPERTIES AUTOMOC ON)
target_link_libraries(spudlab PRIVATE spudlab_gui)
