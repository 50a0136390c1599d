# The gum ParaView plugin: the gum VTK modules (built at top level) plus their ServerManager XML.
paraview_add_plugin(gumPlugin
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES gum::FiltersTetrahedra gum::FiltersSources
  SERVER_MANAGER_XML gumFilters.xml gumSources.xml)
