# The VTK filters from Python: numbers, not pictures (counts, volumes, convexity, messages).
# Bad input is part of it: its expected errors are caught by observers and checked, but a
# failing RequestData also makes the executive log "ERR|", so that is not a failure pattern here;
# every good case asserts that no error was observed.
add_test(NAME FiltersConvexify.Python
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestConvexify.py")
set_tests_properties(FiltersConvexify.Python PROPERTIES
  LABELS "gum;Python"
  ENVIRONMENT "PYTHONPATH=${GUM_PYTHONPATH}:/usr/lib/python3/dist-packages"
  FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: |Segmentation fault"
  TIMEOUT 120)

# The ParaView proxy (Plugin/gumConvexify.xml) under pvbatch.
if (GUM_BUILD_PLUGIN)
  find_program(GUM_PVBATCH NAMES pvbatch HINTS "${ParaView_PREFIX_PATH}/bin")
  if (GUM_PVBATCH)
    add_test(NAME FiltersConvexify.Plugin
      COMMAND "${GUM_PVBATCH}" --force-offscreen-rendering
              "${CMAKE_CURRENT_SOURCE_DIR}/TestConvexifyPlugin.py" "$<TARGET_FILE:gumPlugin>")
    set_tests_properties(FiltersConvexify.Plugin PROPERTIES
      LABELS "gum;ParaView"
      PASS_REGULAR_EXPRESSION "(\n|^)OK"
      FAIL_REGULAR_EXPRESSION "(\n|^)ERROR|(\n|^)FAIL|Segmentation fault|Traceback"
      TIMEOUT 120)
  endif ()
endif ()
