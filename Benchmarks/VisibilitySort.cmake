# Visibility sorting: gum's MPVO / MPVOC / MPVONC / MPVONCC / centroid sort against VTK's
# vtkCellCenterDepthSort (timing and oracle violation rates).
if (TARGET VTK::RenderingCore AND TARGET gum::RenderingSorting)
  add_executable(gumBenchVisibilitySort "${CMAKE_CURRENT_LIST_DIR}/BenchVisibilitySort.cxx")
  # gumCoreTestSupport: the sort oracle and the sort tests' viewpoints (SortTestSupport.h)
  target_link_libraries(gumBenchVisibilitySort PRIVATE gumCore gumCoreTestSupport
    gum::RenderingSorting VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore)
endif ()
