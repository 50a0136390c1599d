# C++-only glue between VTK data and the VTK-free core (EXCLUDE_WRAP in vtk.module: not part of
# the Python package nor of the plugin's client-server wrapping). One class or topic per file;
# every gum module that reaches the core depends on it, privately where its headers allow.
set(classes
  gumCellHelpers
  gumImageDataAdapter
  gumProgressAdapter
  gumStatusAdapter
  gumTetMeshAdapter)
vtk_module_add_module(gum::FiltersAdaptors
  CLASSES ${classes})
vtk_module_link(gum::FiltersAdaptors PRIVATE gumCore)
