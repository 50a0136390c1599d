vtk_module_add_module(gum::FiltersConvexify
  CLASSES gumConvexify)
vtk_module_link(gum::FiltersConvexify PRIVATE gumCore)
