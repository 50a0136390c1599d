# Pre-integration table wrapper: caching, local updates, opacity mapping, errors, Python access.
add_test(NAME RenderingVolume.Python
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPreIntegrationTable.py")
set_tests_properties(RenderingVolume.Python PROPERTIES
  LABELS "gum;Python"
  ENVIRONMENT "PYTHONPATH=${GUM_PYTHONPATH}:/usr/lib/python3/dist-packages"
  FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: |ERR\\||Segmentation fault"
  TIMEOUT 300)
