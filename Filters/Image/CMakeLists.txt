set(classes
  gumAdaptiveVolumeTexture
  gumCriticalPoints
  gumImageSource
  gumTopologyGuidedDownsampling)
vtk_module_add_module(gum::FiltersImage
  CLASSES ${classes})
vtk_module_link(gum::FiltersImage PRIVATE gumCore)
