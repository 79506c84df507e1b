# One design end to end in the engine (app/engine/run): defaults, pins per animal, the
# report's JSON round trip, cancel and pause checkpoints.
zm_add_qtest(test_design_run SOURCES test_design_run.cpp LIBS zm_run zm_library TIMEOUT 900)
add_dependencies(test_design_run zm_plugins)
target_compile_definitions(test_design_run PRIVATE ZM_PLUGIN_DIR="${ZM_PLUGIN_OUTPUT_DIR}")

# The open deformer extension point (SDK 1.3) with the example plugin plugins/example-bend
# (its module is built by tests/deformers): opaque block, choice by type, handle counts,
# unknown types in the engine and the CLI, a design with it.
zm_add_qtest(test_plugin_deformer SOURCES test_plugin_deformer.cpp LIBS zm_run zm_library TIMEOUT 900)
add_dependencies(test_plugin_deformer zm_plugins zmtest_example_bend zoomorph)
target_compile_definitions(test_plugin_deformer PRIVATE ZM_PLUGIN_DIR="${ZM_PLUGIN_OUTPUT_DIR}"
  ZM_EXAMPLE_BEND_DIR="${ZM_EXAMPLE_BEND_DIR}" ZM_SOURCE_ROOT="${CMAKE_SOURCE_DIR}"
  ZM_ZOOMORPH="$<TARGET_FILE:zoomorph>")
