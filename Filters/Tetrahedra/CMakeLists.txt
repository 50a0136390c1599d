set(classes
  gumCleanTetrahedra
  gumMeshProperties
  gumTetrahedralize)
vtk_module_add_module(gum::FiltersTetrahedra
  CLASSES ${classes}
  SOURCES gumTetMeshAdapter.cxx
  # glue to the core, shared with the other gum modules; C++ only (not wrapped)
  NOWRAP_HEADERS gumTetMeshAdapter.h)
vtk_module_link(gum::FiltersTetrahedra PRIVATE gumCore)
