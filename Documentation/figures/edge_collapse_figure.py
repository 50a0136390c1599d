#!/usr/bin/env python3
"""Renders Documentation/images/edge-collapse.png: the trefoil-knot tube and the heat sink before
and after edge-collapse simplification in the convexified mesh (gumConvexify + gumEdgeCollapse,
90 % of the real cells removed). Real cells are drawn as their boundary surface coloured by the
scalar, with the surface's edges; the counts in the captions are computed here by the filters.

    usage (from the repository root, with gum built in BUILD):
      PYTHONPATH=BUILD/lib/python3.11/site-packages:/usr/lib/python3/dist-packages \\
        scripts/with-xvfb.sh /usr/bin/python3 Documentation/figures/edge_collapse_figure.py
"""
from vtkmodules.vtkFiltersCore import vtkFeatureEdges
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer, vtkTextActor

import gum

from figure_helpers import convexified, field, imaginary_part, make_window, save_window



def actors(grid, scalars, scalar_range):
    s = vtkDataSetSurfaceFilter()
    s.SetInputData(grid)
    s.Update()
    m = vtkPolyDataMapper()
    m.SetInputConnection(s.GetOutputPort())
    m.SetScalarModeToUsePointFieldData()
    m.SelectColorArray(scalars)
    m.SetScalarRange(*scalar_range)
    m.ScalarVisibilityOn()
    surface = vtkActor()
    surface.SetMapper(m)
    surface.GetProperty().SetEdgeVisibility(1)
    surface.GetProperty().SetEdgeColor(0.1, 0.1, 0.1)
    surface.GetProperty().SetLineWidth(0.6)
    # the real boundary's sharp edges (60 degrees, as the filter's feature test)
    f = vtkFeatureEdges()
    f.SetInputConnection(s.GetOutputPort())
    f.BoundaryEdgesOff()
    f.ManifoldEdgesOff()
    f.NonManifoldEdgesOn()
    f.FeatureEdgesOn()
    f.SetFeatureAngle(60.0)
    fm = vtkPolyDataMapper()
    fm.SetInputConnection(f.GetOutputPort())
    fm.ScalarVisibilityOff()
    features = vtkActor()
    features.SetMapper(fm)
    features.GetProperty().SetColor(0.85, 0.05, 0.05)
    features.GetProperty().SetLineWidth(2.5)
    return surface, features


def panel(grid, scalars, scalar_range, viewport, camera, title):
    ren = vtkRenderer()
    ren.SetViewport(*viewport)
    ren.SetBackground(1, 1, 1)
    for a in actors(grid, scalars, scalar_range):
        ren.AddActor(a)
    cam = ren.GetActiveCamera()
    cam.SetPosition(*camera)
    cam.SetFocalPoint(*grid.GetCenter())
    cam.SetViewUp(0, 0, 1)
    ren.ResetCamera()
    cam.Zoom(1.25)
    text = vtkTextActor()
    text.SetInput(title)
    text.GetTextProperty().SetFontSize(17)
    text.GetTextProperty().SetColor(0, 0, 0)
    text.SetPosition(10, 560)
    ren.AddActor2D(text)
    return ren


def row(mesh_type, cells, name, camera, y0, y1, win):
    conv = convexified(mesh_type, cells)
    simp = gum.gumEdgeCollapse()
    simp.SetInputConnection(conv.GetOutputPort())
    simp.SetTargetReduction(0.9)
    simp.SetVertexPlacement(gum.gumEdgeCollapse.OPTIMAL)
    simp.Update()
    before, after = imaginary_part(conv.GetOutput(), 0), imaginary_part(simp.GetOutput(), 0)
    scalars = before.GetPointData().GetArrayName(0)
    scalar_range = before.GetPointData().GetArray(scalars).GetRange()
    n0, n1 = before.GetNumberOfCells(), after.GetNumberOfCells()
    imaginary = simp.GetOutput().GetNumberOfCells() - n1
    win.AddRenderer(panel(before, scalars, scalar_range, (0.0, y0, 0.5, y1), camera,
                          "%s: %d real cells (+%d imaginary)" % (
                              name, n0, conv.GetNumberOfImaginaryCells())))
    win.AddRenderer(panel(after, scalars, scalar_range, (0.5, y0, 1.0, y1), camera,
                          "simplified: %d real (+%d imaginary), %d collapses, %d feature edges"
                          % (n1, imaginary, simp.GetNumberOfCollapses(),
                             field(simp.GetOutput(), "gumNumberOfFeatureEdges"))))


def main():
    win = make_window(1600, 1200)
    row(gum.gumMeshSource.TREFOIL_TUBE, 20000, "trefoil tube", (3, -6, 9), 0.5, 1.0, win)
    row(gum.gumMeshSource.HEAT_SINK, 12000, "heat sink", (9, -14, 7), 0.0, 0.5, win)
    print("wrote", save_window(win, "edge-collapse.png"))


if __name__ == "__main__":
    main()
