# Qt Test: the calibration page on the demo session, offscreen (only with the desktop
# application built).
if(NOT SPUDLAB_BUILD_GUI)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Widgets Test)
add_executable(gui_calibration_page_test calibration_page_test.cpp)
set_target_properties(gui_calibration_page_test PROPERTIES AUTOMOC ON)
target_link_libraries(gui_calibration_page_test PRIVATE spudlab_gui Qt6::Test spudlab_testsupport)
target_include_directories(gui_calibration_page_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(gui_calibration_page_test spudlab-cli)  # compared with the CLI's numbers
add_test(NAME gui_calibration_page_test COMMAND gui_calibration_page_test)
set_tests_properties(gui_calibration_page_test PROPERTIES LABELS "gui;calibration_page" TIMEOUT 600
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
