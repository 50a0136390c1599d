# Sanitizers.Core (issue 14): configures, builds and tests, with AddressSanitizer +
# UndefinedBehaviorSanitizer in a build tree of its own, the project Testing/Sanitizers: the
# VTK-free core (Filters/Core, the library gumCore, its GoogleTest program gumCoreTests and the
# fuzzer gumFuzz) and, with VTK_DIR, the VTK filter wrappers that need no OpenGL and the driver
# gumSanitizeFilters (test Sanitizers.Filters: the bad-input corpus through every filter).
# Any finding fails the test: -fno-sanitize-recover=all, halt_on_error, detect_leaks
# (ASAN_OPTIONS, UBSAN_OPTIONS and LSAN_OPTIONS come from the test's ENVIRONMENT, see
# Testing/CMakeLists.txt).
#   cmake -DSOURCE_DIR=<gum>/Testing/Sanitizers -DBINARY_DIR=<dir> -DGENERATOR=Ninja
#         [-DVTK_DIR=<VTK's CMake dir>] [-DLAUNCHER=ccache] [-DJOBS=2] -P RunSanitizers.cmake
# Only gumCore, its tests, 8 gum modules and the driver are built (no Python, no mapper, no
# ParaView): about 55 + 28 compilations.
cmake_minimum_required(VERSION 3.16)
foreach (var SOURCE_DIR BINARY_DIR GENERATOR)
  if (NOT DEFINED ${var})
    message(FATAL_ERROR "RunSanitizers.cmake needs -D${var}=...")
  endif ()
endforeach ()
if (NOT JOBS)
  cmake_host_system_information(RESULT JOBS QUERY NUMBER_OF_LOGICAL_CORES)
endif ()

set(flags "-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer")
set(configure_args
  -S "${SOURCE_DIR}" -B "${BINARY_DIR}" -G "${GENERATOR}"
  # -O1: ASan's recommended level (fast enough, exact reports); -g1: line numbers in reports
  -DCMAKE_BUILD_TYPE=Sanitize
  "-DCMAKE_CXX_FLAGS_SANITIZE=-O1 -g1"
  "-DCMAKE_CXX_FLAGS=${flags}"
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
  -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE
  -DBUILD_TESTING=ON)
if (LAUNCHER)
  list(APPEND configure_args "-DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER}")
endif ()
if (VTK_DIR)
  list(APPEND configure_args "-DVTK_DIR=${VTK_DIR}"
    "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined")
endif ()
if (GUM_VERSION)
  list(APPEND configure_args "-DGUM_VERSION=${GUM_VERSION}")
endif ()
if (DEFINED FUZZ_ITERATIONS)
  list(APPEND configure_args "-DGUM_FUZZ_ITERATIONS=${FUZZ_ITERATIONS}")
endif ()

function (run what)
  message(STATUS "sanitizers: ${what}")
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${BINARY_DIR}" RESULT_VARIABLE rc)
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "sanitizers: ${what} failed (${rc})")
  endif ()
endfunction ()

file(MAKE_DIRECTORY "${BINARY_DIR}")
# a tree configured from another source (before the filters were added: Filters/Core) is
# configured afresh; CMake refuses a second source for one cache
if (EXISTS "${BINARY_DIR}/CMakeCache.txt")
  file(STRINGS "${BINARY_DIR}/CMakeCache.txt" home REGEX "^CMAKE_HOME_DIRECTORY:INTERNAL=")
  string(REGEX REPLACE "^CMAKE_HOME_DIRECTORY:INTERNAL=" "" home "${home}")
  get_filename_component(wanted "${SOURCE_DIR}" REALPATH)
  get_filename_component(home "${home}" REALPATH)
  if (NOT home STREQUAL wanted)
    message(STATUS "sanitizers: ${BINARY_DIR} was configured from ${home}: starting afresh")
    file(REMOVE "${BINARY_DIR}/CMakeCache.txt")
    file(REMOVE_RECURSE "${BINARY_DIR}/CMakeFiles")
  endif ()
endif ()
string(TIMESTAMP t0 "%s")
run("configure ${BINARY_DIR}" "${CMAKE_COMMAND}" ${configure_args})
set(targets gumCoreTests gumFuzz)
if (VTK_DIR)
  list(APPEND targets gumSanitizeFilters)
endif ()
run("build ${targets} (-j ${JOBS})"
  "${CMAKE_COMMAND}" --build "${BINARY_DIR}" --target ${targets} -j "${JOBS}")
string(TIMESTAMP t1 "%s")
math(EXPR build_seconds "${t1} - ${t0}")
message(STATUS "sanitizers: built in ${build_seconds} s")
# the core tests and the fuzz test, every finding fatal
run("ctest in ${BINARY_DIR}" "${CMAKE_CTEST_COMMAND}" --output-on-failure -j "${JOBS}" --timeout 600)
string(TIMESTAMP t2 "%s")
math(EXPR test_seconds "${t2} - ${t1}")
message(STATUS "sanitizers: tests passed in ${test_seconds} s")
