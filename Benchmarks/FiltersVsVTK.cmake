if (TARGET VTK::FiltersGeneral AND TARGET VTK::FiltersCore)
  add_executable(gumBenchFiltersVsVTK "${CMAKE_CURRENT_LIST_DIR}/BenchFiltersVsVTK.cxx")
  target_link_libraries(gumBenchFiltersVsVTK PRIVATE gumCore gum::FiltersAdaptors
    gum::FiltersTetrahedra gum::FiltersSources VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral)
endif ()
