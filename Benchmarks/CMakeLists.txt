# Benchmark programs (not tests): run with scripts/benchmark.sh; results (CSV + plots) go to
# Documentation/benchmarks/.
add_executable(gumBenchMeshModel BenchMeshModel.cxx)
target_link_libraries(gumBenchMeshModel PRIVATE gumCore)

if (TARGET VTK::FiltersGeneral AND TARGET VTK::FiltersCore)
  add_executable(gumBenchFiltersVsVTK BenchFiltersVsVTK.cxx)
  target_link_libraries(gumBenchFiltersVsVTK PRIVATE gumCore gum::FiltersTetrahedra
    gum::FiltersSources VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral)
endif ()
