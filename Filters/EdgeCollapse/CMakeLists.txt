vtk_module_add_module(gum::FiltersEdgeCollapse
  CLASSES gumEdgeCollapse)
vtk_module_link(gum::FiltersEdgeCollapse PRIVATE gumCore)
