zm_add_qtest(test_merge SOURCES test_merge.cpp SelfIntersections.cpp LIBS zm_merge zm_vdr CGAL::CGAL TIMEOUT 600)
zm_add_qtest(test_design_cli SOURCES test_design_cli.cpp LIBS zm_merge zm_shape zm_io TIMEOUT 900)
add_dependencies(test_design_cli zoomorph)
target_compile_definitions(test_design_cli PRIVATE ZM_ZOOMORPH="$<TARGET_FILE:zoomorph>")

# Not a test: measures a design result against its exported parts (docs/results.md).
add_executable(merge_fidelity merge_fidelity.cpp SelfIntersections.cpp)
target_link_libraries(merge_fidelity PRIVATE zm_merge zm_io CGAL::CGAL)
zm_project_target(merge_fidelity)
# Not a test: merge time with and without the snap (docs/benchmarks.md).
add_executable(bench_merge bench_merge.cpp)
target_link_libraries(bench_merge PRIVATE zm_merge zm_shape zm_vdr)
zm_project_target(bench_merge)
