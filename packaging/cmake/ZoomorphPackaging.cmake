# Translations, installation of the desktop files and docs, and the CPack settings (issue 9).
# Included from the top-level CMakeLists.txt after the applications and plugins exist and
# before tests/ (which uses the translations target).
#
# Installed layout (relative to the prefix; /usr in the .deb, any folder for the tarball):
#   bin/zoomorph, bin/zoomorph-studio          executables
#   lib/zoomorph/plugins/*.so + *.zmplugin.json the built-in plugins (the host searches
#                                               <exe>/../lib/zoomorph/plugins)
#   include/zoomorph/sdk/...                    the plugin SDK (header-only)
#   lib/cmake/Zoomorph/                         find_package(Zoomorph COMPONENTS SDK)
#   share/applications, share/icons, share/metainfo, share/mime   desktop integration
#   share/zoomorph/translations/*.qm            GUI catalogues (when Qt LinguistTools exists)
#   share/doc/zoomorph/                         README, CHANGELOG, docs
#
# Build packages from a configured and built tree:
#   cpack --config <build>/CPackConfig.cmake -G DEB   (or TGZ; NSIS / DragNDrop on their OS)
# See docs/packaging.md.

set(_zm_linux "${ZM_SOURCE_ROOT}/packaging/linux")

# The workstation's translation catalogues (.ts -> .qm), installed with it.
if(ZM_BUILD_GUI)
  add_subdirectory("${ZM_SOURCE_ROOT}/translations" "${CMAKE_BINARY_DIR}/translations")
endif()

if(UNIX AND NOT APPLE AND TARGET zoomorph-studio)
  install(FILES "${_zm_linux}/org.zoomorph.Studio.desktop" DESTINATION share/applications)
  install(FILES "${_zm_linux}/org.zoomorph.Studio.metainfo.xml" DESTINATION share/metainfo)
  install(FILES "${_zm_linux}/org.zoomorph.Studio.svg"
          DESTINATION share/icons/hicolor/scalable/apps)
  install(FILES "${_zm_linux}/org.zoomorph.Studio.mime.xml"
          DESTINATION share/mime/packages RENAME org.zoomorph.Studio.xml)
endif()
install(FILES "${ZM_SOURCE_ROOT}/README.md" DESTINATION share/doc/zoomorph)
if(EXISTS "${ZM_SOURCE_ROOT}/CHANGELOG.md")
  install(FILES "${ZM_SOURCE_ROOT}/CHANGELOG.md" DESTINATION share/doc/zoomorph)
endif()
install(FILES "${ZM_SOURCE_ROOT}/docs/cli.md" "${ZM_SOURCE_ROOT}/docs/sdk.md"
              "${ZM_SOURCE_ROOT}/docs/formats.md"
        DESTINATION share/doc/zoomorph)
if(EXISTS "${ZM_SOURCE_ROOT}/docs/packaging.md")
  install(FILES "${ZM_SOURCE_ROOT}/docs/packaging.md" DESTINATION share/doc/zoomorph)
endif()
# The out-of-tree example plugin, as source, for outsiders to copy.
install(DIRECTORY "${ZM_SOURCE_ROOT}/plugins/example-stability/"
        DESTINATION share/doc/zoomorph/examples/example-stability)
# The example deformer (SDK 1.3) with its example animal (shapes/).
install(DIRECTORY "${ZM_SOURCE_ROOT}/plugins/example-bend/"
        DESTINATION share/doc/zoomorph/examples/example-bend)

# ---- CPack: common
set(CPACK_PACKAGE_NAME "zoomorph")
set(CPACK_PACKAGE_VENDOR "The Zoomorph developers")
set(ZM_PACKAGE_CONTACT "Zoomorph developers <maintainers@zoomorph.invalid>"
    CACHE STRING "Maintainer field of the packages (Debian: Maintainer)")
