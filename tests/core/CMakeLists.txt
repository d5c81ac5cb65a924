set(_libs spudlab_core)
spudlab_test(core_dsp_test SOURCES dsp_test.cpp LIBS ${_libs} LABELS core)
