zm_add_qtest(test_default_library
  SOURCES test_default_library.cpp
  LIBS zm_library zm_vdr)
