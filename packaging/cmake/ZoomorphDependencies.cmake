# Third-party libraries. The Debian package names that provide them are listed in
# packaging/setup.sh; run it first on a fresh machine.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(assimp REQUIRED)
find_package(TBB REQUIRED)
find_package(embree 3 REQUIRED)  # target: embree
find_package(CGAL REQUIRED)      # target: CGAL::CGAL (header-only; keep it in few .cpp files)

# OpenVDB ships only a Find module, in a multiarch folder: find it, don't hard-code it.
file(GLOB _zm_openvdb_module_dirs
     /usr/lib/*/cmake/OpenVDB /usr/lib/cmake/OpenVDB /usr/local/lib/cmake/OpenVDB)
list(APPEND CMAKE_MODULE_PATH ${_zm_openvdb_module_dirs})
find_package(OpenVDB REQUIRED)

if(ZM_BUILD_GUI OR ZM_BUILD_TESTS)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Test Concurrent Svg)
endif()

# VTK for the workstation's viewport (app/render). Only the core rendering modules:
# Debian's GUISupportQt is built against Qt 5 and cannot be used (shared/notes/platform.md).
if(ZM_BUILD_GUI)
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonColor FiltersCore FiltersSources
    RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
    InteractionStyle InteractionWidgets)
endif()

# OpenSubdiv (Loop smoothing of results). Debian's OpenSubdivConfig.cmake names static
# libraries the package does not ship and fails, so find the shared CPU library directly.
find_path(ZM_OPENSUBDIV_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
find_library(ZM_OPENSUBDIV_CPU_LIBRARY NAMES osdCPU REQUIRED)
if(NOT TARGET zm::OpenSubdiv)
  add_library(zm::OpenSubdiv UNKNOWN IMPORTED)
  set_target_properties(zm::OpenSubdiv PROPERTIES IMPORTED_LOCATION ${ZM_OPENSUBDIV_CPU_LIBRARY}
                        INTERFACE_INCLUDE_DIRECTORIES ${ZM_OPENSUBDIV_INCLUDE_DIR})
endif()
