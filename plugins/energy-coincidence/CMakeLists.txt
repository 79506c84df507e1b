zm_add_plugin(zm_energy_coincidence SOURCES CoincidenceTerm.cpp Plugin.cpp
              MANIFEST ${CMAKE_CURRENT_SOURCE_DIR}/energy-coincidence.zmplugin.json.in)
