# gumBenchEdgeCollapse: reduction against error and time, gum's edge collapses in the convexified
# mesh next to vtkUnstructuredGridQuadricDecimation (CSV on stdout).
if (TARGET VTK::FiltersCore AND TARGET VTK::CommonDataModel)
  add_executable(gumBenchEdgeCollapse "${CMAKE_CURRENT_LIST_DIR}/BenchEdgeCollapse.cxx")
  target_link_libraries(gumBenchEdgeCollapse PRIVATE gumCore VTK::CommonCore VTK::CommonDataModel
    VTK::FiltersCore)
  vtk_module_autoinit(TARGETS gumBenchEdgeCollapse MODULES VTK::CommonDataModel VTK::FiltersCore)
endif ()
