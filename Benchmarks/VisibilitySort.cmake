# Visibility sorting: gum's MPVO / MPVOC / MPVONC / MPVONCC / centroid sort against VTK's
# vtkCellCenterDepthSort (timing and oracle violation rates).
if (TARGET VTK::RenderingCore AND TARGET gum::RenderingSorting)
  add_executable(gumBenchVisibilitySort "${CMAKE_CURRENT_LIST_DIR}/BenchVisibilitySort.cxx")
  target_link_libraries(gumBenchVisibilitySort PRIVATE gumCore gum::RenderingSorting
    VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore)
  # SortTestSupport.h: the random viewpoints of the sort tests, shared with the benchmark
  target_include_directories(gumBenchVisibilitySort PRIVATE
    "${PROJECT_SOURCE_DIR}/Filters/Core/Testing")
endif ()
