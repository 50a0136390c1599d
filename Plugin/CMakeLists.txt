# The gum ParaView plugin: every gum VTK module (built at top level) plus the ServerManager XML
# files of this folder (one per topic).
file(GLOB gum_plugin_xml CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.xml")
paraview_add_plugin(gumPlugin
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES ${gum_modules}
  SERVER_MANAGER_XML ${gum_plugin_xml})
