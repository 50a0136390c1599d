# Reference renderer and image metrics from Python: numbers against closed forms, and the
# comparison with VTK's unstructured-grid ray caster.
add_test(NAME RenderingReference.Python
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestReferenceRenderer.py")
set_tests_properties(RenderingReference.Python PROPERTIES
  LABELS "gum;Python"
  ENVIRONMENT "PYTHONPATH=${GUM_PYTHONPATH}:/usr/lib/python3/dist-packages;GUM_SOURCE_DIR=${CMAKE_SOURCE_DIR};GUM_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary"
  FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: |ERR\\||Segmentation fault"
  SKIP_RETURN_CODE 125
  TIMEOUT 300)
