"""What the client/server tests share (run by pvpython; this folder is on their sys.path)."""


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
