zm_add_qtest(test_manifest SOURCES test_manifest.cpp LIBS zm_catalog LABELS catalog)
zm_add_qtest(test_library_index SOURCES test_library_index.cpp LIBS zm_catalog zm_library LABELS catalog TIMEOUT 900)

# test_catalog_cli runs the real `zoomorph` executable (bin/ of the build) as a process:
# progress, --json, exit codes, Ctrl-C.
zm_add_qtest(test_catalog_cli SOURCES test_catalog_cli.cpp LIBS zm_catalog zm_library LABELS catalog TIMEOUT 900)
add_dependencies(test_catalog_cli zoomorph)
target_compile_definitions(test_catalog_cli PRIVATE ZM_ZOOMORPH="$<TARGET_FILE:zoomorph>")
