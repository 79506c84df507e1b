zm_add_qtest(test_manifest SOURCES test_manifest.cpp LIBS zm_catalog LABELS catalog)
zm_add_qtest(test_library_index SOURCES test_library_index.cpp LIBS zm_catalog zm_library LABELS catalog TIMEOUT 900)

# The area's CLI commands in a small executable (app/cli/main.cpp registers them in
# `zoomorph`); test_catalog_cli runs it as a process (progress, --json, Ctrl-C).
set(_zm_cli ${ZM_SOURCE_ROOT}/app/cli)
add_executable(catalog_cli catalog_cli.cpp ${_zm_cli}/ArgParser.cpp ${_zm_cli}/LibraryIndexCommand.cpp ${_zm_cli}/RankCommand.cpp
                           ${_zm_cli}/AnnotateCommand.cpp)
target_include_directories(catalog_cli PRIVATE ${_zm_cli})
target_link_libraries(catalog_cli PRIVATE zm_catalog zm_annotate nlohmann_json::nlohmann_json)
zm_project_target(catalog_cli)
zm_add_qtest(test_catalog_cli SOURCES test_catalog_cli.cpp LIBS zm_catalog zm_library LABELS catalog TIMEOUT 900)
add_dependencies(test_catalog_cli catalog_cli)
target_compile_definitions(test_catalog_cli PRIVATE ZM_CATALOG_CLI="$<TARGET_FILE:catalog_cli>")
