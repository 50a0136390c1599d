"""What the convexification and edge-collapse figure scripts share: a convexified generated mesh,
the window, the real or imaginary part of a convexified grid, a field-data value, and writing the
window to a PNG."""
import os
import sys

from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkFiltersCore import vtkThreshold
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkWindowToImageFilter
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (text)

import gum


def window(width, height):
    """An off-screen render window without multisampling (the same pixels on every run)."""
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(width, height)
    win.SetMultiSamples(0)
    return win


def part(grid, imaginary):
    """The real (imaginary = 0) or imaginary (1) cells of a convexified grid."""
    t = vtkThreshold()
    t.SetInputData(grid)
    t.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, "Imaginary")
    t.SetLowerThreshold(imaginary - 0.5)
    t.SetUpperThreshold(imaginary + 0.5)
    t.SetThresholdFunction(vtkThreshold.THRESHOLD_BETWEEN)
    t.Update()
    return t.GetOutput()


def field(ds, name):
    """The first value of field-data array `name`."""
    return ds.GetFieldData().GetArray(name).GetValue(0)


def save(win, path):
    """Renders the window and writes it to `path` (PNG)."""
    win.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.Update()
    w = vtkPNGWriter()
    w.SetFileName(path)
    w.SetInputConnection(grab.GetOutputPort())
    w.Write()
    print("wrote", os.path.normpath(path))


def convexified(mesh_type, cells):
    """gumConvexify on a generated mesh (gumMeshSource); exits when it fails."""
    src = gum.gumMeshSource()
    src.SetMeshType(mesh_type)
    src.SetTargetNumberOfCells(cells)
    conv = gum.gumConvexify()
    conv.SetInputConnection(src.GetOutputPort())
    conv.Update()
    if not conv.GetConvexified():
        sys.exit("convexification failed")
    return conv
