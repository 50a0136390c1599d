"""'gum Volume' in pvbatch: the first frame's progress reaches the representation (issue 15 item
4). The gum mappers report a first frame (cell data, tables, sort, upload) as their
ProgressEvent; gumUnstructuredGridVolumeRepresentation forwards it as its own ProgressEvent, as
ParaView's filters report theirs.

    pvbatch TestVolumeProgress.py PLUGIN.so

With gum's pre-integrated mapper, the representation's progress during the first Render must rise, never
fall, to 1, with steps in between; a second Render from another viewpoint reports nothing (the
check is shown to reject a falling and an unfinished sequence). Prints OK at the end."""
import sys

from paraview.simple import *  # noqa: F401,F403

LoadPlugin(sys.argv[1], remote=False, ns=globals())
failures = []


def check(cond, msg):
    print(("PASS: " if cond else "FAIL: ") + msg, flush=True)
    if not cond:
        failures.append(msg)


def frame_events(values):
    """The frame's own run: the executive reports 0 and 1 for updating the input first."""
    while values[:2] == [0.0, 1.0]:
        values = values[2:]
    return values


def rises_to_one(values):
    return (len(values) >= 3 and values[0] <= 0.05 and values[-1] == 1.0 and
            all(b >= a for a, b in zip(values, values[1:])) and len(set(values)) >= 3)


check(rises_to_one([0.0, 0.3, 0.85, 1.0]), "the check accepts a rising run")
check(not rises_to_one([0.0, 0.9, 0.3, 1.0]), "the check rejects a falling run")
check(not rises_to_one([0.0, 0.4, 0.9]), "the check rejects an unfinished run")

# the default mapper of "gum Volume" (the ray caster forwards the same way; its own stages are
# tested in RenderingVolumeOpenGL2.MapperProgress)
for mapper in ("gum pre-integrated",):
    src = gumMeshSource(MeshType=0, TargetNumberOfCells=60000)
    view = CreateView("RenderView")
    view.ViewSize = [64, 64]
    disp = Show(src, view)
    disp.SetRepresentationType("gum Volume")
    ColorBy(disp, ("POINTS", "SphereDistance"))
    disp.SelectMapper = mapper
    # the display is a vtkPVCompositeRepresentation; "gum Volume" is its active
    # gumUnstructuredGridVolumeRepresentation
    rep = disp.GetClientSideObject().GetActiveRepresentation()
    check(rep.GetClassName() == "gumUnstructuredGridVolumeRepresentation", rep.GetClassName())
    values = []
    rep.AddObserver("ProgressEvent", lambda o, e: values.append(o.GetProgress()))
    Render(view)
    run = frame_events(list(values))
    check(rises_to_one(run), "%s: the first frame's progress rises to 1 (%d events: %s)" % (
        mapper, len(run), ", ".join("%.2f" % v for v in run)))
    del values[:]
    view.CameraPosition = [3.1, 2.3, 4.2]
    Render(view)
    check(frame_events(list(values)) == [], "%s: a re-sorted frame reports nothing (%r)" % (
        mapper, values))
    Delete(disp)
    Delete(view)
    Delete(src)

print("OK" if not failures else "FAILED: %d checks" % len(failures), flush=True)
sys.exit(1 if failures else 0)
