# Excitation signals: options and refusals, generators and spectra, WAV files, CLI.
set(_libs spudlab_acquisition PkgConfig::SNDFILE)
spudlab_test(acq_excitation_test
  SOURCES options_test.cpp spectrum_test.cpp signals_test.cpp wav_file_test.cpp psd_profile_test.cpp
  LIBS ${_libs} LABELS acquisition)
# The CLI round trip runs the built spudlab-cli, so it is its own executable: the
# library tests above still build when another command breaks the CLI.
spudlab_test(acq_excitation_cli_test SOURCES cli_test.cpp LIBS ${_libs} nlohmann_json::nlohmann_json
  LABELS acquisition)
add_dependencies(acq_excitation_cli_test spudlab-cli)
