set(classes
  gumPreIntegratedProjectedTetrahedraMapper
  gumPreIntegrationTable
  gumTetrahedralRayCastMapper)
# The module header of an IMPLEMENTABLE / IMPLEMENTS module uses VTK_MODULE_AUTOINIT: it
# must include vtkAutoInit.h (VTK sets this property for its own modules).
set_property(GLOBAL PROPERTY _vtk_module_autoinit_include "\"vtkAutoInit.h\"")
vtk_module_add_module(gum::RenderingVolume
  CLASSES ${classes}
  SOURCES gumTransferFunctionAdapter.cxx
  # vtkVolumeProperty -> gum::TransferFunction, shared with the other gum modules; C++ only.
  # gumPreIntegratedProjectedTetrahedraFrame.h: what the mapper prepares for its device
  # implementation (gum::RenderingVolumeOpenGL2); C++ only.
  NOWRAP_HEADERS
    gumTransferFunctionAdapter.h
    gumPreIntegratedProjectedTetrahedraFrame.h
    gumTetrahedralRayCastFrame.h)
vtk_module_link(gum::RenderingVolume PRIVATE gumCore)
