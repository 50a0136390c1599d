# Cross-module tests: plain-python import, bad input, the demo's image regression.
set(gum_test_env
  "PYTHONPATH=${GUM_PYTHONPATH}:/usr/lib/python3/dist-packages"
  "GUM_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  "GUM_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary")
# VTK's logger prints "ERR|" for errors: unexpected in every test but the bad-input one, which
# catches its expected errors through observers and checks them itself.
set(gum_fail_regex "(\n|^)ERROR: |ERR\\||Segmentation fault")

function (gum_add_python_test name script)
  add_test(NAME ${name}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/${script}" ${ARGN})
  set_tests_properties(${name} PROPERTIES
    LABELS "gum;Python"
    ENVIRONMENT "${gum_test_env}"
    SKIP_RETURN_CODE 125
    TIMEOUT 300)
  if (NOT name STREQUAL "Python.BadInput")
    set_tests_properties(${name} PROPERTIES FAIL_REGULAR_EXPRESSION "${gum_fail_regex}")
  endif ()
endfunction ()

gum_add_python_test(Python.Import TestImport.py)
gum_add_python_test(Python.BadInput TestBadInput.py)
gum_add_python_test(Python.DemoImage TestDemoImage.py)

# The core stays VTK-free (TTK's rule): any '#include <vtk...' under Filters/Core fails.
add_test(NAME Core.NoVTKIncludes
  COMMAND "${CMAKE_COMMAND}" "-DCORE_DIR=${CMAKE_SOURCE_DIR}/Filters/Core"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckCoreIsVTKFree.cmake")
set_tests_properties(Core.NoVTKIncludes PROPERTIES LABELS "Core")
