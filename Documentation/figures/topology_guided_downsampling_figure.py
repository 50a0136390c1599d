#!/usr/bin/env python3
"""Documentation/images/topology-guided-downsampling.png: isosurfaces of the original,
the 2x2x2-averaged and the topology-guided levels side by side (after the thesis's Figs.
5.9-5.11, on gum's synthetic vessel tree and three-material block; gumImageSource,
gumTopologyGuidedDownsampling). Flat-shaded, with the number of isosurface components
(vtkPolyDataConnectivityFilter) in each panel."""
from figure_helpers import (add_renderer, add_text, add_text_top, make_window, poly_actor,
                            run, save_window, set_camera)

from vtkmodules.vtkFiltersCore import vtkContourFilter, vtkPolyDataConnectivityFilter

import gum

SIZE = 128
LEVELS = 2
SCENES = [(gum.gumImageSource.VESSEL_TREE, "vessel tree", 150.0),
          (gum.gumImageSource.THREE_MATERIAL, "three materials", 190.0)]


def isosurface(img, iso):
    c = vtkContourFilter()
    c.SetInputData(img)
    c.SetValue(0, iso)
    c.ComputeNormalsOff()
    conn = vtkPolyDataConnectivityFilter()
    conn.SetInputConnection(c.GetOutputPort())
    conn.SetExtractionModeToAllRegions()
    conn.Update()
    return c.GetOutput(), conn.GetNumberOfExtractedRegions()


def make():
    w, h = 900, 600
    win = make_window(w, h)
    for row, (kind, name, iso) in enumerate(SCENES):
        src = gum.gumImageSource()
        src.SetImageType(kind)
        src.SetDimensions(SIZE, SIZE, SIZE)
        src.Update()
        panels = [("original %d^3" % SIZE, src.GetOutput())]
        for method, label in ((1, "averaging"), (0, "topology-guided")):
            d = gum.gumTopologyGuidedDownsampling()
            d.SetInputConnection(src.GetOutputPort())
            d.SetMethod(method)
            d.SetNumberOfLevels(LEVELS)
            d.Update()
            n = SIZE >> LEVELS
            panels.append(("%s %d^3" % (label, n), d.GetOutput()))
        for col, (title, img) in enumerate(panels):
            ren = add_renderer(win, (col / 3, 1 - (row + 1) / 2, (col + 1) / 3, 1 - row / 2))
            poly, comps = isosurface(img, iso)
            a = poly_actor(poly, (0.85, 0.35, 0.25) if row == 0 else (0.55, 0.6, 0.75))
            a.GetProperty().SetInterpolationToFlat()
            ren.AddActor(a)
            set_camera(ren, (2.2 * SIZE, -1.6 * SIZE, 1.4 * SIZE), (SIZE / 2, SIZE / 2, SIZE / 2),
                       zoom=1.25)
            add_text_top(ren, win, "%s: %s" % (name, title), size=13)
            add_text(ren, "isovalue %g: %d components" % (iso, comps), size=12)
    return save_window(win, "topology-guided-downsampling.png")


if __name__ == "__main__":
    run(make)
