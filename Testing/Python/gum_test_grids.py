"""Small hand-made unstructured grids, gum's generated meshes, a message catcher and a filter
runner, shared by the Python bad-input tests (Testing/Python/TestBadInput.py, the pre-integrated
mapper's TestPreIntegratedPTBadInput.py), the visibility-sort test and the filter tests
(tetrahedra, convexify, edge collapse); and, for the rendering tests (pt_scenes.py, the
reference renderer's tests), a volume property from lists of points and gum's exact reference
image."""
from vtkmodules.vtkCommonCore import vtkCommand, vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkUnstructuredGrid

# five points and two tetrahedra sharing the face (1, 2, 3): cell 0 has its apex at the origin,
# cell 1 at (1, 1, 1)
UNIT = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)]
TWO = [[0, 1, 2, 3], [4, 1, 3, 2]]


def _doubles(name, values):
    a = vtkDoubleArray()
    a.SetName(name)
    for v in values:
        a.InsertNextValue(v)
    return a


def tets(points, cells, scalars=None, cell_scalars=None, kind=VTK_TETRA):
    """An unstructured grid of `points` (double precision) and `cells` of type `kind`, with
    point scalars "s" and cell scalars "c" where given."""
    ug = vtkUnstructuredGrid()
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    for p in points:
        pts.InsertNextPoint(p)
    ug.SetPoints(pts)
    for c in cells:
        ug.InsertNextCell(kind, len(c), c)
    if scalars is not None:
        ug.GetPointData().SetScalars(_doubles("s", scalars))
    if cell_scalars is not None:
        ug.GetCellData().SetScalars(_doubles("c", cell_scalars))
    return ug


class Messages:
    """The error and warning texts an object emitted (through its ErrorEvent / WarningEvent)."""

    def __init__(self):
        self.errors, self.warnings = [], []

    def __repr__(self):
        return "errors=%r warnings=%r" % (self.errors, self.warnings)


def observe(obj):
    """Returns a Messages that collects the texts of obj's errors and warnings from now on."""
    m = Messages()

    def on_error(caller, event, data):
        m.errors.append(data)

    def on_warning(caller, event, data):
        m.warnings.append(data)
    on_error.CallDataType = 'string0'
    on_warning.CallDataType = 'string0'
    obj.AddObserver(vtkCommand.ErrorEvent, on_error)
    obj.AddObserver(vtkCommand.WarningEvent, on_warning)
    return m


def generated(kind, cells, jitter=0.0):
    """gum's generated mesh `kind` of about `cells` tetrahedra (gumMeshSource, default seed),
    its points jittered by `jitter` (gumMeshSource's default: 0)."""
    import gum  # (here: the hand-made grids above need only VTK)

    src = gum.gumMeshSource()
    src.SetMeshType(kind)
    src.SetTargetNumberOfCells(cells)
    src.SetJitter(jitter)
    src.Update()
    return src.GetOutput()


def volume_property(colours, opacities, unit, linear=False):
    """A vtkVolumeProperty with the colours [(s, r, g, b)], the opacities [(s, o)] and the
    opacity unit distance `unit`; `linear`: linear interpolation (else VTK's default)."""
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty

    ctf = vtkColorTransferFunction()
    for s, r, g, b in colours:
        ctf.AddRGBPoint(s, r, g, b)
    otf = vtkPiecewiseFunction()
    for s, o in opacities:
        otf.AddPoint(s, o)
    prop = vtkVolumeProperty()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(unit)
    if linear:
        prop.SetInterpolationTypeToLinear()
    return prop


def reference_rgba(grid, prop, cam, size, mapping=None):
    """gum's exact reference image of `grid` (gumReferenceRenderer) at `size` (w, h): float64
    premultiplied RGBA, shape (h, w, 4); `mapping`: an OpacityMapping, default the
    renderer's (LINEAR_ATTENUATION)."""
    import gum
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy

    r = gum.gumReferenceRenderer()
    if mapping is not None:
        r.SetOpacityMapping(mapping)
    r.SetInputData(grid)
    r.SetVolumeProperty(prop)
    r.SetCamera(cam)
    r.SetSize(*size)
    r.Update()
    out = r.GetOutput()
    w, h, _ = out.GetDimensions()
    return vtk_to_numpy(out.GetPointData().GetArray("gumRGBA")).reshape(h, w, 4).astype(
        np.float64)


def run_filter(cls, grid, **settings):
    """Runs a new `cls` on `grid` with Set<Name>(value) for each setting. Returns the filter, its
    output, its error and warning texts and the seconds Update took; f.failed_requests holds the
    executive's reports of a RequestData that returned 0 ("... returned failure for request")."""
    import time

    f = cls()
    for name, value in settings.items():
        getattr(f, "Set" + name)(value)
    f.SetInputData(grid)
    messages = observe(f)
    f.failed_requests = observe(f.GetExecutive()).errors
    start = time.time()
    f.Update()
    return f, f.GetOutput(), messages.errors, messages.warnings, time.time() - start


def volumes(grid):
    """The signed volume of every cell of `grid` (vtkCellSizeFilter)."""
    from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter

    f = vtkCellSizeFilter()
    f.SetInputData(grid)
    f.ComputeVertexCountOff()
    f.ComputeLengthOff()
    f.ComputeAreaOff()
    f.Update()
    a = f.GetOutput().GetCellData().GetArray("Volume")
    return [a.GetValue(i) for i in range(a.GetNumberOfTuples())]


def field(ds, name):
    """The one value of the field-data array `name` of `ds` (which must exist)."""
    a = ds.GetFieldData().GetArray(name)
    assert a is not None, "field data %s missing" % name
    return a.GetValue(0)


def with_vector_scalars(grid):
    """A copy of `grid` whose point scalars s are replaced by the 3-component array "vector"
    (s, 5 - 3 s, 40 s): component 0 is s, the magnitude differs from it everywhere."""
    s = grid.GetPointData().GetScalars()
    v = vtkDoubleArray()
    v.SetName("vector")
    v.SetNumberOfComponents(3)
    for i in range(s.GetNumberOfTuples()):
        x = s.GetValue(i)
        v.InsertNextTuple3(x, 5.0 - 3.0 * x, 40.0 * x)
    out = grid.NewInstance()
    out.DeepCopy(grid)
    out.GetPointData().SetScalars(v)
    return out
