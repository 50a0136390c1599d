"""Client/server: a pvserver loads the gum plugin, a pvpython client drives the filters on it
and fetches the results. Run inside a private network namespace (see run_client_server.sh):
pvserver 5.11 listens on every interface and cannot be told to bind loopback only.
usage: pvpython TestClientServer.py PVSERVER PLUGIN.so PORT"""
import subprocess
import sys
import time

from pv_test_support import listening

pvserver, plugin, port = sys.argv[1], sys.argv[2], int(sys.argv[3])
server = subprocess.Popen([pvserver, "--server-port=%d" % port, "--force-offscreen-rendering"],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
try:
    from paraview import servermanager as sm
    from paraview.simple import *  # noqa: F401,F403

    # connect only once the server listens: a refused first try logs VTK errors ("ERR|"), which
    # fail the test even when the retry connects
    for _ in range(300):
        if listening(port) or server.poll() is not None:
            break
        time.sleep(0.1)
    try:
        Connect("localhost", port)
    except Exception:
        print("FAIL: could not connect to pvserver")
        sys.exit(1)
    assert sm.ActiveConnection.IsRemote(), "the client is connected to a remote server"
    session = sm.ActiveConnection.Session
    LoadPlugin(plugin, remote=True, ns=globals())
    for name in ("gumMeshSource", "gumTetrahedralize", "gumCleanTetrahedra", "gumMeshProperties"):
        assert name in globals(), name + " not available after loading the plugin on the server"

    src = gumMeshSource(MeshType=1, TargetNumberOfCells=3000)
    clean = gumCleanTetrahedra(Input=src)
    SetActiveSource(clean)
    clean.UpdatePipeline()
    props = gumMeshProperties(Input=clean)
    props.UpdatePipeline()
    info = props.GetDataInformation().DataInformation.GetFieldDataInformation()
    convex = info.GetArrayInformation("gumIsConvex").GetComponentRange(0)[0]
    assert convex == 0, "the trefoil tube is not convex (computed on the server)"
    ug = sm.Fetch(props)
    n = ug.GetNumberOfCells()
    assert n == src.GetDataInformation().GetNumberOfCells() and n > 2000, n
    assert ug.GetPointData().GetArray("gumGradient") is not None
    print("client/server: %d tets analysed on the server" % n)
    # tear down: drop every proxy and VTK reference, then close the connection so that pvserver
    # exits by itself
    del ug, info
    Delete(props)
    Delete(clean)
    Delete(src)
    del props, clean, src
    Disconnect()
    session.CloseSession()  # close the socket now; the session object can outlive Disconnect
    del session
    import gc
    gc.collect()
    server.wait(timeout=30)  # pvserver exits once its client is gone
    print("OK")
finally:
    if server.poll() is None:
        server.terminate()
        try:
            server.wait(timeout=10)
        except subprocess.TimeoutExpired:
            server.kill()
