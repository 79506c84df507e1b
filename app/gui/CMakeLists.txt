# app/gui: the Qt 6 Widgets workstation, `zoomorph-studio`. Everything but main.cpp is
# the zm_studio library, so the GUI tests drive the same MainWindow.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
file(GLOB ZM_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(REMOVE_ITEM ZM_GUI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(zm_studio STATIC ${ZM_GUI_SOURCES} ${ZM_SOURCE_ROOT}/resources/zoomorph.qrc)
target_include_directories(zm_studio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(zm_studio PUBLIC zm_document zm_render zm_graph zm_batch Qt6::Widgets Qt6::Concurrent Qt6::Svg)
zm_project_target(zm_studio)

add_executable(zoomorph-studio main.cpp)
target_link_libraries(zoomorph-studio PRIVATE zm_studio)
zm_project_target(zoomorph-studio)
install(TARGETS zoomorph-studio RUNTIME DESTINATION bin)
# Running the studio from the build tree needs the plugins beside it (bin/plugins).
if(TARGET zm_plugins)
  add_dependencies(zoomorph-studio zm_plugins)
endif()
