zm_add_plugin(zm_energy_standing SOURCES StandingTerm.cpp Plugin.cpp
              MANIFEST ${CMAKE_CURRENT_SOURCE_DIR}/energy-standing.zmplugin.json.in)
