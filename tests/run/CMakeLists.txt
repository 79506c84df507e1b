# One design end to end in the engine (app/engine/run): defaults, pins per animal, the
# report's JSON round trip, cancel and pause checkpoints.
zm_add_qtest(test_design_run SOURCES test_design_run.cpp LIBS zm_run zm_library TIMEOUT 900)
add_dependencies(test_design_run zm_plugins)
target_compile_definitions(test_design_run PRIVATE ZM_PLUGIN_DIR="${ZM_PLUGIN_OUTPUT_DIR}")
