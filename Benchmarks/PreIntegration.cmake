# gumBenchPreIntegration: table build time against table error for every gum pre-integration
# method and resolution, next to VTK's vtkUnstructuredGridPreIntegration (same transfer function,
# same resolution) in the same run.
if (TARGET VTK::RenderingVolume AND TARGET VTK::RenderingVolumeOpenGL2 AND
    TARGET gum::RenderingVolume)
  add_executable(gumBenchPreIntegration "${CMAKE_CURRENT_LIST_DIR}/BenchPreIntegration.cxx")
  target_link_libraries(gumBenchPreIntegration PRIVATE gumCore gum::RenderingVolume
    VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingVolume
    VTK::RenderingVolumeOpenGL2)
endif ()
