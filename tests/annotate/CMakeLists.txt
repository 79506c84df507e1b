zm_add_qtest(test_annotate SOURCES test_annotate.cpp LIBS zm_annotate zm_library LABELS annotate TIMEOUT 1200)
zm_add_qtest(test_annotate_upright SOURCES test_annotate_upright.cpp LIBS zm_annotate zm_library zm_catalog LABELS annotate TIMEOUT 1200)
zm_add_qtest(test_annotate_naming SOURCES test_annotate_naming.cpp LIBS zm_annotate zm_library LABELS annotate TIMEOUT 1200)
add_dependencies(test_annotate_naming zoomorph)  # annotatingTwiceGivesTheSameRig runs the command line
target_compile_definitions(test_annotate_naming PRIVATE ZM_ZOOMORPH="$<TARGET_FILE:zoomorph>")
# Issue 16, done when: raw benchmark chair + horse → annotate → design, one closed manifold piece.
zm_add_qtest(test_import_to_design SOURCES test_import_to_design.cpp LIBS zm_annotate zm_run zm_library LABELS annotate TIMEOUT 1200)
add_dependencies(test_import_to_design zm_plugins)
target_compile_definitions(test_import_to_design PRIVATE ZM_PLUGIN_DIR="${ZM_PLUGIN_OUTPUT_DIR}")
# Mesh saliency (Lee et al. 2005): a sphere's curvature, a bump, the benchmark horse's head vs torso.
zm_add_qtest(test_annotate_saliency SOURCES test_annotate_saliency.cpp LIBS zm_annotate zm_library LABELS annotate TIMEOUT 600)
# The skeleton flow's allocation arena: addresses in allocation order, one skeleton twice in a process.
zm_add_qtest(test_allocation_arena SOURCES test_allocation_arena.cpp LIBS zm_annotate zm_library LABELS annotate TIMEOUT 600)
