# Qt Test: the main window driven offscreen (only with the desktop application built).
if(NOT SPUDLAB_BUILD_GUI)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Widgets Test)
add_executable(gui_window_test main_window_test.cpp)
set_target_properties(gui_window_test PROPERTIES AUTOMOC ON)
target_link_libraries(gui_window_test PRIVATE spudlab_gui Qt6::Test spudlab_testsupport)
target_include_directories(gui_window_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(gui_window_test spudlab-cli)  # the Campaign page runs it
add_test(NAME gui_window_test COMMAND gui_window_test)
set_tests_properties(gui_window_test PROPERTIES LABELS "gui;window" TIMEOUT 400
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
