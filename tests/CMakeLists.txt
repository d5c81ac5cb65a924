# Shared test helpers (tolerance checks, data paths).
add_library(spudlab_testsupport INTERFACE)
target_include_directories(spudlab_testsupport INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(spudlab_testsupport INTERFACE
  SPUDLAB_RESOURCE_DIR="${SPUDLAB_RESOURCE_DIR}"
  SPUDLAB_SHARED_DIR="${SPUDLAB_SHARED_DIR}"
  SPUDLAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SPUDLAB_CLI="$<TARGET_FILE:spudlab-cli>")

# Every tests/<area>/[<sub>/]CMakeLists.txt is one area's tests.
file(GLOB_RECURSE _areas CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt")
foreach(_f IN LISTS _areas)
  get_filename_component(_d "${_f}" DIRECTORY)
  add_subdirectory("${_d}")
endforeach()
