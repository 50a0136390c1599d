#!/usr/bin/env python3
"""Documentation/images/tetrahedralize.png for Documentation/algorithms/tetrahedralize.md:
a curvilinear block of hexahedra split by gumTetrahedralize with both rules (FIVE_TETS,
SIX_TETS), each tet shrunk; the counts are the filter's.

    usage: scripts/with-xvfb.sh /usr/bin/python3 Documentation/figures/tetrahedralize_figure.py
    (PYTHONPATH: see README.md)
"""
import math

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkStructuredGrid
from vtkmodules.vtkFiltersCore import vtkExtractEdges
from vtkmodules.vtkFiltersGeneral import vtkShrinkFilter
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkRenderingCore import vtkActor, vtkDataSetMapper, vtkPolyDataMapper

import gum

from figure_helpers import (add_renderer, add_text, add_text_top, category_lut, field, make_window,
                            run, save_window, set_camera)


def curved_block(nx=4, ny=3, nz=3):
    """A curvilinear block of (nx-1) x (ny-1) x (nz-1) hexahedra: a bent, sheared slab."""
    sg = vtkStructuredGrid()
    sg.SetDimensions(nx, ny, nz)
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                a = 0.7 * i / (nx - 1)  # bend around the z axis
                r = 2.5 + 0.9 * j
                pts.InsertNextPoint(r * math.sin(a), r * math.cos(a) - 2.5, 0.9 * k + 0.1 * i)
    sg.SetPoints(pts)
    return sg


def fig_tetrahedralize():
    block = curved_block()
    nhex = block.GetNumberOfCells()
    win = make_window(800, 420)
    panels = []
    for col, (mode, label) in enumerate(((gum.gumTetrahedralize.FIVE_TETS, "FIVE_TETS"),
                                         (gum.gumTetrahedralize.SIX_TETS, "SIX_TETS"))):
        f = gum.gumTetrahedralize()
        f.SetInputData(block)
        f.SetHexSplit(mode)
        f.Update()
        tets = f.GetOutput()
        props = gum.gumMeshProperties()
        props.SetInputData(tets)
        props.ComputeGradientsOff()
        props.Update()
        ren = add_renderer(win, (0.5 * col, 0.0, 0.5 * (col + 1), 1.0))
        shrink = vtkShrinkFilter()
        shrink.SetInputData(tets)
        shrink.SetShrinkFactor(0.8)
        shrink.Update()
        lut = category_lut(nhex)
        m = vtkDataSetMapper()
        m.SetInputConnection(shrink.GetOutputPort())
        m.SetScalarModeToUseCellFieldData()
        m.SelectColorArray("gumOriginalCellId")
        m.SetLookupTable(lut)
        m.UseLookupTableScalarRangeOn()
        m.ScalarVisibilityOn()
        a = vtkActor()
        a.SetMapper(m)
        a.GetProperty().SetAmbient(0.25)
        ren.AddActor(a)
        # the (unshrunk) edges of the boundary triangles: the chosen face diagonals
        geo = vtkGeometryFilter()
        geo.SetInputData(tets)
        edges = vtkExtractEdges()
        edges.SetInputConnection(geo.GetOutputPort())
        em = vtkPolyDataMapper()
        em.SetInputConnection(edges.GetOutputPort())
        em.ScalarVisibilityOff()
        ea = vtkActor()
        ea.SetMapper(em)
        ea.GetProperty().SetColor(0.1, 0.1, 0.1)
        ea.GetProperty().SetOpacity(0.55)
        ea.GetProperty().SetLineWidth(1.0)
        ren.AddActor(ea)
        panels.append((ren, label, tets.GetNumberOfCells(), props.GetNumberOfBoundaryFaces(),
                       props.GetIsConvex(), field(tets, "gumReorientedCells")))
    for ren, label, nt, nbf, convex, reoriented in panels:
        set_camera(ren, (3.0, -6.0, 6.0), (1.2, 0.3, 1.0), zoom=1.2)
        add_text_top(ren, win, "%s: %d hexahedra -> %d tets" % (label, nhex, nt))
        add_text(ren, "alternating 5-tet split (structured only)" if label == "FIVE_TETS" else
                 "global-id rule (as for unstructured hexahedra)", y=380, size=13)
        add_text(ren, "%d boundary triangles (no cracks), %d reoriented" %
                 (nbf, reoriented), size=13)
    win.Render()
    # both panels share one camera so the splits can be compared face by face
    panels[1][0].SetActiveCamera(panels[0][0].GetActiveCamera())
    expected_boundary = 2 * 2 * (3 * 2 + 3 * 2 + 2 * 2)  # 2 triangles per boundary quad
    for _, label, _, nbf, _, _ in panels:
        assert nbf == expected_boundary, (label, nbf)
    return save_window(win, "tetrahedralize.png")


if __name__ == "__main__":
    run(fig_tetrahedralize)
