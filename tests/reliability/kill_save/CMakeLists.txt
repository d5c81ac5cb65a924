# Writers killed at random moments in the middle of saving a session, a WAV or a results
# file: what is on disk always parses as one complete version (issues 9 and 10: atomic,
# durable writes).
spudlab_test(reliability_kill_save_test SOURCES kill_save_test.cpp LIBS spudlab_acquisition spudlab_core LABELS reliability)
