#!/usr/bin/env python3
"""Documentation/images/mesh-properties.png for Documentation/algorithms/mesh-properties.md:
port 1 of gumMeshProperties: boundary triangles and reflex edges, counted by the filter.

    usage: scripts/with-xvfb.sh /usr/bin/python3 Documentation/figures/mesh_properties_figure.py
    (PYTHONPATH: see README.md)
"""
import numpy as np

from vtkmodules.vtkFiltersCore import vtkPolyDataConnectivityFilter, vtkThreshold, vtkTubeFilter
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper

import gum

from figure_helpers import (add_renderer, add_text, add_text_top, field, make_window, mesh_source,
                            poly_actor, run, save_window, set_camera)


def split_boundary(props):
    """Port 1 of gumMeshProperties -> (triangles, reflex-edge lines), by gumNonConvexEdge."""
    b = props.GetBoundaryOutput()
    parts = []
    for lo, hi in ((0, 0), (1, 1)):
        t = vtkThreshold()
        t.SetInputData(b)
        t.SetInputArrayToProcess(0, 0, 0, 1, "gumNonConvexEdge")
        t.SetLowerThreshold(lo - 0.5)
        t.SetUpperThreshold(hi + 0.5)
        t.SetThresholdFunction(vtkThreshold.THRESHOLD_BETWEEN)
        g = vtkGeometryFilter()
        g.SetInputConnection(t.GetOutputPort())
        g.Update()
        parts.append(g.GetOutput())
    return parts


def line_actor(poly, color, radius):
    tube = vtkTubeFilter()
    tube.SetInputData(poly)
    tube.SetRadius(radius)
    tube.SetNumberOfSides(8)
    m = vtkPolyDataMapper()
    m.SetInputConnection(tube.GetOutputPort())
    m.ScalarVisibilityOff()
    a = vtkActor()
    a.SetMapper(m)
    a.GetProperty().SetColor(*color)
    return a


def fig_mesh_properties():
    win = make_window(800, 430)
    win.SetAlphaBitPlanes(1)
    win.SetMultiSamples(0)  # depth peeling needs no MSAA

    # left: trefoil boundary + reflex edges
    ren = add_renderer(win, (0.0, 0.0, 0.5, 1.0))
    ren.SetUseDepthPeeling(1)
    ren.SetMaximumNumberOfPeels(20)
    src = mesh_source(gum.gumMeshSource.TREFOIL_TUBE, 6000)
    props = gum.gumMeshProperties()
    props.SetInputConnection(src.GetOutputPort())
    props.Update()
    tris, lines = split_boundary(props)
    ren.AddActor(poly_actor(tris, (0.55, 0.65, 0.8), opacity=0.35))
    ren.AddActor(line_actor(lines, (0.85, 0.1, 0.1), 0.012))
    set_camera(ren, (0.0, -1.5, 10.0), (0, -0.4, 0), up=(0, 1, 0), zoom=1.3)
    add_text_top(ren, win, "TrefoilTube: boundary + non-convex edges")
    add_text(ren, "%d tets, %d boundary triangles, %d reflex edges (red),\ngumIsConvex = %d" %
             (src.GetOutput().GetNumberOfCells(), props.GetNumberOfBoundaryFaces(),
              props.GetNumberOfNonConvexEdges(), int(props.GetIsConvex())), size=13)

    # right: heat sink, outer surface translucent, cavity surface opaque
    ren2 = add_renderer(win, (0.5, 0.0, 1.0, 1.0))
    ren2.SetUseDepthPeeling(1)
    ren2.SetMaximumNumberOfPeels(20)
    src2 = mesh_source(gum.gumMeshSource.HEAT_SINK, 6000)
    props2 = gum.gumMeshProperties()
    props2.SetInputConnection(src2.GetOutputPort())
    props2.Update()
    tris2, lines2 = split_boundary(props2)
    conn = vtkPolyDataConnectivityFilter()
    conn.SetInputData(tris2)
    conn.SetExtractionModeToAllRegions()
    conn.Update()
    nreg = conn.GetNumberOfExtractedRegions()
    regions = []
    for r in range(nreg):
        one = vtkPolyDataConnectivityFilter()
        one.SetInputData(tris2)
        one.SetExtractionModeToSpecifiedRegions()
        one.AddSpecifiedRegion(r)
        clean_poly = vtkGeometryFilter()  # drops the points the region does not use
        clean_poly.SetInputConnection(one.GetOutputPort())
        clean_poly.Update()
        regions.append(clean_poly.GetOutput())
    outer = int(np.argmax([g.GetNumberOfCells() for g in regions]))  # the cavity is smaller
    for r, g in enumerate(regions):
        if r == outer:
            ren2.AddActor(poly_actor(g, (0.6, 0.6, 0.65), opacity=0.22))
        else:
            ren2.AddActor(poly_actor(g, (0.95, 0.6, 0.1), opacity=1.0))
    ren2.AddActor(line_actor(lines2, (0.85, 0.1, 0.1), 0.018))
    set_camera(ren2, (10.0, -8.0, 8.0), (2.0, 2.0, 1.2), zoom=1.05)
    surfaces = field(props2.GetOutput(), "gumNumberOfBoundarySurfaces")
    add_text_top(ren2, win, "HeatSink: outer surface + internal cavity")
    add_text(ren2, "%d tets, %d boundary surfaces (cavity: orange),\n%d reflex edges (red), "
             "gumIsConvex = %d" % (src2.GetOutput().GetNumberOfCells(), surfaces,
                                    props2.GetNumberOfNonConvexEdges(), int(props2.GetIsConvex())),
             size=13)
    assert surfaces == 2 and nreg == 2
    return save_window(win, "mesh-properties.png")


if __name__ == "__main__":
    run(fig_mesh_properties)
