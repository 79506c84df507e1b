# The paper's deformers and energy terms, built against the SDK only and loaded through
# the same plugin loader third-party plugins use. Every plugins/<name>/ with a
# CMakeLists.txt is a plugin, except plugins/example-*: the outsiders' examples, standalone
# projects built against the *installed* SDK (docs/packaging.md, packaging/package-test.sh).
file(GLOB _zm_plugin_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_dir ${_zm_plugin_dirs})
  get_filename_component(_name ${_dir} NAME)
  if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/CMakeLists.txt AND NOT _name MATCHES "^example-")
    add_subdirectory(${_dir})
  endif()
endforeach()
