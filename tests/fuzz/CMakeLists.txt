# libFuzzer targets, one per parser (docs/reliability.md). Off by default; built and run
# by packaging/fuzz.sh in its own build folder with Clang:
#   -DCMAKE_CXX_COMPILER=clang++ -DZM_FUZZ=ON
#   -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined"  (instruments the parsers)
# Seed corpora: tests/fuzz/corpus/<target>/ (fuzz_ prefix dropped).
option(ZM_FUZZ "Build the libFuzzer targets in tests/fuzz (Clang only)" OFF)
if(NOT ZM_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ZM_FUZZ needs Clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CMAKE_AUTOMOC OFF)

add_custom_target(zm_fuzz_targets)
function(zm_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(fuzz_${name} fuzz_${name}.cpp ${F_SOURCES})
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                         -fno-omit-frame-pointer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  add_dependencies(zm_fuzz_targets fuzz_${name})
endfunction()

zm_fuzz_target(off  LIBS zm_io)
zm_fuzz_target(obj  LIBS zm_io)
zm_fuzz_target(ply  LIBS zm_io)
zm_fuzz_target(stl  LIBS zm_io)
zm_fuzz_target(gltf LIBS zm_io)
zm_fuzz_target(seg  LIBS zm_shape)
zm_fuzz_target(tgf  LIBS zm_shape)
zm_fuzz_target(dmat LIBS zm_shape)
zm_fuzz_target(shape_json LIBS zm_shape)
zm_fuzz_target(plugin_manifest LIBS zm_pluginhost)
# The configuration reader alone: zm_energy would pull in Embree, CGAL and the renderer.
zm_fuzz_target(configuration SOURCES ${ZM_SOURCE_ROOT}/app/engine/energy/ConfigurationJson.cpp
               LIBS zm_io nlohmann_json::nlohmann_json)
# The project file: ProjectFile.cpp compiled in (app/document, which needs Qt Gui and the
# engine, is not configured in this GUI-less build; zm_projectfile is the same file set).
zm_fuzz_target(project SOURCES ${ZM_SOURCE_ROOT}/app/document/ProjectFile.cpp ${ZM_SOURCE_ROOT}/app/document/ShapeSource.cpp
               LIBS zm_shape zm_io Qt6::Core)
target_include_directories(fuzz_project PRIVATE ${ZM_SOURCE_ROOT}/app ${ZM_SOURCE_ROOT}/tests/support)
