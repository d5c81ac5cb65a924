# Shared test helpers (tolerance checks, data paths).
add_library(spudlab_testsupport INTERFACE)
target_include_directories(spudlab_testsupport INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(spudlab_testsupport INTERFACE
  SPUDLAB_RESOURCE_DIR="${SPUDLAB_RESOURCE_DIR}"
  SPUDLAB_SHARED_DIR="${SPUDLAB_SHARED_DIR}"
  SPUDLAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SPUDLAB_CLI="$<TARGET_FILE:spudlab-cli>")

# Every tests/<area>/[<sub>/]CMakeLists.txt is one area's tests (leaf folders only).
# SPUDLAB_TEST_AREAS (a regex on the folder below tests/, e.g. "^core") limits the build
# to some areas, for quick work on one of them on a small machine.
set(SPUDLAB_TEST_AREAS "" CACHE STRING "Regex selecting test folders below tests/ (empty: all)")
file(GLOB_RECURSE _areas CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt")
foreach(_f IN LISTS _areas)
  get_filename_component(_d "${_f}" DIRECTORY)
  file(RELATIVE_PATH _rel "${CMAKE_CURRENT_SOURCE_DIR}" "${_d}")
  # tests/fuzz holds libFuzzer targets, not GoogleTest: the top level adds it with SPUDLAB_FUZZ.
  if(_rel MATCHES "^fuzz(/|$)")
    continue()
  endif()
  if(SPUDLAB_TEST_AREAS AND NOT _rel MATCHES "${SPUDLAB_TEST_AREAS}")
    continue()
  endif()
  add_subdirectory("${_d}")
endforeach()
