#!/usr/bin/env python3
"""What the figure scripts of Documentation/figures/ share: VTK windows and text, colour tables,
gum's sources and filters as the figures use them, and writing Documentation/images/<topic>.png
(PNGs are kept under MAX_BYTES). Imported by the scripts, not run.

Importing it selects matplotlib's Agg backend (the scripts take `plt` from here) and loads VTK's
OpenGL and text factories.
"""
import os
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (the figure scripts take plt from here)

from vtkmodules.vtkCommonCore import vtkLogger, vtkLookupTable  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkDataObject  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkThreshold  # noqa: E402
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGWriter  # noqa: E402
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,  # noqa: E402
                                         vtkRenderWindow, vtkTextActor, vtkWindowToImageFilter)
from vtkmodules.util import numpy_support  # noqa: E402
import vtkmodules.vtkRenderingFreeType  # noqa: E402,F401  (text actors)
import vtkmodules.vtkRenderingOpenGL2  # noqa: E402,F401  (OpenGL factory overrides)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: E402,F401

import gum  # noqa: E402

vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_WARNING)

HERE = os.path.dirname(os.path.abspath(__file__))
DOCUMENTATION = os.path.dirname(HERE)
IMAGES = os.path.join(DOCUMENTATION, "images")
MAX_BYTES = 150 * 1024

# gum's face convention (gum/TetMesh.h, thesis §3.3): face i = local vertices (i, i+1, i+2) mod 4
FACE_VERTEX = [(0, 1, 2), (1, 2, 3), (2, 3, 0), (3, 0, 1)]
OPPOSITE_VERTEX = [3, 0, 1, 2]


# ---- helpers ------------------------------------------------------------------------------------

def orient3d(a, b, c, d):
    """Floating-point det(b - a, c - a, d - a) (the figures use well-shaped cells only)."""
    return float(np.dot(np.cross(np.subtract(b, a), np.subtract(c, a)), np.subtract(d, a)))


def outward_normal(p, i):
    """Outward unit normal of face i of the tet p[0..3], decided as gum does: away from the
    opposite vertex."""
    a, b, c = (np.asarray(p[k], float) for k in FACE_VERTEX[i])
    n = np.cross(b - a, c - a)
    if np.dot(n, np.asarray(p[OPPOSITE_VERTEX[i]], float) - a) > 0:
        n = -n
    return n / np.linalg.norm(n)


def field(ds, name):
    a = ds.GetFieldData().GetArray(name)
    return None if a is None else int(a.GetValue(0))


def make_window(width, height):
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(width, height)
    win.SetMultiSamples(8)
    return win


def add_renderer(win, viewport, background=(1.0, 1.0, 1.0)):
    ren = vtkRenderer()
    ren.SetViewport(*viewport)
    ren.SetBackground(*background)
    win.AddRenderer(ren)
    return ren


def add_text(ren, text, x=8, y=8, size=15, color=(0.1, 0.1, 0.1), top=False, bold=False):
    t = vtkTextActor()
    t.SetInput(text)
    p = t.GetTextProperty()
    p.SetFontSize(size)
    p.SetColor(*color)
    p.SetBold(bold)
    if top:
        p.SetVerticalJustificationToTop()
    # pixels from the lower-left corner of the renderer's own viewport
    t.GetPositionCoordinate().SetCoordinateSystemToViewport()
    t.GetPositionCoordinate().SetValue(x, y)
    ren.AddActor2D(t)
    return t


def add_text_top(ren, win, text, size=15, bold=True):
    """Title in the upper-left corner of a renderer's viewport."""
    w, h = win.GetSize()
    v = ren.GetViewport()
    return add_text(ren, text, x=8, y=int((v[3] - v[1]) * h) - 8, size=size, top=True, bold=bold)


def category_lut(n, seed=7):
    """A lookup table of n well-separated colours, for ids."""
    rng = np.random.default_rng(seed)
    cmap = plt.get_cmap("tab20")
    order = rng.permutation(max(n, 1))
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(n)
    lut.SetTableRange(0, n - 1)
    for k in range(n):
        r, g, b, _ = cmap((order[k] % 20) / 19.0)
        lut.SetTableValue(k, r, g, b, 1.0)
    lut.Build()
    return lut


def colormap_lut(name="viridis", lo=0.0, hi=1.0, n=256):
    cmap = plt.get_cmap(name)
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(n)
    lut.SetTableRange(lo, hi)
    for k in range(n):
        r, g, b, _ = cmap(k / (n - 1))
        lut.SetTableValue(k, r, g, b, 1.0)
    lut.Build()
    return lut


