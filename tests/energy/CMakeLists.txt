set(_p ${CMAKE_SOURCE_DIR}/plugins)
zm_add_qtest(test_energy_terms SOURCES test_energy_terms.cpp
  ${_p}/energy-base-deformation/BaseDeformationTerm.cpp ${_p}/energy-gash/GashTerm.cpp
  ${_p}/energy-attachment/AttachmentTerm.cpp ${_p}/energy-coincidence/CoincidenceTerm.cpp ${_p}/energy-standing/StandingTerm.cpp
  ${_p}/energy-registration/RegistrationTerm.cpp ${_p}/energy-visual-salience/VisualSalienceTerm.cpp
  LIBS zm_sdk)
target_include_directories(test_energy_terms PRIVATE ${_p})

zm_add_qtest(test_energy_evaluator SOURCES test_energy_evaluator.cpp LIBS zm_energy zm_library TIMEOUT 900)
add_dependencies(test_energy_evaluator zm_plugins)
target_compile_definitions(test_energy_evaluator PRIVATE ZM_PLUGIN_DIR="${ZM_PLUGIN_OUTPUT_DIR}")

zm_add_qtest(test_configuration_json SOURCES test_configuration_json.cpp LIBS zm_energy)
