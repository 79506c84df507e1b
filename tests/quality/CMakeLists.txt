zm_add_qtest(test_design_quality SOURCES test_design_quality.cpp LIBS zm_quality zm_merge TIMEOUT 300)

# The suite's own pieces: suite.json and the hand-written annotations of the real pairs
# (checked against the benchmark meshes when ../shared is there), the thresholds.
# The subprocess runner and the contact sheet are the engine's (app/engine/batch), shared with `zoomorph batch`.
add_library(zm_quality_suite STATIC suite/RealShapes.cpp suite/SuiteReport.cpp)
target_include_directories(zm_quality_suite PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(zm_quality_suite PUBLIC zm_batch zm_raster zm_io zm_shape nlohmann_json::nlohmann_json)
zm_project_target(zm_quality_suite)
zm_add_qtest(test_quality_suite SOURCES test_quality_suite.cpp LIBS zm_quality_suite zm_shape TIMEOUT 300)
target_compile_definitions(test_quality_suite PRIVATE ZM_QUALITY_PAIRS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/pairs")

# Timing harness (not a test): build/bin/design_quality_suite, `bash packaging/dev.sh quality`.
if(ZM_BUILD_BENCHMARKS)
  add_executable(design_quality_suite design_quality_suite.cpp)
  target_link_libraries(design_quality_suite PRIVATE zm_quality_suite)
  target_compile_definitions(design_quality_suite PRIVATE
    ZM_SHARED_DATA_DIR="${ZM_SHARED_DATA_DIR}" ZM_QUALITY_PAIRS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/pairs"
    ZM_SOURCE_ROOT="${CMAKE_SOURCE_DIR}")
  zm_project_target(design_quality_suite)
  add_dependencies(design_quality_suite zoomorph)
endif()
