set(classes
  gumPreIntegratedProjectedTetrahedraMapper
  gumPreIntegratedVolumeMapper
  gumPreIntegrationTable
  gumTetrahedralRayCastMapper)
# The module header of an IMPLEMENTABLE / IMPLEMENTS module uses VTK_MODULE_AUTOINIT: it
# must include vtkAutoInit.h (VTK sets this property for its own modules).
set_property(GLOBAL PROPERTY _vtk_module_autoinit_include "\"vtkAutoInit.h\"")
vtk_module_add_module(gum::RenderingVolume
  CLASSES ${classes}
  SOURCES gumTransferFunctionAdapter.cxx gumTransferFunctionTableCache.cxx gumVolumeRenderFrame.cxx
    gumIsosurfaceLightingAdapter.cxx
  # vtkVolumeProperty -> gum::TransferFunction, shared with the other gum modules, and the
  # table cache every gum renderer uses (property -> function -> tables); C++ only.
  # gumVolumeRenderFrame.h (what every mapper prepares for its device implementation) and
  # gumProjectedTetrahedraFrame.h (what the projected-tetrahedra mapper adds); C++ only.
  NOWRAP_HEADERS
    gumTransferFunctionAdapter.h
    gumTransferFunctionTableCache.h
    gumVolumeRenderFrame.h
    gumProjectedTetrahedraFrame.h
    gumTetrahedralRayCastFrame.h
    gumPreIntegratedVolumeFrame.h
    gumIsosurfaceLightingAdapter.h)
vtk_module_link(gum::RenderingVolume PRIVATE gumCore)
