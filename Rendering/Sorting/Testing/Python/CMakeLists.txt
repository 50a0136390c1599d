# Sorting tests: gum's order is used by VTK's projected-tetrahedra mapper, the filter's output
# and arrays, and the plugin's filter proxy and volume representation (pvbatch).
gum_add_python_test(NAME RenderingSorting.Python SCRIPT TestVisibilitySort.py)

# the plugin's proxy in pvbatch
if (GUM_BUILD_PLUGIN AND GUM_PVBATCH)
  gum_add_python_test(NAME RenderingSorting.Plugin
    RUNNER "${GUM_PVBATCH}" --force-offscreen-rendering
    SCRIPT TestSortingPlugin.py ARGS "$<TARGET_FILE:gumPlugin>"
    LABELS gum ParaView REQUIRE_OK)
endif ()

# abort, then Update again: full output, and no stale sort cache (issue 14)
gum_add_python_test(NAME RenderingSorting.Abort SCRIPT TestAbort.py)
