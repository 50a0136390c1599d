#!/usr/bin/env python3
"""Renders Documentation/images/convexification.png: the heat sink and the trefoil-knot tube,
convexified by gumConvexify, real cells opaque (coloured by their scalar), imaginary cells
translucent with their edges. The counts in the captions are computed here by the filter.

    usage (from the repository root, with gum built in BUILD):
      PYTHONPATH=BUILD/lib/python3.11/site-packages:/usr/lib/python3/dist-packages \\
        scripts/with-xvfb.sh /usr/bin/python3 Documentation/figures/convexification_figure.py
"""
from vtkmodules.vtkCommonDataModel import vtkPlane
from vtkmodules.vtkFiltersCore import vtkExtractEdges
from vtkmodules.vtkFiltersExtraction import vtkExtractGeometry
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer, vtkTextActor

import gum

from figure_helpers import convexified, imaginary_part, make_window, save_window



def surface_actor(grid, scalars, opacity, colour=None):
    s = vtkDataSetSurfaceFilter()
    s.SetInputData(grid)
    m = vtkPolyDataMapper()
    m.SetInputConnection(s.GetOutputPort())
    if scalars:
        m.SetScalarModeToUsePointFieldData()
        m.SelectColorArray(scalars)
        m.SetScalarRange(grid.GetPointData().GetArray(scalars).GetRange())
        m.ScalarVisibilityOn()
    else:
        m.ScalarVisibilityOff()
    a = vtkActor()
    a.SetMapper(m)
    a.GetProperty().SetOpacity(opacity)
    if colour:
        a.GetProperty().SetColor(*colour)
    return a


def edge_actor(grid, colour, opacity):
    e = vtkExtractEdges()
    e.SetInputData(grid)
    m = vtkPolyDataMapper()
    m.SetInputConnection(e.GetOutputPort())
    m.ScalarVisibilityOff()
    a = vtkActor()
    a.SetMapper(m)
    a.GetProperty().SetColor(*colour)
    a.GetProperty().SetOpacity(opacity)
    a.GetProperty().SetLineWidth(1.0)
    return a


def cut(grid, origin, normal):
    """The cells of `grid` on the side of the plane that `normal` points away from."""
    plane = vtkPlane()
    plane.SetOrigin(*origin)
    plane.SetNormal(*normal)
    e = vtkExtractGeometry()
    e.SetInputData(grid)
    e.SetImplicitFunction(plane)
    e.ExtractInsideOn()
    e.ExtractBoundaryCellsOff()
    e.Update()
    return e.GetOutput()


def panel(mesh_type, cells, viewport, camera, title, cut_plane=None):
    conv = convexified(mesh_type, cells)
    out = conv.GetOutput()
    scalars = out.GetPointData().GetArrayName(0)
    real, imaginary = imaginary_part(out, 0), imaginary_part(out, 1)
    n_real, n_imaginary = real.GetNumberOfCells(), imaginary.GetNumberOfCells()
    if cut_plane:
        real, imaginary = cut(real, *cut_plane), cut(imaginary, *cut_plane)
    ren = vtkRenderer()
    ren.SetViewport(*viewport)
    ren.SetBackground(1, 1, 1)
    ren.AddActor(surface_actor(real, scalars, 1.0))
    ren.AddActor(surface_actor(imaginary, None, 0.18, (0.35, 0.55, 0.95)))
    ren.AddActor(edge_actor(imaginary, (0.15, 0.3, 0.8), 0.35))
    cam = ren.GetActiveCamera()
    cam.SetPosition(*camera)
    cam.SetFocalPoint(*out.GetCenter())
    cam.SetViewUp(0, 0, 1)
    ren.ResetCamera()
    cam.Zoom(1.2)
    text = vtkTextActor()
    text.SetInput("%s: %d real + %d imaginary cells (%.1f %%), %d gap regions" % (
        title, n_real, n_imaginary, 100.0 * n_imaginary / n_real,
        conv.GetNumberOfGapRegions()))
    text.GetTextProperty().SetFontSize(18)
    text.GetTextProperty().SetColor(0, 0, 0)
    text.SetPosition(12, 660)
    ren.AddActor2D(text)
    return ren


def main():
    win = make_window(1600, 700)
    win.SetMultiSamples(0)  # (depth peeling needs it off)
    # the heat sink is cut open at y = 2 to show its filled cavity
    for ren in (panel(gum.gumMeshSource.HEAT_SINK, 6000, (0.0, 0.0, 0.5, 1.0), (9, 14, 7),
                      "heat sink, cut at y = 2", ((0, 2, 0), (0, 1, 0))),
                panel(gum.gumMeshSource.TREFOIL_TUBE, 6000, (0.5, 0.0, 1.0, 1.0), (3, -6, 9),
                      "trefoil tube")):
        ren.SetUseDepthPeeling(1)
        ren.SetMaximumNumberOfPeels(8)
        win.AddRenderer(ren)
    win.SetAlphaBitPlanes(1)
    print("wrote", save_window(win, "convexification.png"))


if __name__ == "__main__":
    main()
