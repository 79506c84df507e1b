# The out-of-tree example plugin (plugins/example-stability), compiled here against the
# in-tree SDK and checked on hand-made inputs. Its out-of-tree build against the installed
# package is packaging/package-test.sh.
set(_ex ${CMAKE_SOURCE_DIR}/plugins/example-stability)
zm_add_qtest(test_stability_term SOURCES test_stability_term.cpp
  ${_ex}/StabilityTerm.cpp ${_ex}/Plugin.cpp LIBS zm_sdk TIMEOUT 60)
target_include_directories(test_stability_term PRIVATE ${_ex})
