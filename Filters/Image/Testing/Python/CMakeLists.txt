# Uniform-grid filter tests compare numbers (critical-point counts, extrema, component counts).
# The bad-input cases provoke errors (and the executive's "returned failure") and check them.
gum_add_python_test(NAME FiltersImage.Python SCRIPT TestImageFilters.py EXPECTS_VTK_ERRORS)
# Adaptive volume textures (thesis §5.3): bound, memory, empty blocks; bad input provokes errors.
gum_add_python_test(NAME FiltersImage.AdaptiveVolumeTexture SCRIPT TestAdaptiveVolumeTexture.py EXPECTS_VTK_ERRORS)
