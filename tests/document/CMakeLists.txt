# The project document without a display: undo commands, project files, autosave,
# recent files, the background energy job.
if(NOT TARGET zm_document)
  return()
endif()
zm_add_qtest(test_document SOURCES test_document.cpp LIBS zm_document LABELS document TIMEOUT 600)
if(TARGET zm_plugins)
  add_dependencies(test_document zm_plugins)
endif()

# Crash-safe saving (issue 8): injected and real write failures; a helper process saving a
# project of a few MB, killed at every step of the write and by SIGKILL at spread delays.
zm_add_qtest(test_save_faults SOURCES test_save_faults.cpp LIBS zm_document LABELS document reliability TIMEOUT 120)
add_executable(zm_save_helper save_helper.cpp)
target_include_directories(zm_save_helper PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_link_libraries(zm_save_helper PRIVATE zm_projectfile Qt6::Core)
zm_project_target(zm_save_helper)
zm_add_qtest(test_kill_while_saving SOURCES test_kill_while_saving.cpp LIBS zm_projectfile LABELS document reliability
             TIMEOUT 300)
add_dependencies(test_kill_while_saving zm_save_helper)

# Issue 15: the same request through `zoomorph design` and through the studio's DesignJob.
zm_add_qtest(test_design_equivalence SOURCES test_design_equivalence.cpp LIBS zm_document LABELS document TIMEOUT 900)
add_dependencies(test_design_equivalence zoomorph)
if(TARGET zm_plugins)
  add_dependencies(test_design_equivalence zm_plugins)
endif()
target_compile_definitions(test_design_equivalence PRIVATE ZM_ZOOMORPH="$<TARGET_FILE:zoomorph>")
