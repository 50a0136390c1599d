vtk_module_add_module(gum::FiltersConvexify
  CLASSES gumConvexify gumEdgeCollapse)
vtk_module_link(gum::FiltersConvexify PRIVATE gumCore)
