# A writer killed at random moments in the middle of saving a session: what is on disk
# always parses (issues 9 and 10: atomic, durable writes).
spudlab_test(reliability_kill_save_test SOURCES kill_save_test.cpp LIBS spudlab_core LABELS reliability)
