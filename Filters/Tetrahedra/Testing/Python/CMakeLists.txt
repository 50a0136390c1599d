# Filter tests compare numbers (counts, volumes, adjacency invariants, no cracks).
add_test(NAME FiltersTetrahedra.Python
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestFilters.py")
set_tests_properties(FiltersTetrahedra.Python PROPERTIES
  LABELS "gum;Python"
  ENVIRONMENT "PYTHONPATH=${GUM_PYTHONPATH}:/usr/lib/python3/dist-packages"
  FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: |ERR\\||Segmentation fault"
  TIMEOUT 300)
