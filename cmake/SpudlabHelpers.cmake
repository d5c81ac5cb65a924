# spudlab_library(NAME DIR): a library made of every .cpp below DIR.
# Globbing with CONFIGURE_DEPENDS lets each sub-area (e.g. acquisition/scope,
# acquisition/excitation) grow its own files without touching a shared list.
function(spudlab_library name dir)
  file(GLOB_RECURSE _srcs CONFIGURE_DEPENDS "${dir}/*.cpp")
  add_library(${name} STATIC ${_srcs})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PUBLIC SPUDLAB_VERSION="${PROJECT_VERSION}")
endfunction()

# spudlab_hot_kernels(FILE...): sources holding the identification's inner loops, compiled
# at -O3 in the default (RelWithDebInfo, -O2) build as in Release. GCC 12 vectorises at -O2
# only with its "very cheap" cost model, which rejects loops that need runtime alias checks
# or a scalar epilogue: at -O2 one frequency-domain identification of the demo's record F1
# took 7.3 s, at -O3 3.9 s, with the same fitness to the last bit. The sanitizer build
# (RelWithDebInfo at -O1) gets them at -O3 too: ASan instruments every access at any
# level, and the identification tests spend their time in these loops.
function(spudlab_hot_kernels)
  set_property(SOURCE ${ARGN} APPEND PROPERTY COMPILE_OPTIONS "$<$<CONFIG:RelWithDebInfo>:-O3>")
endfunction()

# spudlab_test(NAME SOURCES... [LIBS ...] [LABELS ...] [ENV ...]): one GoogleTest
# executable registered with CTest. Tests find data through SPUDLAB_* defines.
function(spudlab_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS;ENV" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} spudlab_testsupport GTest::gtest_main)
  include(GoogleTest)
  # gtest_discover_tests writes PROPERTIES into a generated script where a list value
  # splits into separate arguments (LABELS "a;b" loses every property after it), so each
  # test gets one label (its area) and at most one environment entry.
  list(LENGTH T_LABELS _nl)
  list(LENGTH T_ENV _ne)
  if(_nl GREATER 1 OR _ne GREATER 1)
    message(FATAL_ERROR "spudlab_test(${name}): give one LABELS value and at most one ENV entry")
  endif()
  set(_props LABELS "${T_LABELS}")
  if(T_ENV)
    list(APPEND _props ENVIRONMENT "${T_ENV}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${_props})
endfunction()

# A Qt Test executable of the desktop application, run offscreen:
#   spudlab_gui_test(name SOURCES ... LABEL leaf TIMEOUT s [NEEDS_CLI])
# Only with the desktop application built. NEEDS_CLI: the test runs or compares with
# spudlab-cli, which is built first. Tests include ../pixel_stats.h (tests/gui/).
function(spudlab_gui_test name)
  cmake_parse_arguments(T "NEEDS_CLI" "LABEL;TIMEOUT" "SOURCES" ${ARGN})
  if(NOT SPUDLAB_BUILD_GUI)
    return()
  endif()
  find_package(Qt6 REQUIRED COMPONENTS Widgets Test)
  add_executable(${name} ${T_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE spudlab_gui Qt6::Test spudlab_testsupport)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  if(T_NEEDS_CLI)
    add_dependencies(${name} spudlab-cli)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  # Qt Test's own watchdog (5 min per test function by default) follows the test's
  # timeout: the sanitizer build needs the time, a hang is still stopped.
  # COST: on a clean build CTest has no timings yet; the long page tests (10-25 min
  # timeouts, minutes under the sanitizer) start first instead of last in `ctest -j`.
  math(EXPR _ms "${T_TIMEOUT} * 1000")
  set_tests_properties(${name} PROPERTIES LABELS "gui;${T_LABEL}" TIMEOUT ${T_TIMEOUT} COST ${T_TIMEOUT}
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=${_ms}")
endfunction()
