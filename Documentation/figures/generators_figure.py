#!/usr/bin/env python3
"""Documentation/images/generators.png for Documentation/algorithms/synthetic-meshes.md:
gumMeshSource's four synthetic meshes at small sizes, surfaces coloured by their scalar
(SphereDistance and HeatSink cut open by a plane).

    usage: scripts/with-xvfb.sh /usr/bin/python3 Documentation/figures/generators_figure.py
    (PYTHONPATH: see README.md)
"""
from vtkmodules.vtkCommonDataModel import vtkPlane
from vtkmodules.vtkFiltersExtraction import vtkExtractGeometry

import gum

from figure_helpers import (add_renderer, add_text, add_text_top, colormap_lut, make_window,
                            mesh_source, run, save_window, set_camera, surface_actor)


def fig_generators():
    win = make_window(800, 500)
    # (type, title, target cells, cut (plane normal, origin) or None, camera position, focal
    #  point, view up, zoom, colour map, log scale)
    specs = [
        (gum.gumMeshSource.SPHERE_DISTANCE, "SphereDistance (0)", 10000,
         ((0, -1, 0), (0, 0.0, 0)), (2.2, -5.0, 2.2), (0, 0, 0), (0, 0, 1), 1.05, "viridis",
         False),
        (gum.gumMeshSource.TREFOIL_TUBE, "TrefoilTube (1)", 6000, None,
         (0.0, -2.0, 10.0), (0, -0.4, 0), (0, 1, 0), 1.2, "viridis", False),
        (gum.gumMeshSource.HEAT_SINK, "HeatSink (2)", 6000, ((0, 1, 0), (0, 2.0, 0)),
         (7.5, 10.5, 5.5), (2, 2, 1.3), (0, 0, 1), 0.95, "inferno", True),
        (gum.gumMeshSource.THREE_TET_CYCLE, "ThreeTetCycle (3)", 1, None,
         (0.4, -1.2, 5.0), (0, 0.2, 0.5), (0, 1, 0), 1.1, "viridis", False),
    ]
    viewports = [(0, 0.5, 0.5, 1), (0.5, 0.5, 1, 1), (0, 0, 0.5, 0.5), (0.5, 0, 1, 0.5)]
    for (kind, title, cells, cut, pos, focal, up, zoom, cmap, log), vp in zip(specs, viewports):
        src = mesh_source(kind, cells)
        mesh = src.GetOutput()
        scalars = mesh.GetPointData().GetScalars()
        lo, hi = scalars.GetRange()
        ren = add_renderer(win, vp)
        shown = mesh
        note = ""
        if cut is not None:
            plane = vtkPlane()
            plane.SetNormal(*cut[0])
            plane.SetOrigin(*cut[1])
            ex = vtkExtractGeometry()
            ex.SetInputData(mesh)
            ex.SetImplicitFunction(plane)
            ex.ExtractInsideOn()
            ex.ExtractBoundaryCellsOff()
            ex.Update()
            shown = ex.GetOutput()
            # vtkPlane's inside is its negative side: normal (0, -1, 0) keeps y > origin
            note = ", cells with y %s %g" % (">" if cut[0][1] < 0 else "<", cut[1][1])
        lut = colormap_lut(cmap, lo, hi)
        if log:
            lut.SetScaleToLog10()
        ren.AddActor(surface_actor(shown, scalars=scalars.GetName(), lut=lut,
                                   edges=kind != gum.gumMeshSource.TREFOIL_TUBE,
                                   edge_color=(0.25, 0.25, 0.25)))
        set_camera(ren, pos, focal, up=up, zoom=zoom)
        add_text_top(ren, win, "%s: %d tets%s" % (title, mesh.GetNumberOfCells(), note), size=13)
        add_text(ren, "%s %.3g .. %.3g%s" % (scalars.GetName(), lo, hi,
                                            " (log colour scale)" if log else ""), size=12)
    return save_window(win, "generators.png")


if __name__ == "__main__":
    run(fig_generators)
