#!/usr/bin/env python3
"""Documentation/images/clean.png for Documentation/algorithms/clean-tetrahedra.md:
what gumCleanTetrahedra's DegenerateTolerance does: the normalised volume q of the
sphere-distance mesh with and without jitter, computed in numpy, its count below the tolerance
checked against the filter's.

    usage: scripts/with-xvfb.sh /usr/bin/python3 Documentation/figures/clean_figure.py
    (PYTHONPATH: see README.md)
"""
import math

import numpy as np

from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter

import gum

from figure_helpers import (add_renderer, field, make_window, mesh_source, plt, poly_actor, run,
                            save_figure, set_camera, window_to_array)


def normalised_volume(ug):
    """q = 6 sqrt(2) |V| / L_max^3 per cell (gum/CleanTetrahedra.h), computed here in numpy."""
    pts = numpy_support.vtk_to_numpy(ug.GetPoints().GetData()).astype(float)
    conn = numpy_support.vtk_to_numpy(ug.GetCells().GetConnectivityArray()).reshape(-1, 4)
    p = pts[conn]
    e = [p[:, 1] - p[:, 0], p[:, 2] - p[:, 0], p[:, 3] - p[:, 0], p[:, 2] - p[:, 1],
         p[:, 3] - p[:, 1], p[:, 3] - p[:, 2]]
    lmax = np.sqrt(np.max([np.einsum("ij,ij->i", v, v) for v in e], axis=0))
    det = np.einsum("ij,ij->i", np.cross(e[0], e[1]), e[2])
    return math.sqrt(2.0) * np.abs(det) / lmax ** 3


def clean(data, **kw):
    c = gum.gumCleanTetrahedra()
    c.SetInputData(data)
    for k, v in kw.items():
        getattr(c, "Set" + k)(v)
    c.Update()
    return c.GetOutput()


def hole_triangles(boundary, box=1.0):
    """The triangles of a boundary surface (port 1 of gumMeshProperties) that are not on the
    faces of the cube [-box, box]^3: the surfaces of holes inside the mesh."""
    pts = numpy_support.vtk_to_numpy(boundary.GetPoints().GetData())
    tris = numpy_support.vtk_to_numpy(boundary.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    on_face = np.zeros(len(tris), bool)
    for axis in range(3):
        for side in (-box, box):
            on_face |= np.all(pts[tris][:, :, axis] == side, axis=1)
    inner = tris[~on_face]
    cells = vtkCellArray()
    for t in inner:
        cells.InsertNextCell(3, [int(v) for v in t])
    poly = vtkPolyData()
    poly.SetPoints(boundary.GetPoints())
    poly.SetPolys(cells)
    return poly, len(inner)


def fig_clean():
    src = mesh_source(gum.gumMeshSource.SPHERE_DISTANCE, 6000, jitter=0.25, seed=3)
    mesh = src.GetOutput()
    n = mesh.GetNumberOfCells()
    q = normalised_volume(mesh)
    tol = 0.2
    removed = int(np.count_nonzero(q <= tol))
    out_default = clean(mesh)
    out_tol = clean(mesh, DegenerateTolerance=tol)
    assert out_default.GetNumberOfCells() == n, "a jittered generator mesh must be clean"
    assert field(out_tol, "gumDegenerateCells") == removed, (field(out_tol, "gumDegenerateCells"),
                                                             removed)
    stats = []
    for data in (out_default, out_tol):
        props = gum.gumMeshProperties()
        props.SetInputData(data)
        props.ComputeGradientsOff()
        props.Update()
        stats.append((props.GetNumberOfBoundaryFaces(),
                      field(props.GetOutput(), "gumNumberOfBoundarySurfaces"),
                      int(props.GetIsConvex()), props))
    holes, nholes = hole_triangles(stats[1][3].GetBoundaryOutput())

    # left: the cleaned mesh's boundary: the cube (translucent) and the holes (cyan)
    win = make_window(420, 400)
    win.SetAlphaBitPlanes(1)
    win.SetMultiSamples(0)
    ren = add_renderer(win, (0, 0, 1, 1))
    ren.SetUseDepthPeeling(1)
    ren.SetMaximumNumberOfPeels(16)
    cube = vtkGeometryFilter()
    cube.SetInputData(out_tol)
    cube.Update()
    ren.AddActor(poly_actor(cube.GetOutput(), (0.6, 0.6, 0.65), opacity=0.12))
    ren.AddActor(poly_actor(holes, (0.05, 0.75, 0.95)))
    set_camera(ren, (3.2, -5.0, 2.6), (0, 0, 0), zoom=1.15)
    left = window_to_array(win)

    fig = plt.figure(figsize=(8.0, 4.3))
    ax0 = fig.add_axes([0.0, 0.0, 0.5, 0.86])
    ax0.imshow(left)
    ax0.set_axis_off()
    fig.text(0.25, 0.975, "after DegenerateTolerance = %.2f" % tol, ha="center", va="top",
             fontsize=11, weight="bold")
    fig.text(0.25, 0.915, "boundary of the output (gumMeshProperties port 1):\n"
             "cube translucent, cyan = %d triangles of internal holes" % nholes,
             ha="center", va="top", fontsize=9)
    ax1 = fig.add_axes([0.6, 0.4, 0.37, 0.47])
    bins = np.linspace(0, 1, 41)
    src0 = mesh_source(gum.gumMeshSource.SPHERE_DISTANCE, 6000, jitter=0.0)
    q0 = normalised_volume(src0.GetOutput())
    ax1.hist(q0, bins=bins, color="#999999", alpha=0.6, label="jitter 0")
    ax1.hist(q, bins=bins, color="#b5446e", alpha=0.75, label="jitter 0.25")
    ax1.axvline(tol, color="#1aa7c9", linewidth=2, label="tolerance %.2f" % tol)
    ax1.set_xlabel("q = 6$\\sqrt{2}$ |V| / L$_{max}^3$", fontsize=9)
    ax1.set_ylabel("cells", fontsize=9)
    ax1.tick_params(labelsize=8)
    ax1.legend(fontsize=8, loc="upper left")
    fig.text(0.75, 0.975, "normalised volume of %d tets" % n, ha="center", va="top",
             fontsize=11, weight="bold")
    fig.text(0.75, 0.915, "SphereDistance, jitter 0.25 (seed 3); q computed in numpy",
             ha="center", va="top", fontsize=9)
    (bf0, bs0, cv0, _), (bf1, bs1, cv1, _) = stats
    fig.text(0.56, 0.03,
             "gumCleanTetrahedra on this mesh:\n"
             "  DegenerateTolerance 1e-12 (default): %d -> %d cells\n"
             "  DegenerateTolerance %.2f: %d -> %d cells\n"
             "  (gumDegenerateCells = %d); boundary faces\n"
             "  %d -> %d, boundary surfaces %d -> %d,\n"
             "  gumIsConvex %d -> %d: the removed cells leave holes" %
             (n, out_default.GetNumberOfCells(), tol, n, out_tol.GetNumberOfCells(),
              field(out_tol, "gumDegenerateCells"), bf0, bf1, bs0, bs1, cv0, cv1),
             fontsize=8.5, va="bottom")
    return save_figure(fig, "clean.png")


if __name__ == "__main__":
    run(fig_clean)
