# Deformer plugins (LBS, FFD), the SDK math helpers and the E_df^a term. The plugin sources are
# compiled straight into the test; loading the built modules is the plugin host's tests' job.
set(_zm_lbs ${CMAKE_SOURCE_DIR}/plugins/deformer-lbs)
set(_zm_ffd ${CMAKE_SOURCE_DIR}/plugins/deformer-ffd)
set(_zm_edf ${CMAKE_SOURCE_DIR}/plugins/energy-animal-deformation)
set(_zm_deformer_sources
  ${_zm_lbs}/LbsDeformer.cpp ${_zm_lbs}/SkinningArapSolver.cpp ${_zm_lbs}/RotationClusters.cpp
  ${_zm_lbs}/BoneValidity.cpp
  ${_zm_ffd}/FfdDeformer.cpp ${_zm_ffd}/BernsteinLattice.cpp
  ${_zm_edf}/AnimalDeformationTerm.cpp)

zm_add_qtest(test_deformers
  SOURCES test_deformers.cpp ProceduralMeshes.h ${_zm_deformer_sources}
  LIBS zm_sdk
  LABELS deformers)
target_include_directories(test_deformers PRIVATE ${_zm_lbs} ${_zm_ffd} ${_zm_edf})

# Timing harness: not a test (timings are machine-dependent); run by hand:
#   build/bin/bench_deformers
add_executable(bench_deformers bench_deformers.cpp ProceduralMeshes.h ${_zm_deformer_sources})
target_include_directories(bench_deformers PRIVATE ${_zm_lbs} ${_zm_ffd} ${_zm_edf})
target_link_libraries(bench_deformers PRIVATE zm_sdk)
zm_project_target(bench_deformers)

# The outsiders' example deformer (plugins/example-bend): its sources checked here against
# hand-computed vertices, and the module built into a folder of its own (not bin/plugins, so
# nothing else loads it) for the tests that load it by plugin path — the CLI and the studio.
# Its out-of-tree build against the installed package is packaging/package-test.sh.
set(_zm_bend ${CMAKE_SOURCE_DIR}/plugins/example-bend)
zm_add_qtest(test_bend_deformer SOURCES test_bend_deformer.cpp ${_zm_bend}/BendDeformer.cpp
  LIBS zm_sdk LABELS deformers TIMEOUT 60)
target_include_directories(test_bend_deformer PRIVATE ${_zm_bend})
set(ZM_EXAMPLE_BEND_DIR "${CMAKE_BINARY_DIR}/tests/example-bend-plugin" CACHE INTERNAL "")
zm_example_plugin(zmtest_example_bend ${_zm_bend} example-bend.zmplugin.json.in ${ZM_EXAMPLE_BEND_DIR}
                  BendDeformer.cpp Plugin.cpp)
