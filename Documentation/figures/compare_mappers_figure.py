#!/usr/bin/env python3
"""gum's pre-integrated projected tetrahedra against VTK's three unstructured-grid mappers, side
by side, on a transfer function with a narrow peak.

Loads a tetrahedral mesh (.vtu / .vtk; or generates gum's sphere-distance cube, thesis
Fig. 3.3), sets a transfer function whose opacity is a narrow peak (a thin shell at one scalar
value, `--width` of the scalar range wide) and renders the same view with

* gum's gumPreIntegratedProjectedTetrahedraMapper (exact per-fragment mode),
* VTK's vtkProjectedTetrahedraMapper (ParaView's default),
* VTK's vtkUnstructuredGridVolumeRayCastMapper (Bunyk ray cast),
* VTK's vtkUnstructuredGridVolumeZSweepMapper,

and, as the ground truth, gum's exact reference renderer (gumReferenceRenderer), into one PNG
with each panel's frame time and its error against the reference (RMS / max, in 1/255).
VTK's three mappers read the scalar opacity as an attenuation coefficient o / u (projected
tetra: measured, see Documentation/algorithms/pre-integration.md), gum's mapper as a
transmittance (see Benchmarks/gumBenchMapper.py), so each error is against the reference of its
own opacity model. Needs an X display (scripts/with-xvfb.sh).

    usage (from the repository root, with gum built in BUILD):
      PYTHONPATH=BUILD/lib/python3.11/site-packages:/usr/lib/python3/dist-packages \\
        scripts/with-xvfb.sh /usr/bin/python3 Documentation/figures/compare_mappers_figure.py \\
        [--mesh FILE.vtu] [--scalars NAME] [--cells N] [--size S] [--peak F] [--width F]
        [--perspective] [--output PNG]   (default output: Documentation/images/compare-mappers.png)
"""
import argparse
import os
import sys

import numpy as np

from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import (vtkCamera, vtkColorTransferFunction, vtkVolume,
                                         vtkVolumeProperty)
from vtkmodules.vtkRenderingVolume import (vtkProjectedTetrahedraMapper,
                                           vtkUnstructuredGridVolumeRayCastMapper,
                                           vtkUnstructuredGridVolumeZSweepMapper)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (OpenGL factory overrides)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401

import gum

HERE = os.path.dirname(os.path.abspath(__file__))
# the mapper benchmark's window, frame timing, framebuffer grab and exact reference image
sys.path.insert(0, os.path.join(HERE, "..", "..", "Benchmarks"))
import gumBenchMapper as bench  # noqa: E402


def reference(mesh, prop, cam, size, attenuation):
    model = bench.ATTENUATION if attenuation else bench.TRANSMITTANCE
    return bench.reference(mesh, prop, cam, size, model)




def load_mesh(path, scalars, cells):
    if path is None:
        src = gum.gumMeshSource()
        src.SetMeshType(gum.gumMeshSource.SPHERE_DISTANCE)
        src.SetTargetNumberOfCells(cells)
        src.Update()
        mesh = src.GetOutput()
    else:
        if path.endswith(".vtu"):
            from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader as Reader
        else:
            from vtkmodules.vtkIOLegacy import vtkUnstructuredGridReader as Reader
        r = Reader()
        r.SetFileName(path)
        r.Update()
        tets = gum.gumTetrahedralize()  # hexahedra, wedges, ... -> tetrahedra; tets unchanged
        tets.SetInputConnection(r.GetOutputPort())
        tets.Update()
        mesh = tets.GetOutput()
    if scalars:
        if mesh.GetPointData().GetArray(scalars) is None:
            sys.exit("no point array %r in the mesh" % scalars)
        mesh.GetPointData().SetActiveScalars(scalars)
    if mesh.GetNumberOfCells() == 0 or mesh.GetPointData().GetScalars() is None:
        sys.exit("the mesh needs tetrahedra and point scalars")
    return mesh


