#!/usr/bin/env python3
"""Documentation/images/topology-guided-downsampling.png: isosurfaces of the original,
the 2x2x2-averaged and the topology-guided levels side by side (after the thesis's Figs.
5.9-5.11, on gum's synthetic vessel tree and three-material block, gumImageSource, and on the
real frog tissue labels of Data/frog_tissues_64.vti; gumTopologyGuidedDownsampling).
Flat-shaded, with the number of isosurface components (vtkPolyDataConnectivityFilter) in each
panel."""
import os

from figure_helpers import (add_renderer, add_text, add_text_top, make_window, poly_actor,
                            run, save_window, set_camera)

from vtkmodules.vtkFiltersCore import vtkContourFilter, vtkPolyDataConnectivityFilter
from vtkmodules.vtkIOXML import vtkXMLImageDataReader

import gum

SIZE = 128
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data")


def synthetic(kind):
    def load():
        src = gum.gumImageSource()
        src.SetImageType(kind)
        src.SetDimensions(SIZE, SIZE, SIZE)
        src.Update()
        return src.GetOutput()
    return load


def frog():
    r = vtkXMLImageDataReader()
    r.SetFileName(os.path.join(DATA, "frog_tissues_64.vti"))
    r.Update()
    return r.GetOutput()


# (name, loader, levels, isovalue): Figs. 5.9 (CTA vessels), 5.10 (engine block, three
# materials), 5.11 (a real scan: here the frog's tissue labels, every tissue against the
# background, two levels of its 64^3 crop)
SCENES = [("vessel tree", synthetic(gum.gumImageSource.VESSEL_TREE), 2, 150.0),
          ("three materials", synthetic(gum.gumImageSource.THREE_MATERIAL), 2, 190.0),
          ("frog tissues (real)", frog, 2, 0.5)]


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
    rows = len(SCENES)
    w, h = 810, 240 * rows
    win = make_window(w, h)
    for row, (name, load, levels, iso) in enumerate(SCENES):
        img = load()
        dims = img.GetDimensions()
        panels = [("original %dx%dx%d" % dims, img)]
        for method, label in ((1, "averaging"), (0, "topology-guided")):
            d = gum.gumTopologyGuidedDownsampling()
            d.SetInputData(img)
            d.SetMethod(method)
            d.SetNumberOfLevels(levels)
            d.Update()
            panels.append(("%s %dx%dx%d" % ((label,) + d.GetOutput().GetDimensions()), d.GetOutput()))
        b = img.GetBounds()
        centre = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
        extent = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
        for col, (title, level) in enumerate(panels):
            ren = add_renderer(win, (col / 3, 1 - (row + 1) / rows, (col + 1) / 3, 1 - row / rows))
            poly, comps = isosurface(level, iso)
            a = poly_actor(poly, (0.85, 0.35, 0.25) if row == 0 else (0.55, 0.6, 0.75))
            a.GetProperty().SetInterpolationToFlat()
            ren.AddActor(a)
            set_camera(ren, (centre[0] + 1.7 * extent, centre[1] - 2.1 * extent,
                             centre[2] + 0.9 * extent), centre, zoom=1.25 if row < 2 else 0.95)
            add_text_top(ren, win, "%s: %s" % (name, title), size=11)
            add_text(ren, "isovalue %g: %d components" % (iso, comps), size=11)
    return save_window(win, "topology-guided-downsampling.png")


if __name__ == "__main__":
    run(make)
