# gumCore: the VTK-free C++17 algorithms. Never includes VTK (CI greps for it).
# Builds inside the gum project, or alone (cmake -S Filters/Core) for quick core-only work.
cmake_minimum_required(VERSION 3.16)
if (CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(gumCore LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  if (NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif ()
  option(BUILD_TESTING "Build the tests" ON)
  include(CTest)
  find_package(glm REQUIRED)
  find_package(CGAL REQUIRED)
  find_package(Threads REQUIRED)
  if (BUILD_TESTING)
    find_package(GTest REQUIRED)
  endif ()
endif ()

# every gum/*.cxx is part of the core (one algorithm per file pair); CONFIGURE_DEPENDS re-globs
# when files are added
file(GLOB gum_core_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/gum/*.cxx")
add_library(gumCore STATIC ${gum_core_sources})
add_library(gum::Core ALIAS gumCore)
target_include_directories(gumCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(gumCore PUBLIC glm::glm Threads::Threads PRIVATE CGAL::CGAL)
# TetGen 1.5 (Debian libtet1.5-dev: tetgen.h + libtet, no CMake config) for gum/Convexify.cxx;
# TETLIBRARY makes TetGen throw an int on errors instead of calling exit()
find_path(GUM_TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(GUM_TETGEN_LIBRARY NAMES tet tetgen REQUIRED)
target_include_directories(gumCore PRIVATE "${GUM_TETGEN_INCLUDE_DIR}")
target_compile_definitions(gumCore PRIVATE TETLIBRARY)
target_link_libraries(gumCore PRIVATE "${GUM_TETGEN_LIBRARY}")
# OpenMesh 9 for gum/BoundarySurface.cxx (the boundary as a half-edge mesh). CONFIG: CGAL ships a
# FindOpenMesh.cmake that does not work with Debian's OpenMesh
find_package(OpenMesh CONFIG REQUIRED)
target_link_libraries(gumCore PRIVATE OpenMeshCore)
target_compile_features(gumCore PUBLIC cxx_std_17)
# the core is linked into shared VTK modules
set_target_properties(gumCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(gumCore PRIVATE -Wall -Wextra)
  # generated meshes must not depend on whether the compiler fuses multiply-adds
  set_source_files_properties(gum/Generators.cxx PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
  # AdaptiveLookup must compute what gumAdaptiveTextureLookup.glsl computes, operation by operation
  set_source_files_properties(gum/AdaptiveVolumeTexture.cxx PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif ()

# Testing/: the test-support library gumCoreTestSupport (also linked by the benchmarks) and,
# with BUILD_TESTING, the core tests
if (BUILD_TESTING OR GUM_BUILD_BENCHMARKS)
  add_subdirectory(Testing)
endif ()