def peak_property(scalar_range, peak, width, diagonal):
    """A faint blue haze plus a narrow, nearly opaque peak at `peak` (fraction of the range)."""
    lo, hi = scalar_range
    d = hi - lo
    c, w = lo + peak * d, 0.5 * width * d
    ctf = vtkColorTransferFunction()
    ctf.AddRGBPoint(lo, 0.25, 0.45, 1.0)
    ctf.AddRGBPoint(c - w, 0.25, 0.45, 1.0)
    ctf.AddRGBPoint(c, 1.0, 0.9, 0.35)
    ctf.AddRGBPoint(c + w, 1.0, 0.35, 0.1)
    ctf.AddRGBPoint(hi, 1.0, 0.35, 0.1)
    otf = vtkPiecewiseFunction()
    otf.AddPoint(lo, 0.0)
    otf.AddPoint(c - w, 0.03)
    otf.AddPoint(c, 0.95)
    otf.AddPoint(c + w, 0.03)
    otf.AddPoint(hi, 0.03)
    prop = vtkVolumeProperty()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(diagonal / 40.0)
    prop.SetInterpolationTypeToLinear()
    return prop


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mesh", help=".vtu or .vtk file (default: gum's sphere-distance cube)")
    ap.add_argument("--scalars", help="point array to render (default: the active scalars)")
    ap.add_argument("--cells", type=int, default=30000, help="cells of the generated mesh")
    ap.add_argument("--size", type=int, default=320)
    ap.add_argument("--peak", type=float, default=0.45, help="peak position, fraction of range")
    ap.add_argument("--width", type=float, default=0.02, help="peak width, fraction of range")
    ap.add_argument("--perspective", action="store_true")
    ap.add_argument("--output", default=os.path.join(HERE, "..", "images", "compare-mappers.png"))
    args = ap.parse_args(argv)

    mesh = load_mesh(args.mesh, args.scalars, args.cells)
    b = mesh.GetBounds()
    diagonal = float(np.linalg.norm([b[1] - b[0], b[3] - b[2], b[5] - b[4]]))
    prop = peak_property(mesh.GetPointData().GetScalars().GetRange(), args.peak, args.width,
                         diagonal)
    gum_cls = getattr(gum, "gumPreIntegratedProjectedTetrahedraMapper", None)
    panels = []
    if gum_cls is not None:
        panels.append(("gum pre-integrated PT\n(exact per-fragment)", gum_cls, False))
    else:
        print("note: this build has no gumPreIntegratedProjectedTetrahedraMapper", file=sys.stderr)
    panels += [("VTK projected tetra", vtkProjectedTetrahedraMapper, True),
               ("VTK Bunyk ray cast", vtkUnstructuredGridVolumeRayCastMapper, True),
               ("VTK Z sweep", vtkUnstructuredGridVolumeZSweepMapper, True)]

    win, ren = bench.make_window(args.size)
    ren.ResetCamera(b)
    cam = ren.GetActiveCamera()
    cam.SetParallelProjection(0 if args.perspective else 1)
    cam.Azimuth(35)
    cam.Elevation(25)
    cam.OrthogonalizeViewUp()
    cam.SetFocalPoint(*(np.array(cam.GetFocalPoint()) + 0.0123 * diagonal))
    cam.Zoom(1.2)
    ren.ResetCameraClippingRange(b)
    fixed = vtkCamera()
    fixed.DeepCopy(cam)

    results, refs = [], {}
    for label, cls, attenuation in panels:
        mapper = cls()
        mapper.SetInputData(mesh)
        vol = vtkVolume()
        vol.SetMapper(mapper)
        vol.SetProperty(prop)
        ren.RemoveAllViewProps()
        ren.AddVolume(vol)
        cam.DeepCopy(fixed)
        win.Render()  # first frame: uploads, tables
        dt = bench.render_timed(win)
        image = bench.grab(win)
        if attenuation not in refs:
            refs[attenuation] = reference(mesh, prop, fixed, args.size, attenuation)
        ref = refs[attenuation][0]
        err = np.abs(image - ref)
        results.append((label, image, dt, float(np.sqrt(np.mean(err ** 2))), float(err.max())))
        print("%-40s %.3f s  RMS %.2f/255  max %.0f/255" % (label.replace("\n", " "), dt,
                                                          results[-1][3], results[-1][4]))
        ren.RemoveAllViewProps()
        mapper.ReleaseGraphicsResources(win)
    ref_image, ref_s = refs[False] if False in refs else reference(mesh, prop, fixed,
                                                                   args.size, False)
    win.Finalize()

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    n = len(results) + 1
    fig, axes = plt.subplots(1, n, figsize=(2.7 * n, 3.2))
    for ax, (label, image, dt, rms, mx) in zip(axes, results):
        ax.imshow(np.clip(image, 0, 255).astype(np.uint8), origin="lower")
        ax.set_title("%s\n%.2f s, RMS %.1f, max %.0f" % (label, dt, rms, mx), fontsize=7)
    axes[-1].imshow(np.clip(ref_image, 0, 255).astype(np.uint8), origin="lower")
    axes[-1].set_title("gum exact reference\n(ray walking, %.1f s)" % ref_s, fontsize=7)
    for ax in axes:
        ax.set_xticks([])
        ax.set_yticks([])
    fig.suptitle("%d tets, opacity peak %.0f %% of the range wide at %.0f %%, %s; errors in "
                 "1/255 against the reference" % (mesh.GetNumberOfCells(), 100 * args.width,
                                                  100 * args.peak, "perspective" if
                                                  args.perspective else "orthographic"),
                 fontsize=8)
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    os.makedirs(os.path.dirname(os.path.abspath(args.output)), exist_ok=True)
    fig.savefig(args.output, dpi=120)
    print("wrote " + args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
