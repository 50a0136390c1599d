set(classes
  gumVisibilitySort
  gumVisibilitySortFilter)
vtk_module_add_module(gum::RenderingSorting
  CLASSES ${classes}
  SOURCES gumSortGlue.cxx
  # shared glue of the two classes; C++ only (not wrapped)
  NOWRAP_HEADERS gumSortGlue.h)
vtk_module_link(gum::RenderingSorting PRIVATE gumCore)
