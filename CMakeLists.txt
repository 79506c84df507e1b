# Zoomorph — computational zoomorphic design workstation.
# One superproject: engine (headless core), CLI, GUI, SDK, plugins, tests, benchmarks.
cmake_minimum_required(VERSION 3.22)

# VTK's exported targets reference MPI::MPI_C, so the C language must be enabled
# (see shared/notes/platform.md).
project(Zoomorph VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Computational zoomorphic design (after Duncan et al. 2015)")

option(ZM_BUILD_GUI        "Build the Qt 6 / VTK workstation (zoomorph-studio)" ON)
option(ZM_BUILD_TESTS      "Build the Qt Test suite and register it with CTest" ON)
option(ZM_BUILD_BENCHMARKS "Build the benchmark programs"                         ON)
option(ZM_WARNINGS_AS_ERRORS "Treat warnings in the project's own code as errors" OFF)
option(ZM_SANITIZE         "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# ccache makes rebuilds cheap when present; never required.
find_program(ZM_CCACHE ccache)
if(ZM_CCACHE)
  set(CMAKE_C_COMPILER_LAUNCHER   "${ZM_CCACHE}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${ZM_CCACHE}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/packaging/cmake")
include(ZoomorphWarnings)
include(ZoomorphDependencies)

set(ZM_SOURCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}")
# Output binaries side by side so plugins are found "next to the executable".
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

add_subdirectory(sdk)
add_subdirectory(app)
add_subdirectory(plugins)
# Translations, desktop files, docs and CPack (DEB, TGZ; NSIS and DragNDrop settings): issue 9.
include(ZoomorphPackaging)

if(ZM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
