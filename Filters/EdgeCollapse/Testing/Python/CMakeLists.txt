# The edge collapse of gumConvexify's output from Python: numbers, not pictures. Its ParaView
# proxy runs in FiltersConvexify.Plugin (convexify, then collapse, under pvbatch).
gum_add_python_test(NAME FiltersEdgeCollapse.Python SCRIPT TestEdgeCollapse.py TIMEOUT 120)
