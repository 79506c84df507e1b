# zoomorph_add_plugin(NAME SOURCES a.cpp ... MANIFEST file.zmplugin.json.in
#                     [LIBS lib ...] [OUTPUT_DIRECTORY dir] [INSTALL_DESTINATION dir])
#
# The installed counterpart of the in-tree zm_add_plugin(): builds the MODULE library
# lib<NAME>.so against Zoomorph::SDK into OUTPUT_DIRECTORY (default: the current binary
# folder) and writes the manifest NAME.zmplugin.json beside it, with @ZM_PLUGIN_LIBRARY@
# replaced by the library's file name and @ZM_SDK_VERSION@ by the SDK version. The folder
# is then a plugin folder: `zoomorph plugins --path <dir>`, or put it in
# $ZOOMORPH_PLUGIN_PATH. `cmake --install` copies both files to INSTALL_DESTINATION
# (default: share/zoomorph/plugins under the install prefix, so that
# -DCMAKE_INSTALL_PREFIX=$HOME/.local lands in the per-user plugin folder).
function(zoomorph_add_plugin name)
  cmake_parse_arguments(P "" "MANIFEST;OUTPUT_DIRECTORY;INSTALL_DESTINATION" "SOURCES;LIBS" ${ARGN})
  if(NOT P_SOURCES)
    message(FATAL_ERROR "zoomorph_add_plugin(${name}): SOURCES is required")
  endif()
  if(NOT P_MANIFEST)
    message(FATAL_ERROR "zoomorph_add_plugin(${name}): MANIFEST is required")
  endif()
  if(NOT IS_ABSOLUTE "${P_MANIFEST}")
    set(P_MANIFEST "${CMAKE_CURRENT_SOURCE_DIR}/${P_MANIFEST}")
  endif()
  if(NOT P_OUTPUT_DIRECTORY)
    set(P_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  endif()
  if(NOT P_INSTALL_DESTINATION)
    set(P_INSTALL_DESTINATION share/zoomorph/plugins)
  endif()

  add_library(${name} MODULE ${P_SOURCES})
  target_link_libraries(${name} PRIVATE Zoomorph::SDK ${P_LIBS})
  target_compile_features(${name} PRIVATE cxx_std_20)
  # Only the two C entry points are exported (ZOOMORPH_PLUGIN sets their visibility).
  set_target_properties(${name} PROPERTIES
    PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY "${P_OUTPUT_DIRECTORY}"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

  # The manifest is regenerated whenever its template changes.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${P_MANIFEST}")
  set(ZM_PLUGIN_LIBRARY "lib${name}${CMAKE_SHARED_MODULE_SUFFIX}")
  file(READ "${P_MANIFEST}" _manifest)
  string(REPLACE "@ZM_PLUGIN_LIBRARY@" "${ZM_PLUGIN_LIBRARY}" _manifest "${_manifest}")
  string(REPLACE "@ZM_SDK_VERSION@" "${ZOOMORPH_SDK_VERSION}" _manifest "${_manifest}")
  file(WRITE "${P_OUTPUT_DIRECTORY}/${name}.zmplugin.json" "${_manifest}")

  install(TARGETS ${name} LIBRARY DESTINATION "${P_INSTALL_DESTINATION}")
  install(FILES "${P_OUTPUT_DIRECTORY}/${name}.zmplugin.json" DESTINATION "${P_INSTALL_DESTINATION}")
endfunction()
