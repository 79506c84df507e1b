# Plugin host tests with deliberately broken plugins, built into their own folder.
set(_dir "${CMAKE_CURRENT_BINARY_DIR}/test-plugins")
function(zm_test_plugin name source manifest)
  add_library(${name} MODULE ${source})
  target_link_libraries(${name} PRIVATE zm_sdk)
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${_dir}" PREFIX "lib"
                        CXX_VISIBILITY_PRESET hidden)
  configure_file(${manifest} "${_dir}/${name}.zmplugin.json" @ONLY)
endfunction()
zm_test_plugin(zmtest_good      good_plugin.cpp      good.zmplugin.json.in)
zm_test_plugin(zmtest_throwing  throwing_plugin.cpp  throwing.zmplugin.json.in)
zm_test_plugin(zmtest_oldsdk    oldsdk_plugin.cpp    oldsdk.zmplugin.json.in)
zm_test_plugin(zmtest_liar      good_plugin.cpp      liar.zmplugin.json.in)
zm_test_plugin(zmtest_v10       v10_plugin.cpp       v10.zmplugin.json.in)
zm_test_plugin(zmtest_v12_deformer v12_deformer_plugin.cpp v12deformer.zmplugin.json.in)
# Manifests without a usable library.
file(WRITE "${_dir}/future.zmplugin.json" [=[{"id": "test.future", "version": "1.0", "library": "libnothing.so", "sdk": {"min": "7.0", "max": "7.9"}, "provides": [{"kind": "energy-term", "id": "future"}]}]=])
file(WRITE "${_dir}/missing.zmplugin.json" [=[{"id": "test.missing", "version": "1.0", "library": "libnot-there.so", "sdk": {"min": "1.0", "max": "1.99"}, "provides": [{"kind": "energy-term", "id": "missing"}]}]=])
file(WRITE "${_dir}/broken.zmplugin.json" [=[{"id": "test.broken", "version": ]=])

zm_add_qtest(test_plugin_host SOURCES test_plugin_host.cpp LIBS zm_pluginhost)
add_dependencies(test_plugin_host zmtest_good zmtest_throwing zmtest_oldsdk zmtest_liar zmtest_v10 zmtest_v12_deformer)
target_compile_definitions(test_plugin_host PRIVATE ZM_TEST_PLUGIN_DIR="${_dir}")
