"""What the plugin tests share (run by pvbatch, pvpython or the GUI; this folder is on their
sys.path): PASS / FAIL reporting, a bare render view, the transfer function of a "gum Volume",
screenshots as arrays, gum's exact reference image of the same scene, and the client/server
plumbing. paraview.simple and VTK are imported inside the functions, so importing this module
connects to nothing."""
import time


def listening(port):
    """Whether a socket listens on `port` (from /proc/net/tcp and tcp6)."""
    for name in ("/proc/net/tcp", "/proc/net/tcp6"):
        try:
            lines = open(name).read().splitlines()[1:]
        except OSError:
            continue
        for line in lines:
            cols = line.split()
            if int(cols[1].split(":")[1], 16) == port and cols[3] == "0A":
                return True
    return False


def call_on(proxy, location, method):
    """The value `method` (no arguments) returns on the VTK object of `proxy` in the process
    `location` (vtkPVSession.CLIENT, RENDER_SERVER, ...): numbers as float, other replies as
    their text."""
    from paraview.modules.vtkRemotingClientServerStream import vtkClientServerStream
    text = ("Invoke stream(\nInvoke stream(\nInvoke id(1) GetSIObject uint32(%d)\n)"
            " GetVTKObject\n) %s\n" % (proxy.GetGlobalID(), method))
    stream = vtkClientServerStream()
    assert stream.StreamFromString(text)
    session = proxy.GetSession()
    session.ExecuteStream(location, stream, False)
    reply = session.GetLastResult(location).StreamToString().split()
    assert reply[0] == "Reply", reply
    v = reply[1]
    for prefix in ("int32(", "float64(", "bool("):
        if v.startswith(prefix):
            return float(v[len(prefix):-1])
    return v


def capture_vtk_output():
    """Routes VTK's output window (warnings, errors, and pvbatch's own Python prints) into a
    string; returns (window, restore): window.GetOutput() is the text so far, restore() puts
    the previous output window back. Print nothing while it is active."""
    from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
    previous = vtkOutputWindow.GetInstance()
    window = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(window)
    return window, lambda: vtkOutputWindow.SetInstance(previous)


def checker(prefix="", timed=True):
    """(check, failures): check(cond, msg) prints "PASS: " or "FAIL: ", `prefix`, `msg` and
    (when `timed`) the seconds since this call, and appends the failed messages to
    `failures`."""
    failures = []
    t0 = time.time()

    def check(cond, msg):
        line = ("PASS: " if cond else "FAIL: ") + prefix + msg
        if timed:
            line += " [%.1f s]" % (time.time() - t0)
        print(line, flush=True)
        if not cond:
            failures.append(msg)

    return check, failures


def new_view(size, gui=False):
    """A size x size render view with a black background, no orientation axes and no colour
    palette; `gui`: placed in a layout first (the GUI renders a view only once it has one)."""
    from paraview.simple import AssignViewToLayout, CreateView
    view = CreateView("RenderView")
    if gui:
        AssignViewToLayout(view)
    view.ViewSize = [size, size]
    view.OrientationAxesVisibility = 0
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.Background = [0.0, 0.0, 0.0]
    return view


def set_transfer_function(disp, array, colours, opacity, unit):
    """Colours `disp` by the point array `array` with the colours [(x, r, g, b)] (RGB, not
    rescaled, not discretised), the opacities [(x, o)] (linear) and the opacity unit distance
    `unit`; returns (lut, pwf)."""
    from paraview.simple import ColorBy, GetColorTransferFunction, GetOpacityTransferFunction
    ColorBy(disp, ("POINTS", array))
    lut = GetColorTransferFunction(array)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.ColorSpace = "RGB"
    lut.Discretize = 0
    lut.RGBPoints = [v for p in colours for v in p]
    pwf = GetOpacityTransferFunction(array)
    pwf.Points = [v for x, o in opacity for v in (x, o, 0.5, 0.0)]
    disp.ScalarOpacityUnitDistance = unit
    return lut, pwf


def screenshot(view, path, size):
    """Renders `view`, saves it at size x size to `path` (PNG) and returns its RGB as float64,
    shape (size, size, 3), row 0 at the bottom."""
    import numpy as np
    from paraview.simple import Render, SaveScreenshot
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    Render(view)
    SaveScreenshot(path, view, ImageResolution=[size, size])
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    nx, ny, _ = img.GetDimensions()
    a = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(ny, nx, -1)[:, :, :3]
    return a.astype(np.float64)


def volume_property(colours, opacity, unit):
    """A vtkVolumeProperty with the colours [(x, r, g, b)], opacities [(x, o)] and opacity unit
    distance `unit`."""
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty
    ctf = vtkColorTransferFunction()
    for x, r, g, b in colours:
        ctf.AddRGBPoint(x, r, g, b)
    otf = vtkPiecewiseFunction()
    for x, o in opacity:
        otf.AddPoint(x, o)
    prop = vtkVolumeProperty()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(otf)
    prop.SetScalarOpacityUnitDistance(unit)
    return prop


def view_camera(view):
    """A vtkCamera placed as `view`'s: position, focal point, view up, and its view angle or,
    for a parallel projection, its parallel scale."""
    from vtkmodules.vtkRenderingCore import vtkCamera
    cam = vtkCamera()
    cam.SetPosition(view.CameraPosition)
    cam.SetFocalPoint(view.CameraFocalPoint)
    cam.SetViewUp(view.CameraViewUp)
    if view.CameraParallelProjection:
        cam.SetParallelProjection(1)
        cam.SetParallelScale(view.CameraParallelScale)
    else:
        cam.SetViewAngle(view.CameraViewAngle)
    return cam


def reference_image(mesh, camera, prop, size, opacity_mapping=None):
    """gum's exact reference renderer (gumReferenceRenderer, ray walking) of `mesh` (its active
    point scalars) at size x size: RGB in [0, 255] as float64, row 0 at the bottom as the PNG
    reader gives a screenshot; `opacity_mapping` as SetOpacityMapping (None: its default)."""
    import gum
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    ref = gum.gumReferenceRenderer()
    ref.SetInputData(mesh)
    ref.SetCamera(camera)
    ref.SetVolumeProperty(prop)
    ref.SetSize(size, size)
    if opacity_mapping is not None:
        ref.SetOpacityMapping(opacity_mapping)
    ref.Update()
    rgba = vtk_to_numpy(ref.GetOutput().GetPointData().GetArray("gumRGBA"))
    return np.clip(rgba.reshape(size, size, 4)[:, :, :3], 0, 1).astype(np.float64) * 255


def require_proxies(names, ns):
    """Exits (after a FAIL line) unless every proxy of `names` is in `ns` (the globals that
    LoadPlugin(..., ns=globals()) filled)."""
    import sys
    for name in names:
        if name not in ns:
            print("FAIL: %s is not available in paraview.simple" % name)
            sys.exit(1)


def field(proxy, name, port=0):
    """The first value of the field-data array `name` of `proxy`'s output `port` (from the
    server's data information)."""
    return proxy.GetDataInformation(port).DataInformation.GetFieldDataInformation() \
        .GetArrayInformation(name).GetComponentRange(0)[0]
