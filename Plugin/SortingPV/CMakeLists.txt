# Built by paraview_add_plugin (MODULE_FILES in Plugin/CMakeLists.txt): ParaView-only, so it is
# left out of the Python package (Python users take gumVisibilitySort itself from `gum`).
vtk_module_add_module(gum::SortingPV
  CLASSES gumSortedVolumeRepresentation)
