# Cross-module tests: plain-python import, bad input, the demo's image regression.
# Python.BadInput provokes VTK errors and checks them itself through observers.
gum_add_python_test(NAME Python.Import SCRIPT Python/TestImport.py)
gum_add_python_test(NAME Python.BadInput SCRIPT Python/TestBadInput.py EXPECTS_VTK_ERRORS)
gum_add_python_test(NAME Python.DemoImage SCRIPT Python/TestDemoImage.py)
# issue 14's findings at the VTK level, one regression test each (they provoke VTK errors)
gum_add_python_test(NAME Python.RobustnessFindings SCRIPT Python/TestRobustnessFindings.py
  EXPECTS_VTK_ERRORS)

# The core stays VTK-free (TTK's rule): any '#include <vtk...' under Filters/Core fails.
add_test(NAME Core.NoVTKIncludes
  COMMAND "${CMAKE_COMMAND}" "-DCORE_DIR=${CMAKE_SOURCE_DIR}/Filters/Core"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckCoreIsVTKFree.cmake")
set_tests_properties(Core.NoVTKIncludes PROPERTIES LABELS "Core")

# Sanitizers.Core (on by default; -DGUM_TEST_SANITIZERS=OFF to leave it out): the core (gumCore), its GoogleTest suite and
# gumFuzz, and the VTK filters with the driver gumSanitizeFilters (Sanitizers.Filters: the
# bad-input corpus through every filter, and its negative controls), built with
# AddressSanitizer + UndefinedBehaviorSanitizer in build/sanitizers (Testing/Sanitizers) and
# run there; any finding fails. Built by the test, not by `cmake --build build`, so the normal
# build stays as fast. Documentation/robustness.md: how to run it, and the whole suite by hand.
# Measured on a fresh clone, quiet 2-core machine: 4 min 26 s wall, 531 processor-seconds for
# the core part; the filters add about 300 processor-seconds (robustness.md).
option(GUM_TEST_SANITIZERS "Test the core under ASan + UBSan (Sanitizers.Core)" ON)
if (GUM_TEST_SANITIZERS AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(_gum_san_args
    "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Sanitizers"
    "-DBINARY_DIR=${CMAKE_BINARY_DIR}/sanitizers"
    "-DGENERATOR=${CMAKE_GENERATOR}"
    # the VTK filters too (Sanitizers.Filters), against this build's (uninstrumented) VTK
    "-DVTK_DIR=${VTK_DIR}"
    "-DGUM_VERSION=${PROJECT_VERSION}")
  if (CMAKE_CXX_COMPILER_LAUNCHER)
    list(APPEND _gum_san_args "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
  endif ()
  add_test(NAME Sanitizers.Core
    COMMAND "${CMAKE_COMMAND}" ${_gum_san_args}
            -P "${CMAKE_CURRENT_SOURCE_DIR}/Sanitizers/RunSanitizers.cmake")
  set_tests_properties(Sanitizers.Core PROPERTIES
    LABELS "Sanitizers"
    # it builds and tests on every core itself; alone, so that its load never slows the
    # timing-sensitive client/server tests (Plugin.ClientServer failed to connect once beside it)
    PROCESSORS 2
    RUN_SERIAL TRUE
    TIMEOUT 1500
    ENVIRONMENT
      "ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=0;UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
endif ()
