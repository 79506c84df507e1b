# Reliability of the product as a whole (issue 8): long CLI operations stop on Ctrl-C
# (SIGINT) with "cancelled" and exit status 130, nothing half written; the latency from
# the request to the exit is printed (figures in docs/reliability.md); oversized meshes are
# refused with a message naming the file and the limit.
if(NOT TARGET zoomorph)
  return()
endif()
zm_add_qtest(test_cancel_cli SOURCES test_cancel_cli.cpp LABELS reliability TIMEOUT 300)
target_compile_definitions(test_cancel_cli PRIVATE ZM_CLI="$<TARGET_FILE:zoomorph>")
add_dependencies(test_cancel_cli zoomorph)
if(TARGET zm_plugins)
  add_dependencies(test_cancel_cli zm_plugins)
endif()
zm_add_qtest(test_large_mesh_cli SOURCES test_large_mesh_cli.cpp LIBS zm_io LABELS reliability TIMEOUT 300)
target_compile_definitions(test_large_mesh_cli PRIVATE ZM_CLI="$<TARGET_FILE:zoomorph>")
add_dependencies(test_large_mesh_cli zoomorph)
if(TARGET zm_plugins)
  add_dependencies(test_large_mesh_cli zm_plugins)
endif()
