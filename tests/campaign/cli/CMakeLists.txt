# spudlab-cli campaign end to end on the bundled sessions (small GA and diagnosis budgets),
# identify's per-record checkpoints (kill and resume), its damage detection (--undamaged), --pool, and --shard with merge.
spudlab_test(campaign_cli_test SOURCES campaign_cli_test.cpp
  LIBS spudlab_core LABELS "campaign" ENV "QT_QPA_PLATFORM=offscreen")
add_dependencies(campaign_cli_test spudlab-cli)
set_tests_properties(${campaign_cli_test_TESTS} PROPERTIES TIMEOUT 300)
spudlab_test(campaign_checkpoint_cli_test SOURCES checkpoint_cli_test.cpp LIBS spudlab_core LABELS "campaign")
add_dependencies(campaign_checkpoint_cli_test spudlab-cli)
set_tests_properties(${campaign_checkpoint_cli_test_TESTS} PROPERTIES TIMEOUT 300)
spudlab_test(campaign_damage_cli_test SOURCES damage_cli_test.cpp LIBS spudlab_core LABELS "campaign")
add_dependencies(campaign_damage_cli_test spudlab-cli)
set_tests_properties(${campaign_damage_cli_test_TESTS} PROPERTIES TIMEOUT 300)
spudlab_test(campaign_pool_cli_test SOURCES pool_cli_test.cpp LIBS spudlab_core LABELS "campaign")
add_dependencies(campaign_pool_cli_test spudlab-cli)
spudlab_test(campaign_shard_cli_test SOURCES shard_cli_test.cpp LIBS spudlab_core LABELS "campaign")
add_dependencies(campaign_shard_cli_test spudlab-cli)
set_tests_properties(${campaign_shard_cli_test_TESTS} PROPERTIES TIMEOUT 300)
