set(classes
  gumCleanTetrahedra
  gumMeshProperties
  gumTetrahedralize)
vtk_module_add_module(gum::FiltersTetrahedra
  CLASSES ${classes})
vtk_module_link(gum::FiltersTetrahedra PRIVATE gumCore)
