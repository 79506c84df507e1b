# app/document: the project document of the workstation — shapes opened, base and animal
# chosen, annotations, design parameters — with every mutation an undoable command,
# project files, autosave/recovery, recent files, the shape catalogue and the background
# jobs. Qt Core/Gui only (no Widgets, no VTK): it can be tested without a display.
#
# zm_projectfile: the project-file reader and writer alone (QtCore + zm_shape), so that the
# libFuzzer target tests/fuzz/fuzz_project needs neither Qt Gui nor the rest of the engine.
set(ZM_PROJECTFILE_SOURCES ProjectFile.cpp ProjectFile.h ShapeSource.cpp ShapeSource.h)
add_library(zm_projectfile STATIC ${ZM_PROJECTFILE_SOURCES})
target_include_directories(zm_projectfile PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(zm_projectfile PUBLIC zm_shape zm_io Qt6::Core)
zm_project_target(zm_projectfile)

file(GLOB ZM_DOCUMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(REMOVE_ITEM ZM_DOCUMENT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ProjectFile.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ShapeSource.cpp)
add_library(zm_document STATIC ${ZM_DOCUMENT_SOURCES})
set_target_properties(zm_document PROPERTIES AUTOMOC ON)
target_include_directories(zm_document PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(zm_document
  PUBLIC zm_projectfile zm_shape zm_library zm_annotate zm_catalog zm_energy zm_optimize zm_merge zm_quality zm_run zm_raster Qt6::Core Qt6::Gui Qt6::Concurrent)
zm_project_target(zm_document)
