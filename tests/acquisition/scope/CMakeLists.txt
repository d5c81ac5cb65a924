spudlab_test(acquisition_scope_test
  SOURCES realdata_import_test.cpp
  LIBS spudlab_acquisition spudlab_core
  LABELS acquisition)