set(CPACK_PACKAGE_CONTACT "${ZM_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Computational zoomorphic design: merge objects with animals")
set(CPACK_PACKAGE_DESCRIPTION
  "Zoomorph merges a man-made base shape (chair, mug, lamp ...) with an animal shape
(horse, cow, dolphin ...) into one printable object that keeps the base's function.
It contains the zoomorph command line, the zoomorph-studio workstation (Qt 6 / VTK),
the built-in deformer and energy-term plugins, and the header-only plugin SDK with
its CMake package (find_package(Zoomorph COMPONENTS SDK)).")
set(CPACK_PACKAGE_INSTALL_DIRECTORY "Zoomorph")
set(CPACK_PACKAGE_EXECUTABLES "zoomorph-studio;Zoomorph Studio")
set(CPACK_RESOURCE_FILE_README "${ZM_SOURCE_ROOT}/README.md")
# RelWithDebInfo binaries are ~10x larger with their debug info; packages ship stripped.
set(CPACK_STRIP_FILES ON)
set(CPACK_SOURCE_IGNORE_FILES "/\\\\.git/;/build[^/]*/;/out/;~$")
# All components in one package (no per-component packages).
set(CPACK_DEB_COMPONENT_INSTALL OFF)
set(CPACK_ARCHIVE_COMPONENT_INSTALL OFF)

if(WIN32)
  set(CPACK_GENERATOR "ZIP;NSIS")
elseif(APPLE)
  set(CPACK_GENERATOR "TGZ;DragNDrop")
else()
  set(CPACK_GENERATOR "TGZ;DEB")
endif()
string(TOLOWER "${CMAKE_SYSTEM_NAME}" _zm_system)
set(CPACK_SYSTEM_NAME "${_zm_system}-${CMAKE_SYSTEM_PROCESSOR}")

# ---- Portable archive (TGZ): one top-level folder; the layout above is relocatable (the
# plugin host finds <exe>/../lib/zoomorph/plugins), so it runs from wherever it is unpacked
# on a machine with the runtime libraries of the .deb's Depends.
set(CPACK_ARCHIVE_FILE_NAME "zoomorph-${PROJECT_VERSION}-${CPACK_SYSTEM_NAME}")
set(CPACK_INCLUDE_TOPLEVEL_DIRECTORY ON)

# ---- Debian
set(CPACK_DEBIAN_PACKAGE_NAME "zoomorph")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "graphics")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
# Runtime dependencies from the installed ELF files (dpkg-shlibdeps, from dpkg-dev).
find_program(ZM_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(ZM_DPKG_SHLIBDEPS)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
else()
  message(STATUS "Zoomorph: dpkg-shlibdeps not found (dpkg-dev); the .deb will have no Depends")
endif()
# Building plugins against the installed SDK needs a compiler, CMake and Eigen.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libeigen3-dev (>= 3.4), cmake (>= 3.22), g++")

# ---- Windows (NSIS): cannot be built here; kept so that a Windows build only needs cpack.
set(CPACK_NSIS_DISPLAY_NAME "Zoomorph ${PROJECT_VERSION}")
set(CPACK_NSIS_PACKAGE_NAME "Zoomorph")
set(CPACK_NSIS_MUI_ICON "${ZM_SOURCE_ROOT}/packaging/windows/zoomorph.ico")
set(CPACK_NSIS_INSTALLED_ICON_NAME "bin\\\\zoomorph-studio.exe")
set(CPACK_NSIS_MODIFY_PATH ON)  # offers to put bin\\ (zoomorph.exe) on PATH
set(CPACK_NSIS_ENABLE_UNINSTALL_BEFORE_INSTALL ON)
set(CPACK_NSIS_CREATE_ICONS_EXTRA
  "CreateShortCut '$SMPROGRAMS\\\\$STARTMENU_FOLDER\\\\Zoomorph Studio.lnk' '$INSTDIR\\\\bin\\\\zoomorph-studio.exe'")
set(CPACK_NSIS_DELETE_ICONS_EXTRA
  "Delete '$SMPROGRAMS\\\\$START_MENU\\\\Zoomorph Studio.lnk'")
if(NOT EXISTS "${CPACK_NSIS_MUI_ICON}")
  unset(CPACK_NSIS_MUI_ICON)  # an .ico has to be made from the SVG on Windows
endif()

# ---- macOS (DragNDrop .dmg; Bundle generator settings for an .app): cannot be built here.
set(CPACK_DMG_VOLUME_NAME "Zoomorph ${PROJECT_VERSION}")
set(CPACK_DMG_FORMAT "UDZO")
set(CPACK_BUNDLE_NAME "Zoomorph Studio")
set(CPACK_BUNDLE_PLIST "${ZM_SOURCE_ROOT}/packaging/macos/Info.plist")
set(CPACK_BUNDLE_STARTUP_COMMAND "bin/zoomorph-studio")
# The Bundle generator needs an .icns (made from packaging/linux/org.zoomorph.Studio.svg
# with iconutil on macOS); DragNDrop does not.
set(CPACK_BUNDLE_ICON "${ZM_SOURCE_ROOT}/packaging/macos/zoomorph.icns")
if(NOT EXISTS "${CPACK_BUNDLE_ICON}")
  unset(CPACK_BUNDLE_ICON)
endif()

include(CPack)
