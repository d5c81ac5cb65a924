spudlab_test(core_dsp_conditioning_test
  SOURCES spectra_test.cpp conditioning_test.cpp quantisation_test.cpp
  LIBS spudlab_core
  LABELS core)
