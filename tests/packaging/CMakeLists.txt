# The out-of-tree example plugin (plugins/example-stability), compiled here against the
# in-tree SDK and checked on hand-made inputs. Its out-of-tree build against the installed
# package is packaging/package-test.sh.
set(_ex ${CMAKE_SOURCE_DIR}/plugins/example-stability)
zm_add_qtest(test_stability_term SOURCES test_stability_term.cpp
  ${_ex}/StabilityTerm.cpp ${_ex}/Plugin.cpp LIBS zm_sdk TIMEOUT 60)
target_include_directories(test_stability_term PRIVATE ${_ex})

# The translation catalogues load, translate and cover the GUI's strings (translations/).
if(TARGET zm_translations)
  find_program(ZM_LUPDATE NAMES lupdate-qt6 lupdate HINTS /usr/lib/qt6/bin)
  if(NOT ZM_LUPDATE)
    set(ZM_LUPDATE "")
  endif()
  zm_add_qtest(test_translations SOURCES test_translations.cpp TIMEOUT 300)
  add_dependencies(test_translations zm_translations)
  target_compile_definitions(test_translations PRIVATE
    ZM_TRANSLATIONS_DIR="${ZM_TRANSLATIONS_OUTPUT_DIR}"
    ZM_TS_DIR="${CMAKE_SOURCE_DIR}/translations"
    ZM_SOURCE_ROOT="${CMAKE_SOURCE_DIR}"
    ZM_LUPDATE="${ZM_LUPDATE}")
endif()
