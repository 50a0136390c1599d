"""VTK's own vtkProjectedTetrahedraMapper drawing a mesh in the order of a given visibility sort
(gum's or VTK's), shared by TestVisibilitySort.py and the visibility-sorting page's figure
(Documentation/figures/visibility_sorting_figure.py)."""
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (OpenGL factories)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow, vtkVolume
from vtkmodules.vtkRenderingVolume import vtkProjectedTetrahedraMapper


def sorted_pt_window(data, sort, prop, size):
    """An off-screen size x size window on a white background that draws `data` with the volume
    property `prop` through VTK's projected tetrahedra mapper in the order of `sort`, its camera
    reset to the data. Returns (window, renderer, volume)."""
    mapper = vtkProjectedTetrahedraMapper()
    mapper.SetInputData(data)
    mapper.SetVisibilitySort(sort)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    ren = vtkRenderer()
    ren.SetBackground(1, 1, 1)
    ren.AddVolume(volume)
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(size, size)
    win.AddRenderer(ren)
    ren.ResetCamera()
    return win, ren, volume
