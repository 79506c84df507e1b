zm_add_plugin(zm_energy_attachment SOURCES AttachmentTerm.cpp Plugin.cpp
              MANIFEST ${CMAKE_CURRENT_SOURCE_DIR}/energy-attachment.zmplugin.json.in)
