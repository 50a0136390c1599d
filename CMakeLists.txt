cmake_minimum_required(VERSION 3.16)
project(gum VERSION 0.1.0 LANGUAGES C CXX)

# gum: volume rendering for Geometrically Unpleasant Meshes.
# One configure builds: the VTK-free core (Filters/Core), the VTK modules that wrap it, their
# Python package `gum`, the ParaView plugin, and every test.

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(BUILD_TESTING "Build the tests" ON)
# vtk_module_build makes static libraries unless this is ON; the Python wrapping and the
# ParaView plugin need shared module libraries.
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(GUM_BUILD_PLUGIN "Build the ParaView plugin" ON)
option(GUM_BUILD_BENCHMARKS "Build the benchmark programs in Benchmarks/" ON)
include(CTest)
# Baselines are plain files in the tree; ExternalData still wants an object store defined.
set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects" CACHE STRING "")
set(ExternalData_URL_TEMPLATES "" CACHE STRING "")

# ---- third-party packages (all from Debian 12; see scripts/setup.sh) -------------------------
find_package(glm REQUIRED)
find_package(CGAL REQUIRED)
find_package(Threads REQUIRED)

# ParaView 5.11 brings its own VTK 9.2. Ask only for server-side components: with no
# components every ParaView module is required, Qt GUI ones included.
find_package(ParaView 5.10 REQUIRED COMPONENTS RemotingCore RemotingServerManager RemotingViews)
set(_gum_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMisc ParallelCore)
set(_gum_vtk_optional
  Python WrappingPythonCore FiltersCore FiltersGeneral FiltersSources RenderingCore
  RenderingVolume RenderingVolumeOpenGL2 RenderingOpenGL2 IOImage IOLegacy IOXML
  TestingCore TestingRendering InteractionStyle)
find_package(VTK REQUIRED COMPONENTS ${_gum_vtk_components}
  OPTIONAL_COMPONENTS ${_gum_vtk_optional}
  HINTS "${ParaView_VTK_DIR}" "${ParaView_DIR}/vtk")
message(STATUS "gum: ParaView ${ParaView_VERSION}, VTK ${VTK_VERSION} (${VTK_DIR})")

if (VTK_WRAP_PYTHON)
  # Must be the major.minor Python that VTK was built with (Debian 12: 3.11, /usr/bin/python3).
  find_package(Python3 ${VTK_PYTHON_VERSION} REQUIRED COMPONENTS Interpreter Development.Module)
  vtk_module_python_default_destination(gum_python_destination)
  set(GUM_PYTHONPATH "${CMAKE_BINARY_DIR}/${gum_python_destination}")
  # VTK's (and ParaView's) Python modules, from VTK's CMake package (Debian:
  # /usr/lib/python3/dist-packages); the tests run plain python3 with both on PYTHONPATH
  set(GUM_VTK_PYTHONPATH "${VTK_PREFIX_PATH}/${VTK_PYTHONPATH}")
  message(STATUS "gum: Python package directory ${GUM_PYTHONPATH}, VTK's ${GUM_VTK_PYTHONPATH}")
endif ()

if (BUILD_TESTING)
  find_package(GTest REQUIRED)
  include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/gumPythonTest.cmake")
endif ()

# ---- the VTK-free core -----------------------------------------------------------------------
add_subdirectory(Filters/Core)

# ---- VTK modules -----------------------------------------------------------------------------
# every Filters/<Topic>/vtk.module and Rendering/<Topic>/vtk.module is a gum module
file(GLOB gum_module_files CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters/*/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/Rendering/*/vtk.module")
vtk_module_scan(
  MODULE_FILES     ${gum_module_files}
  WANT_BY_DEFAULT  ON
  PROVIDES_MODULES gum_modules
  ENABLE_TESTS     "${BUILD_TESTING}")
message(STATUS "gum: modules ${gum_modules}")
vtk_module_build(
  MODULES             ${gum_modules}
  INSTALL_EXPORT      gum
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/gum"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/gum"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/gum"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "0"
  TEST_DATA_TARGET    gumData)

if (VTK_WRAP_PYTHON)
  vtk_module_wrap_python(
    MODULES             ${gum_modules}
    TARGET              gum::gumpython
    INSTALL_EXPORT      gumPython
    PYTHON_PACKAGE      "gum"
    MODULE_DESTINATION  "${gum_python_destination}"
    CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/gum"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    SOABI               "${Python3_SOABI}"
    INSTALL_HEADERS     OFF
    BUILD_STATIC        OFF)
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/Filters/Python/__init__.py"
    "${GUM_PYTHONPATH}/gum/__init__.py" COPYONLY)
  install(FILES "${GUM_PYTHONPATH}/gum/__init__.py" DESTINATION "${gum_python_destination}/gum")
endif ()

# ---- ParaView plugin -------------------------------------------------------------------------
if (GUM_BUILD_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS  gum_plugins
    ENABLE_BY_DEFAULT ON
    HIDE_PLUGINS_FROM_CACHE ON)
  paraview_plugin_build(
    PLUGINS ${gum_plugins}
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
    TARGET gum::paraview_plugins
    # The XML help needs Qt Help (qhelpgenerator); the XML <Documentation> is still shipped.
    DISABLE_XML_DOCUMENTATION ON)
endif ()

# ---- benchmarks and cross-module tests -------------------------------------------------------
if (GUM_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif ()
if (BUILD_TESTING)
  add_subdirectory(Testing)
  if (GUM_BUILD_PLUGIN)
    add_subdirectory(Plugin/Testing)
  endif ()
  include(ExternalData)
  ExternalData_add_target(gumData)
endif ()