def save_window(win, name):
    win.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.ReadFrontBufferOff()
    grab.Update()
    path = os.path.join(IMAGES, name)
    w = vtkPNGWriter()
    w.SetCompressionLevel(9)
    w.SetFileName(path)
    w.SetInputConnection(grab.GetOutputPort())
    w.Write()
    shrink_png(path)
    return path


def window_to_array(win):
    """The rendered window as an (h, w, 3) uint8 array (for matplotlib compositions)."""
    win.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.ReadFrontBufferOff()
    grab.Update()
    img = grab.GetOutput()
    w, h, _ = img.GetDimensions()
    a = numpy_support.vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, -1)
    return np.flipud(a[:, :, :3])


def save_figure(fig, name):
    path = os.path.join(IMAGES, name)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    shrink_png(path)
    return path


def shrink_png(path):
    """Keeps a PNG under MAX_BYTES: re-encodes it with a 256-colour palette when it is larger
    (renderings with smooth shading compress badly)."""
    if os.path.getsize(path) <= MAX_BYTES:
        return
    from PIL import Image
    img = Image.open(path).convert("RGB")
    img.quantize(colors=256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE).save(
        path, optimize=True)


def surface_actor(data, color=None, opacity=1.0, scalars=None, lut=None, cell_scalars=False,
                  edges=False, edge_color=(0.15, 0.15, 0.15)):
    surf = vtkDataSetSurfaceFilter()
    surf.SetInputData(data)
    m = vtkPolyDataMapper()
    m.SetInputConnection(surf.GetOutputPort())
    if scalars:
        m.ScalarVisibilityOn()
        if cell_scalars:
            m.SetScalarModeToUseCellFieldData()
        else:
            m.SetScalarModeToUsePointFieldData()
        m.SelectColorArray(scalars)
        if lut is not None:
            m.SetLookupTable(lut)
            m.UseLookupTableScalarRangeOn()
    else:
        m.ScalarVisibilityOff()
    a = vtkActor()
    a.SetMapper(m)
    if color is not None:
        a.GetProperty().SetColor(*color)
    a.GetProperty().SetOpacity(opacity)
    if edges:
        a.GetProperty().EdgeVisibilityOn()
        a.GetProperty().SetEdgeColor(*edge_color)
        a.GetProperty().SetLineWidth(0.6)
    return a


def mesh_source(kind, cells, jitter=0.0, seed=1):
    s = gum.gumMeshSource()
    s.SetMeshType(kind)
    s.SetTargetNumberOfCells(cells)
    s.SetJitter(jitter)
    s.SetSeed(seed)
    s.Update()
    return s


def convexified(kind, cells):
    """gumConvexify on a generated mesh (mesh_source); exits when it fails."""
    conv = gum.gumConvexify()
    # (the data, not the port: the source object is not kept alive here)
    conv.SetInputData(mesh_source(kind, cells).GetOutput())
    conv.Update()
    if not conv.GetConvexified():
        sys.exit("convexification failed")
    return conv


def imaginary_part(grid, imaginary):
    """The real (imaginary = 0) or imaginary (1) cells of a convexified grid."""
    t = vtkThreshold()
    t.SetInputData(grid)
    t.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, "Imaginary")
    t.SetLowerThreshold(imaginary - 0.5)
    t.SetUpperThreshold(imaginary + 0.5)
    t.SetThresholdFunction(vtkThreshold.THRESHOLD_BETWEEN)
    t.Update()
    return t.GetOutput()


def set_camera(ren, position, focal, up=(0, 0, 1), zoom=1.0):
    cam = ren.GetActiveCamera()
    cam.SetPosition(*position)
    cam.SetFocalPoint(*focal)
    cam.SetViewUp(*up)
    ren.ResetCamera()
    cam.Zoom(zoom)


def poly_actor(poly, color, opacity=1.0, scalars=None, lut=None):
    m = vtkPolyDataMapper()
    m.SetInputData(poly)
    if scalars:
        m.SetScalarModeToUsePointFieldData()
        m.SelectColorArray(scalars)
        m.SetLookupTable(lut)
        m.UseLookupTableScalarRangeOn()
        m.ScalarVisibilityOn()
    else:
        m.ScalarVisibilityOff()
    a = vtkActor()
    a.SetMapper(m)
    a.GetProperty().SetColor(*color)
    a.GetProperty().SetOpacity(opacity)
    return a


def run(make):
    """Calls `make` (a function that writes one figure and returns its path), prints the path
    and size, and checks the size against MAX_BYTES."""
    os.makedirs(IMAGES, exist_ok=True)
    path = make()
    print("%-60s %7d bytes" % (os.path.relpath(path, DOCUMENTATION), os.path.getsize(path)))
    assert os.path.getsize(path) <= MAX_BYTES, path
    return 0
