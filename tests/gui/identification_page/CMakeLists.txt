# Qt Test: the Identification page driven offscreen on the demo campaign session.
if(NOT SPUDLAB_BUILD_GUI)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Widgets Test)
add_executable(gui_identification_page_test identification_page_test.cpp)
set_target_properties(gui_identification_page_test PROPERTIES AUTOMOC ON)
target_link_libraries(gui_identification_page_test PRIVATE spudlab_gui Qt6::Test spudlab_testsupport)
target_include_directories(gui_identification_page_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_test(NAME gui_identification_page_test COMMAND gui_identification_page_test)
set_tests_properties(gui_identification_page_test PROPERTIES LABELS "gui;identification_page" TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
