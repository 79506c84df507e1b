# Qt Test programs registered with CTest. Each tests/<area>/CMakeLists.txt calls
# zm_add_qtest(). Tests that need ../shared/data skip with a printed reason when absent.
set(CMAKE_AUTOMOC ON)
get_filename_component(ZM_SHARED_DATA_DIR "${ZM_SOURCE_ROOT}/../shared/data" ABSOLUTE)

# Tests of work in progress that do not pass yet are listed here with the reason; CTest
# reports them as "Not Run (Disabled)" so they stay visible. Remove an entry as soon as
# its test passes.
set(ZM_TESTS_IN_PROGRESS
  # test_name            reason
)

# zm_add_qtest(NAME SOURCES a.cpp b.cpp LIBS zm_io ... [LABELS l] [TIMEOUT s] [GUI])
function(zm_add_qtest name)
  cmake_parse_arguments(T "GUI" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
  target_link_libraries(${name} PRIVATE Qt6::Test Qt6::Core ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    ZM_SHARED_DATA_DIR="${ZM_SHARED_DATA_DIR}"
    ZM_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
  zm_project_target(${name})
  if(T_GUI)
    add_test(NAME ${name} COMMAND xvfb-run -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:${name}>)
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS "${T_LABELS}")
  list(FIND ZM_TESTS_IN_PROGRESS ${name} _zm_wip)
  if(_zm_wip GREATER -1)
    math(EXPR _zm_wip "${_zm_wip} + 1")
    list(GET ZM_TESTS_IN_PROGRESS ${_zm_wip} _zm_reason)
    set_tests_properties(${name} PROPERTIES DISABLED TRUE)
    message(STATUS "Zoomorph: test ${name} disabled (in progress): ${_zm_reason}")
  endif()
endfunction()

# zm_example_plugin(TARGET DIR MANIFEST OUTPUT_DIR SOURCES...): an outsiders' example plugin
# (plugins/example-*) compiled against the in-tree SDK into a folder of its own (not
# bin/plugins, so only the tests that ask for it by plugin path load it).
function(zm_example_plugin target dir manifest outdir)
  list(TRANSFORM ARGN PREPEND "${dir}/")
  add_library(${target} MODULE ${ARGN})
  target_link_libraries(${target} PRIVATE zm_sdk)
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${outdir}" PREFIX "lib"
                        CXX_VISIBILITY_PRESET hidden)
  file(READ ${dir}/${manifest} _text)
  string(REPLACE "@ZM_PLUGIN_LIBRARY@" "lib${target}.so" _text "${_text}")
  string(REGEX REPLACE "\\.in$" "" _name "${manifest}")
  file(WRITE "${outdir}/${_name}" "${_text}")
endfunction()

# Every tests/<area>/ with a CMakeLists.txt is a test area.
file(GLOB _zm_test_areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_area ${_zm_test_areas})
  if(IS_DIRECTORY ${_area} AND EXISTS ${_area}/CMakeLists.txt)
    add_subdirectory(${_area})
  endif()
endforeach()

