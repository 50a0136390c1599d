vtk_module_add_module(gum::FiltersSources
  CLASSES gumMeshSource)
vtk_module_link(gum::FiltersSources PRIVATE gumCore)
