# Uniform-grid filter tests compare numbers (critical-point counts, extrema, component counts).
add_test(NAME FiltersImage.Python
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestImageFilters.py")
set_tests_properties(FiltersImage.Python PROPERTIES
  LABELS "gum;Python"
  ENVIRONMENT "PYTHONPATH=${GUM_PYTHONPATH}:/usr/lib/python3/dist-packages;GUM_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  TIMEOUT 300)
