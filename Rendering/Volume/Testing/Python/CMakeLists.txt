# Pre-integration table wrapper: caching, local updates, opacity mapping, errors, Python access.
gum_add_python_test(NAME RenderingVolume.Python SCRIPT TestPreIntegrationTable.py)
