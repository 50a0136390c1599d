# Filter tests compare numbers (counts, volumes, adjacency invariants, no cracks).
gum_add_python_test(NAME FiltersTetrahedra.Python SCRIPT TestFilters.py)
