"""gum: volume rendering for Geometrically Unpleasant Meshes (VTK classes, Python side).

    import gum
    src = gum.gumMeshSource(MeshType=gum.gumMeshSource.TREFOIL_TUBE)
    clean = gum.gumCleanTetrahedra(); clean.SetInputConnection(src.GetOutputPort())

Every class works with the VTK of ParaView 5.11 (``vtkmodules`` from python3-paraview). All gum
modules of this package (gumFilters*, gumRendering*: Tetrahedra, Sources, Convexify, EdgeCollapse,
Volume, VolumeOpenGL2, Sorting, Reference) are imported into its namespace; the C++-only glue
(gum::FiltersAdaptors) and the ParaView-only modules (Plugin/*PV) are not part of it.
"""
import importlib as _importlib
import pkgutil as _pkgutil

for _info in sorted(_pkgutil.iter_modules(__path__), key=lambda m: m.name):
    if _info.name.startswith("gum"):
        _module = _importlib.import_module("." + _info.name, __name__)
        globals().update({k: v for k, v in vars(_module).items() if k.startswith("gum")})
del _importlib, _pkgutil, _info, _module

__version__ = "0.1.0"
