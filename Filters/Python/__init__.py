"""gum: volume rendering for Geometrically Unpleasant Meshes (VTK classes, Python side).

    import gum
    src = gum.gumMeshSource(MeshType=gum.gumMeshSource.TREFOIL_TUBE)
    clean = gum.gumCleanTetrahedra(); clean.SetInputConnection(src.GetOutputPort())

Every class works with the VTK of ParaView 5.11 (``vtkmodules`` from python3-paraview).
"""
from .gumFiltersSources import *  # noqa: F401,F403
from .gumFiltersTetrahedra import *  # noqa: F401,F403

__version__ = "0.1.0"
