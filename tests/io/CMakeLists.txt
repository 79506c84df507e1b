# Mesh import/export (zm_io): formats and round trips, the malformed-input corpus
# with a mutation smoke test, and atomic file writing.
zm_add_qtest(test_mesh_io        SOURCES test_mesh_io.cpp        LIBS zm_io LABELS io)
zm_add_qtest(test_mesh_malformed SOURCES test_mesh_malformed.cpp LIBS zm_io LABELS io)
zm_add_qtest(test_atomic_file    SOURCES test_atomic_file.cpp    LIBS zm_io LABELS io)
zm_add_qtest(test_mesh_limits    SOURCES test_mesh_limits.cpp    LIBS zm_io LABELS io reliability)

# libFuzzer harness for the readers: needs Clang. Configure with
#   -DCMAKE_CXX_COMPILER=clang++ -DZM_IO_FUZZER=ON
# and run e.g.  bin/fuzz_mesh_reader -max_len=4096 corpus/
option(ZM_IO_FUZZER "Build the libFuzzer harness for the mesh readers (Clang only)" OFF)
if(ZM_IO_FUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ZM_IO_FUZZER needs Clang (libFuzzer)")
  endif()
  add_executable(fuzz_mesh_reader fuzz_mesh_reader.cpp)
  target_link_libraries(fuzz_mesh_reader PRIVATE zm_io)
  target_compile_options(fuzz_mesh_reader PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_mesh_reader PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
