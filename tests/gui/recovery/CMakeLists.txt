# Crash recovery: a child SpudLab window autosaves an edit and is killed; the next window
# offers the edit back (Qt Test, offscreen).
if(NOT SPUDLAB_BUILD_GUI)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Widgets Test)
add_executable(gui_recovery_test recovery_test.cpp)
set_target_properties(gui_recovery_test PROPERTIES AUTOMOC ON)
target_link_libraries(gui_recovery_test PRIVATE spudlab_gui Qt6::Test spudlab_testsupport)
add_test(NAME gui_recovery_test COMMAND gui_recovery_test)
set_tests_properties(gui_recovery_test PROPERTIES LABELS "gui;recovery" TIMEOUT 120
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
