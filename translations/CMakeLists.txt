# Qt translation catalogues of the workstation: German and Simplified Chinese. The .ts
# files are updated from the sources with lupdate (translations/README.md) and compiled
# here to .qm files in <build>/share/zoomorph/translations — beside bin/ as in the
# installed layout (<prefix>/share/zoomorph/translations), so <exe>/../share/zoomorph/
# translations finds them in the build tree, the .deb and the tarball alike.
find_package(Qt6 COMPONENTS LinguistTools QUIET)
if(NOT Qt6LinguistTools_FOUND)
  message(STATUS "Zoomorph: Qt6 LinguistTools not found (qt6-l10n-tools, qt6-tools-dev): no .qm catalogues")
  return()
endif()

set(ZM_TRANSLATIONS_OUTPUT_DIR "${CMAKE_BINARY_DIR}/share/zoomorph/translations" CACHE INTERNAL "")
set(ZM_TS_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/zoomorph_de.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/zoomorph_zh_CN.ts)
set_source_files_properties(${ZM_TS_FILES} PROPERTIES OUTPUT_LOCATION "${ZM_TRANSLATIONS_OUTPUT_DIR}")
qt6_add_translation(ZM_QM_FILES ${ZM_TS_FILES})
add_custom_target(zm_translations ALL DEPENDS ${ZM_QM_FILES})

# Every context of the catalogues, one per line: the workstation looks a message up under
# these when the context tr() asks for is not the one lupdate filed it under
# (app/gui/LanguageSettings.cpp explains the cases).
set(_zm_contexts "")
foreach(_ts ${ZM_TS_FILES})
  file(STRINGS ${_ts} _names REGEX "<name>[^<]+</name>")
  foreach(_n ${_names})
    string(REGEX REPLACE ".*<name>([^<]+)</name>.*" "\\1" _n "${_n}")
    list(APPEND _zm_contexts "${_n}")
  endforeach()
endforeach()
list(REMOVE_DUPLICATES _zm_contexts)
list(JOIN _zm_contexts "\n" _zm_contexts_text)
file(WRITE ${ZM_TRANSLATIONS_OUTPUT_DIR}/zoomorph_contexts.txt "${_zm_contexts_text}\n")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ZM_TS_FILES})
install(FILES ${ZM_QM_FILES} ${ZM_TRANSLATIONS_OUTPUT_DIR}/zoomorph_contexts.txt DESTINATION share/zoomorph/translations)
