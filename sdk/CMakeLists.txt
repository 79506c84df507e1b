# The public plugin SDK: header-only, plain C++20 + Eigen (no Qt, no VTK).
add_library(zm_sdk INTERFACE)
add_library(Zoomorph::SDK ALIAS zm_sdk)
# Exported as Zoomorph::SDK (packaging/cmake/ZoomorphConfig.cmake.in).
set_target_properties(zm_sdk PROPERTIES EXPORT_NAME SDK)
target_include_directories(zm_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(zm_sdk INTERFACE Eigen3::Eigen)
target_compile_features(zm_sdk INTERFACE cxx_std_20)

# zm_add_plugin(NAME SOURCES ... MANIFEST file.zmplugin.json.in)
# Builds a plugin module next to the executables (bin/plugins) with its manifest.
# zm_plugins: builds every plugin; executables depend on it so that running them from
# the build tree finds their plugins (bin/plugins).
add_custom_target(zm_plugins)

set(ZM_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/bin/plugins" CACHE INTERNAL "")
function(zm_add_plugin name)
  cmake_parse_arguments(P "" "MANIFEST" "SOURCES;LIBS" ${ARGN})
  add_library(${name} MODULE ${P_SOURCES})
  target_link_libraries(${name} PRIVATE zm_sdk ${P_LIBS})
  set_target_properties(${name} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY "${ZM_PLUGIN_OUTPUT_DIR}"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON PREFIX "lib")
  zm_project_target(${name})
  add_dependencies(zm_plugins ${name})
  file(READ "${P_MANIFEST}" _manifest)
  string(REPLACE "@ZM_PLUGIN_LIBRARY@" "lib${name}.so" _manifest "${_manifest}")
  string(REPLACE "@ZM_SDK_VERSION@" "${ZM_SDK_VERSION}" _manifest "${_manifest}")
  file(WRITE "${ZM_PLUGIN_OUTPUT_DIR}/${name}.zmplugin.json" "${_manifest}")
  install(TARGETS ${name} LIBRARY DESTINATION lib/zoomorph/plugins)
  install(FILES "${ZM_PLUGIN_OUTPUT_DIR}/${name}.zmplugin.json" DESTINATION lib/zoomorph/plugins)
endfunction()
set(ZM_SDK_VERSION "1.6" CACHE INTERNAL "")

install(DIRECTORY include/ DESTINATION include COMPONENT sdk)

# The CMake package for outsiders: find_package(Zoomorph COMPONENTS SDK) gives the
# imported target Zoomorph::SDK and zoomorph_add_plugin() (packaging/cmake/).
include(CMakePackageConfigHelpers)
set(ZM_CMAKE_PACKAGE_DIR lib/cmake/Zoomorph)
install(TARGETS zm_sdk EXPORT ZoomorphTargets)
install(EXPORT ZoomorphTargets NAMESPACE Zoomorph:: DESTINATION ${ZM_CMAKE_PACKAGE_DIR} COMPONENT sdk)
configure_package_config_file(${ZM_SOURCE_ROOT}/packaging/cmake/ZoomorphConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ZoomorphConfig.cmake INSTALL_DESTINATION ${ZM_CMAKE_PACKAGE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ZoomorphConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ZoomorphConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/ZoomorphConfigVersion.cmake
              ${ZM_SOURCE_ROOT}/packaging/cmake/ZoomorphPluginHelpers.cmake
        DESTINATION ${ZM_CMAKE_PACKAGE_DIR} COMPONENT sdk)
