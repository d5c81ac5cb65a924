# spudlab_library(NAME DIR): a library made of every .cpp below DIR.
# Globbing with CONFIGURE_DEPENDS lets each sub-area (e.g. acquisition/scope,
# acquisition/excitation) grow its own files without touching a shared list.
function(spudlab_library name dir)
  file(GLOB_RECURSE _srcs CONFIGURE_DEPENDS "${dir}/*.cpp")
  add_library(${name} STATIC ${_srcs})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PUBLIC SPUDLAB_VERSION="${PROJECT_VERSION}")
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
