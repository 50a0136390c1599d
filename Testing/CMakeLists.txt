# Cross-module tests: plain-python import, bad input, the demo's image regression.
# Python.BadInput provokes VTK errors and checks them itself through observers.
gum_add_python_test(NAME Python.Import SCRIPT Python/TestImport.py)
gum_add_python_test(NAME Python.BadInput SCRIPT Python/TestBadInput.py EXPECTS_VTK_ERRORS)
gum_add_python_test(NAME Python.DemoImage SCRIPT Python/TestDemoImage.py)

# The core stays VTK-free (TTK's rule): any '#include <vtk...' under Filters/Core fails.
add_test(NAME Core.NoVTKIncludes
  COMMAND "${CMAKE_COMMAND}" "-DCORE_DIR=${CMAKE_SOURCE_DIR}/Filters/Core"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckCoreIsVTKFree.cmake")
set_tests_properties(Core.NoVTKIncludes PROPERTIES LABELS "Core")
