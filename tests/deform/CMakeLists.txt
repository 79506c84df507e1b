zm_add_qtest(test_base_deformation SOURCES test_base_deformation.cpp LIBS zm_deform zm_library)
target_include_directories(test_base_deformation PRIVATE ${CMAKE_SOURCE_DIR}/tests/shape)
