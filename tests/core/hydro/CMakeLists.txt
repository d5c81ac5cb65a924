# Wave loading of the prototype jack-up (issue 2): JONSWAP, kinematics, Morison, forces.
spudlab_test(core_hydro_spectrum_test SOURCES spectrum_kinematics_test.cpp LIBS spudlab_core LABELS core)
spudlab_test(core_hydro_morison_test SOURCES morison_test.cpp LIBS spudlab_core LABELS core)
spudlab_test(core_hydro_wave_loading_test SOURCES wave_loading_test.cpp LIBS spudlab_core LABELS core)
