# Sorting tests: gum's order is used by VTK's projected-tetrahedra mapper, the filter's output
# and arrays, and the plugin's filter proxy and volume representation (pvbatch).
add_test(NAME RenderingSorting.Python
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestVisibilitySort.py")
set_tests_properties(RenderingSorting.Python PROPERTIES
  LABELS "gum;Python"
  ENVIRONMENT "PYTHONPATH=${GUM_PYTHONPATH}:/usr/lib/python3/dist-packages"
  FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: |ERR\\||Segmentation fault"
  TIMEOUT 300)

# the plugin's proxy in pvbatch
if (GUM_BUILD_PLUGIN)
  find_program(GUM_PVBATCH NAMES pvbatch HINTS "${ParaView_PREFIX_PATH}/bin")
  if (GUM_PVBATCH)
    add_test(NAME RenderingSorting.Plugin
      COMMAND "${GUM_PVBATCH}" --force-offscreen-rendering
              "${CMAKE_CURRENT_SOURCE_DIR}/TestSortingPlugin.py" "$<TARGET_FILE:gumPlugin>")
    set_tests_properties(RenderingSorting.Plugin PROPERTIES
      LABELS "gum;ParaView"
      ENVIRONMENT "PYTHONPATH=${GUM_PYTHONPATH}:/usr/lib/python3/dist-packages"
      PASS_REGULAR_EXPRESSION "(\n|^)OK"
      FAIL_REGULAR_EXPRESSION "(\n|^)ERROR|(\n|^)FAIL|Segmentation fault|Traceback"
      TIMEOUT 300)
  endif ()
endif ()

