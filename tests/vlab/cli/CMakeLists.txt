# spudlab-cli vlab end to end: the written session reads back through the CLI, the truth
# lies outside it, the effect catalogue, and the refusals (broken case, non-empty folder).
spudlab_test(vlab_cli_test SOURCES vlab_cli_test.cpp
  LIBS spudlab_core LABELS vlab)
add_dependencies(vlab_cli_test spudlab-cli)
