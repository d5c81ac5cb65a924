# spudlab-cli: the headless front end. Each subcommand lives in commands/<name>.cpp
# and registers itself (see command_registry.h), so areas add commands without
# editing a shared dispatch table.
file(GLOB _cmds CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp")
# Commands reach each other's helpers (session_source.h) through the project root.
add_library(spudlab_cli_support STATIC command_registry.cpp cli_args.cpp)
target_link_libraries(spudlab_cli_support PUBLIC spudlab_core)
target_include_directories(spudlab_cli_support PUBLIC ${PROJECT_SOURCE_DIR})
add_executable(spudlab-cli main.cpp ${_cmds})
target_link_libraries(spudlab-cli PRIVATE spudlab_cli_support spudlab_core spudlab_acquisition spudlab_calibration spudlab_plot spudlab_report spudlab_vlab)
target_compile_definitions(spudlab-cli PRIVATE SPUDLAB_RESOURCE_DIR="${SPUDLAB_RESOURCE_DIR}")
