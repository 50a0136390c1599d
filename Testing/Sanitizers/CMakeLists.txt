# The sanitizer build of Sanitizers.Core (issue 14 item 3), configured by RunSanitizers.cmake in
# build/sanitizers with -fsanitize=address,undefined: the VTK-free core (Filters/Core: gumCore,
# gumCoreTests, gumFuzz and their ctest tests) and, when VTK_DIR is given, the VTK filter wrappers
# that run without OpenGL (tetrahedralize, clean, properties, convexify, edge collapse, the mesh
# source, the sort filter, the reference renderer and the device-free gum::RenderingVolume it
# needs) linked against the uninstrumented system VTK, with the driver gumSanitizeFilters that
# runs each filter on the bad-input corpus. Only these are built: no Python wrapping, no mapper,
# no plugin.
cmake_minimum_required(VERSION 3.16)
project(gumSanitizers LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
option(BUILD_TESTING "Build the tests" ON)
include(CTest)
get_filename_component(gum_source_dir "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)

find_package(glm REQUIRED)
find_package(CGAL REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
add_subdirectory("${gum_source_dir}/Filters/Core" core)

# ---- the VTK filters (only with -DVTK_DIR=...: the main build passes its own) ---------------------
option(GUM_SANITIZE_FILTERS "Build the VTK filters and gumSanitizeFilters" ON)
if (NOT GUM_SANITIZE_FILTERS OR NOT VTK_DIR)
  message(STATUS "gumSanitizers: the VTK filters are not built (no VTK_DIR)")
  return ()
endif ()
set(BUILD_SHARED_LIBS ON)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonMisc ParallelCore
  RenderingCore RenderingVolume)
set(gum_sanitized_modules
  Filters/Adaptors Filters/Tetrahedra Filters/Convexify Filters/EdgeCollapse Filters/Sources
  Rendering/Sorting Rendering/Volume Rendering/Reference)
set(gum_module_files)
foreach (m IN LISTS gum_sanitized_modules)
  list(APPEND gum_module_files "${gum_source_dir}/${m}/vtk.module")
endforeach ()
vtk_module_scan(
  MODULE_FILES     ${gum_module_files}
  WANT_BY_DEFAULT  ON
  PROVIDES_MODULES gum_modules
  ENABLE_TESTS     OFF)
include(GNUInstallDirs)
# one translation unit per module (VTK's headers parsed 8 times, not 23): the build of the
# filters costs about a third of the per-file one
set(CMAKE_UNITY_BUILD ON)
# the main build's library names (GUM_VERSION: its project version), so that these instrumented
# libraries can stand in for its own under LD_LIBRARY_PATH (Documentation/robustness.md)
set(gum_version_args)
if (GUM_VERSION)
  set(gum_version_args VERSION "${GUM_VERSION}" SOVERSION "0")
endif ()
vtk_module_build(
  MODULES ${gum_modules}
  ${gum_version_args}
  INSTALL_HEADERS OFF
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/gum"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/gum")
set(CMAKE_UNITY_BUILD OFF)
# the wrappers are thin glue around the (-O1) core: -O0 compiles faster and checks the same
foreach (m IN LISTS gum_modules)
  get_target_property(target "${m}" ALIASED_TARGET)
  target_compile_options("${target}" PRIVATE -O0)
endforeach ()

add_executable(gumSanitizeFilters "${CMAKE_CURRENT_SOURCE_DIR}/gumSanitizeFilters.cxx")
target_link_libraries(gumSanitizeFilters PRIVATE
  gum::FiltersTetrahedra gum::FiltersConvexify gum::FiltersEdgeCollapse gum::FiltersSources
  gum::RenderingSorting gum::RenderingReference gum::FiltersAdaptors gumCore
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::RenderingCore
  VTK::RenderingVolume)

set(corpus "${gum_source_dir}/Testing/Data/FuzzCorpus")
# every corpus file and the in-memory bad-input cases through every filter; any sanitizer report,
# crash or broken output contract fails
add_test(NAME Sanitizers.Filters COMMAND gumSanitizeFilters --corpus "${corpus}")
set_tests_properties(Sanitizers.Filters PROPERTIES LABELS "Sanitizers" TIMEOUT 600)
# negative controls: each must produce the sanitizer report named (else the instrumentation or
# the options do not reach gum's filter code and the test above proves nothing)
add_test(NAME Sanitizers.Filters.ControlOverflow
  COMMAND gumSanitizeFilters --negative-control overflow)
set_tests_properties(Sanitizers.Filters.ControlOverflow PROPERTIES LABELS "Sanitizers"
  PASS_REGULAR_EXPRESSION "AddressSanitizer: heap-buffer-overflow.*gum::TetMesh::Validate")
add_test(NAME Sanitizers.Filters.ControlLeak COMMAND gumSanitizeFilters --negative-control leak)
set_tests_properties(Sanitizers.Filters.ControlLeak PROPERTIES LABELS "Sanitizers"
  PASS_REGULAR_EXPRESSION "LeakSanitizer: detected memory leaks.*gumCleanTetrahedra::New")
add_test(NAME Sanitizers.Filters.ControlUndefined
  COMMAND gumSanitizeFilters --negative-control undefined)
set_tests_properties(Sanitizers.Filters.ControlUndefined PROPERTIES LABELS "Sanitizers"
  PASS_REGULAR_EXPRESSION "runtime error: signed integer overflow")
