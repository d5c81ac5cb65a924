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
  # Lists must reach set_tests_properties as one argument each: escape their ';'.
  string(REPLACE ";" "\\;" _labels "${T_LABELS}")
  string(REPLACE ";" "\\;" _env "${T_ENV}")
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${_labels}" ENVIRONMENT "${_env}")
endfunction()
