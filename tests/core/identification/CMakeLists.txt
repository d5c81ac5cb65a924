spudlab_test(core_ident_test SOURCES ident_test.cpp ident_numerics_test.cpp ga_test.cpp objectives_reference_test.cpp rank_one_eigen_test.cpp damage_test.cpp LIBS spudlab_core LABELS core)
