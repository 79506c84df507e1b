# GUI tests: run under xvfb-run (QOpenGLWidget needs a real GL context; see
# shared/notes/platform.md). Built only with the workstation.
if(NOT TARGET zm_render)
  return()
endif()
zm_add_qtest(test_viewport SOURCES test_viewport.cpp LIBS zm_render zm_library zm_raster LABELS gui GUI TIMEOUT 300)

if(TARGET zm_studio)
  zm_add_qtest(test_studio SOURCES test_studio.cpp LIBS zm_studio LABELS gui GUI TIMEOUT 900)
  # The test runs the real executable for --screenshot, and loads plugins from bin/plugins.
  add_dependencies(test_studio zoomorph-studio)
  if(TARGET zm_plugins)
    add_dependencies(test_studio zm_plugins)
  endif()
  # Library kernel sorting, salience painting, gash curves, language: runs the executable
  # for --language --help, loads plugins from bin/plugins and the built .qm catalogues.
  zm_add_qtest(test_studio_annotate SOURCES test_studio_annotate.cpp LIBS zm_studio LABELS gui GUI TIMEOUT 600)
  add_dependencies(test_studio_annotate zoomorph-studio)
  if(TARGET zm_plugins)
    add_dependencies(test_studio_annotate zm_plugins)
  endif()
  if(TARGET zm_translations)
    add_dependencies(test_studio_annotate zm_translations)
  endif()
  # Import mesh → automatic annotation → suggestion in the Labels dock, accept, undo (issue 16).
  zm_add_qtest(test_studio_import SOURCES test_studio_import.cpp LIBS zm_studio LABELS gui GUI TIMEOUT 900)
  # Pose handles dragged in the view, pause/resume, several animals, session lifetime.
  zm_add_qtest(test_studio_pose SOURCES test_studio_pose.cpp LIBS zm_studio LABELS gui GUI TIMEOUT 1800)
  if(TARGET zm_plugins)
    add_dependencies(test_studio_pose zm_plugins)
  endif()
  # The outsiders' example deformer (plugins/example-bend, its module built by tests/deformers)
  # loaded by plugin path: an animal that asks for it designs, and the pose view draws its handles.
  if(TARGET zmtest_example_bend)
    zm_add_qtest(test_studio_bend SOURCES test_studio_bend.cpp LIBS zm_studio LABELS gui GUI TIMEOUT 900)
    add_dependencies(test_studio_bend zmtest_example_bend)
    if(TARGET zm_plugins)
      add_dependencies(test_studio_bend zm_plugins)
    endif()
    target_compile_definitions(test_studio_bend PRIVATE ZM_EXAMPLE_BEND_DIR="${ZM_EXAMPLE_BEND_DIR}"
      ZM_SOURCE_ROOT="${CMAKE_SOURCE_DIR}")
  endif()
  # The outsiders' example term (plugins/example-stability), compiled against the in-tree SDK
  # into a folder of its own: the studio must offer a third-party term like its own ones.
  set(_ex ${CMAKE_SOURCE_DIR}/plugins/example-stability)
  set(_exdir ${CMAKE_CURRENT_BINARY_DIR}/example-plugins)
  zm_example_plugin(zmtest_example_stability ${_ex} example-stability.zmplugin.json.in ${_exdir}
                    StabilityTerm.cpp Plugin.cpp)
  add_dependencies(test_studio zmtest_example_stability)
  target_compile_definitions(test_studio PRIVATE ZM_EXAMPLE_PLUGIN_DIR="${_exdir}")
  # The Design dock's term settings as document state (session 11): undo, save/open, unknown
  # and damaged settings; the example term gives a Real and a Choice parameter.
  zm_add_qtest(test_studio_terms SOURCES test_studio_terms.cpp LIBS zm_studio LABELS gui GUI TIMEOUT 600)
  add_dependencies(test_studio_terms zmtest_example_stability)
  if(TARGET zm_plugins)
    add_dependencies(test_studio_terms zm_plugins)
  endif()
  target_compile_definitions(test_studio_terms PRIVATE ZM_EXAMPLE_PLUGIN_DIR="${_exdir}")
  # The Design dock's run settings as document state (session 12): proxy faces, generations,
  # seed, placements compete, removals; undo/redo, one undo step per spin-box edit, save/open,
  # a damaged value reported while the rest opens. Uses the built-in coincidence term's "reach".
  zm_add_qtest(test_studio_run_settings SOURCES test_studio_run_settings.cpp LIBS zm_studio LABELS gui GUI TIMEOUT 600)
  if(TARGET zm_plugins)
    add_dependencies(test_studio_run_settings zm_plugins)
  endif()
  # Deliberately broken plugins from the plugin-host tests: the window must survive them.
  # (tests/pluginhost is configured after this folder: test for it by its source.)
  if(EXISTS ${CMAKE_SOURCE_DIR}/tests/pluginhost/CMakeLists.txt)
    add_dependencies(test_studio zmtest_good zmtest_throwing zmtest_oldsdk zmtest_liar zmtest_v10)
    target_compile_definitions(test_studio PRIVATE
      ZM_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/pluginhost/test-plugins")
  endif()
endif()
