spudlab_test(acquisition_scope_test
  SOURCES realdata_import_test.cpp plain_and_quirks_test.cpp bad_input_test.cpp round_trip_test.cpp
          channel_map_test.cpp
  LIBS spudlab_acquisition spudlab_core
  LABELS acquisition)
spudlab_test(acquisition_scope_cli_test
  SOURCES scope_cli_test.cpp
  LIBS spudlab_acquisition spudlab_core nlohmann_json::nlohmann_json
  LABELS acquisition)
add_dependencies(acquisition_scope_cli_test spudlab-cli)
