# The gum ParaView plugin: every gum VTK module (built at top level) plus the ServerManager XML
# files of this folder (one per topic).
file(GLOB gum_plugin_xml CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.xml")
# gum's volume mapper as the "gum Volume" representation: a ParaView-only module (built here,
# not part of the Python package) and its XML. Its classes must exist on the client too.
set(gum_plugin_modules ${gum_modules})
set(gum_plugin_module_files)
if (TARGET gum::RenderingVolumeOpenGL2)
  list(APPEND gum_plugin_modules gum::VolumePV)
  list(APPEND gum_plugin_module_files "${CMAKE_CURRENT_SOURCE_DIR}/VolumePV/vtk.module")
  list(APPEND gum_plugin_xml "${CMAKE_CURRENT_SOURCE_DIR}/VolumePV/gumVolume.xml")
endif ()
paraview_add_plugin(gumPlugin
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  VERSION "${PROJECT_VERSION}"
  MODULES ${gum_plugin_modules}
  MODULE_FILES ${gum_plugin_module_files}
  SERVER_MANAGER_XML ${gum_plugin_xml})
