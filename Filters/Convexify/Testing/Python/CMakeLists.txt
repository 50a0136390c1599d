# The VTK filters from Python: numbers, not pictures (counts, volumes, convexity, messages).
# Bad input is part of it: its expected errors, and the executive's report of the failed
# request, are caught by observers and checked; every good case asserts that no error was
# observed.
gum_add_python_test(NAME FiltersConvexify.Python SCRIPT TestConvexify.py TIMEOUT 120)

# The ParaView proxy (Plugin/gumConvexify.xml) under pvbatch.
if (GUM_BUILD_PLUGIN AND GUM_PVBATCH)
  gum_add_python_test(NAME FiltersConvexify.Plugin
    RUNNER "${GUM_PVBATCH}" --force-offscreen-rendering
    SCRIPT TestConvexifyPlugin.py ARGS "$<TARGET_FILE:gumPlugin>"
    LABELS gum ParaView REQUIRE_OK TIMEOUT 120)
endif ()
