set(classes
  gumVisibilitySort
  gumVisibilitySortFilter)
vtk_module_add_module(gum::RenderingSorting
  CLASSES ${classes}
  SOURCES gumSortGlue.cxx
  # shared glue of the two classes and the statistics struct they hold; C++ only (not wrapped)
  NOWRAP_HEADERS gumSortGlue.h gumSortStatistics.h)
vtk_module_link(gum::RenderingSorting PRIVATE gumCore)
