zm_add_qtest(test_merge SOURCES test_merge.cpp LIBS zm_merge zm_vdr TIMEOUT 600)
zm_add_qtest(test_design_cli SOURCES test_design_cli.cpp LIBS zm_merge zm_shape zm_io TIMEOUT 900)
add_dependencies(test_design_cli zoomorph)
target_compile_definitions(test_design_cli PRIVATE ZM_ZOOMORPH="$<TARGET_FILE:zoomorph>")
