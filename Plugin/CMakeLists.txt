# The gum ParaView plugin (gumPlugin). One rule for what lives here:
#   Plugin/gum<Topic>.xml   ServerManager XML of the classes of the gum VTK modules (Filters/,
#                           Rendering/; built at top level, wrapped into `import gum` too)
#   Plugin/<Topic>PV/       a ParaView-only VTK module gum::<Topic>PV (classes that derive from
#                           ParaView's, e.g. representations) with the XML of its proxies beside
#                           it; built here, so it is not part of the Python package
file(GLOB gum_plugin_xml CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.xml")
set(gum_plugin_modules ${gum_modules})
set(gum_plugin_module_files)
# SortingPV: "Volume (gum exact sort)", VTK's projected tetrahedra with gum's sort.
# VolumePV: "gum Volume", gum's own mapper (needs its OpenGL implementation).
set(gum_pv_modules SortingPV)
if (TARGET gum::RenderingVolumeOpenGL2)
  list(APPEND gum_pv_modules VolumePV)
endif ()
foreach (pv_module IN LISTS gum_pv_modules)
  list(APPEND gum_plugin_modules gum::${pv_module})
  list(APPEND gum_plugin_module_files "${CMAKE_CURRENT_SOURCE_DIR}/${pv_module}/vtk.module")
  file(GLOB pv_xml "${CMAKE_CURRENT_SOURCE_DIR}/${pv_module}/*.xml")
  list(APPEND gum_plugin_xml ${pv_xml})
endforeach ()
paraview_add_plugin(gumPlugin
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  VERSION "${PROJECT_VERSION}"
  MODULES ${gum_plugin_modules}
  MODULE_FILES ${gum_plugin_module_files}
  SERVER_MANAGER_XML ${gum_plugin_xml})
