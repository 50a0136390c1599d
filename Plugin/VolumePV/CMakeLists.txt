# Built by paraview_add_plugin (MODULE_FILES in Plugin/CMakeLists.txt): ParaView-only, so it is
# left out of the Python package (Python users take the mapper itself from `gum`).
vtk_module_add_module(gum::VolumePV
  CLASSES gumUnstructuredGridVolumeRepresentation gumImageVolumeRepresentation)
# gum's mapper is abstract: its OpenGL implementation registers itself through VTK's object
# factory when gum::RenderingVolumeOpenGL2 is initialised.
vtk_module_autoinit(TARGETS VolumePV MODULES gum::RenderingVolumeOpenGL2)
