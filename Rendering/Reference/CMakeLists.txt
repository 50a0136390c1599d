set(classes
  gumImageMetrics
  gumReferenceRenderer)
vtk_module_add_module(gum::RenderingReference
  CLASSES ${classes})
vtk_module_link(gum::RenderingReference PRIVATE gumCore)
