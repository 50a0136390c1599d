set(classes
  gumPreIntegrationTable)
vtk_module_add_module(gum::RenderingVolume
  CLASSES ${classes}
  SOURCES gumTransferFunctionAdapter.cxx
  # vtkVolumeProperty -> gum::TransferFunction, shared with the other gum modules; C++ only
  NOWRAP_HEADERS gumTransferFunctionAdapter.h)
vtk_module_link(gum::RenderingVolume PRIVATE gumCore)
