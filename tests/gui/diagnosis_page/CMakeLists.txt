# Qt Test: the diagnosis page on the demo session, offscreen (only with the desktop
# application built).
if(NOT SPUDLAB_BUILD_GUI)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Widgets Test)
add_executable(gui_diagnosis_page_test diagnosis_page_test.cpp)
set_target_properties(gui_diagnosis_page_test PROPERTIES AUTOMOC ON)
target_link_libraries(gui_diagnosis_page_test PRIVATE spudlab_gui Qt6::Test spudlab_testsupport)
target_include_directories(gui_diagnosis_page_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_dependencies(gui_diagnosis_page_test spudlab-cli)  # compared with `spudlab-cli diagnose --json`
add_test(NAME gui_diagnosis_page_test COMMAND gui_diagnosis_page_test)
set_tests_properties(gui_diagnosis_page_test PROPERTIES LABELS "gui;diagnosis_page" TIMEOUT 600
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
