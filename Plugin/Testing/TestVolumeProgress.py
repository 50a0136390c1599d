"""'gum Volume' in pvbatch: the first frame's expensive preparation shows as the representation's
progress in the data-pipeline phase, never during a render (issue 15 item 4).

    pvbatch TestVolumeProgress.py PLUGIN.so
    paraview --script=RunInParaViewGUI.py  (GUM_TEST_SCRIPT=TestVolumeProgress.py: --gui)

In the GUI the same checks hold while the Qt client's progress bar (pqProgressManager,
pqProgressWidget, which repaints on each step) follows the representation's progress.

gumUnstructuredGridVolumeRepresentation's RequestData has its active gum mapper build the mesh
model, face adjacency, per-cell data (and for the pre-integrated mapper the sort's phase I) with
PrepareData, reporting it as the representation's ProgressEvent: ParaView's progress handler
relays that as it relays any filter's. The render then reuses what was built (the delivered
piece is a shallow copy of the prepared grid), and the representation reports nothing in it: a
progress event inside a render let the GUI repaint mid-frame (reverted commit b99a745).

For each gum mapper, on a 60 k-tet mesh:
 - during the view's Update, the representation's progress rises, never falls, to 1 in at least
   three events, and the session's progress handler (what the GUI's progress bar and
   servermanager.SetProgressPrintingEnabled listen to) relays it, rising, under the
   representation's progress text;
 - during the Render after it the representation reports nothing, and the mapper builds no
   per-cell data again (NumberOfDataBuilds stays 1);
 - a re-render from another viewpoint, and an Update with unchanged data, report nothing;
 - a data change (another cell count) reports a new rising run in its Update.
The checks are shown to reject a falling, an unfinished and a flat sequence. Prints OK at the end.
"""
import sys

import os

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402
from paraview.modules.vtkRemotingCore import vtkPVSession  # noqa: E402
from pv_test_support import call_on, checker, new_view  # noqa: E402

GUI = "--gui" in sys.argv[2:]
LoadPlugin(sys.argv[1], remote=False, ns=globals())
check, failures = checker(timed=False)


def rises_to_one(values):
    return (len(values) >= 3 and values[0] <= 0.05 and values[-1] == 1.0 and
            all(b >= a for a, b in zip(values, values[1:])) and len(set(values)) >= 3)


def frame_events(values):
    """A mapper's frame run: the executive reports 0 and 1 for updating its input first."""
    while values[:2] == [0.0, 1.0]:
        values = values[2:]
    return values


# negative controls of the check itself
check(rises_to_one([0.0, 0.3, 0.85, 1.0]), "the check accepts a rising run")
check(not rises_to_one([0.0, 0.9, 0.3, 1.0]), "the check rejects a falling run")
check(not rises_to_one([0.0, 0.4, 0.9]), "the check rejects an unfinished run")
check(not rises_to_one([0.0, 1.0]), "the check rejects a run without steps")

# the session's progress handler: relays at most one event per ProgressInterval (1 s in pvbatch)
handler = servermanager.ActiveConnection.Session.GetProgressHandler()
handler.SetProgressInterval(0.0)
relayed = []
handler.AddObserver("ProgressEvent", lambda o, e: relayed.append(
    (o.GetLastProgressText() or "", o.GetLastProgress())))

for mapper in ("gum pre-integrated", "gum ray cast"):
    src = gumMeshSource(MeshType=0, TargetNumberOfCells=60000)
    view = new_view(64, gui=GUI)
    disp = Show(src, view)
    disp.SetRepresentationType("gum Volume")
    ColorBy(disp, ("POINTS", "SphereDistance"))
    disp.gumMapper = mapper
    # the display is a vtkPVCompositeRepresentation; "gum Volume" is its active
    # gumUnstructuredGridVolumeRepresentation (pvbatch: the same process, the same object)
    rep = disp.GetClientSideObject().GetActiveRepresentation()
    check(rep.GetClassName() == "gumUnstructuredGridVolumeRepresentation", rep.GetClassName())
    sub = disp.SMProxy.GetProperty("gumTableSize").GetParent()
    pt = mapper == "gum pre-integrated"

    def builds():
        return int(call_on(sub, vtkPVSession.RENDER_SERVER, "GetGumNumberOfDataBuilds" if pt
                           else "GetGumRayCastNumberOfDataBuilds"))

    def drew():
        return call_on(sub, vtkPVSession.RENDER_SERVER, "GetGumLastDrawnCells" if pt
                       else "GetGumRayCastLastRays") > 0
    values = []
    rep.AddObserver("ProgressEvent", lambda o, e: values.append(o.GetProgress()))

    del relayed[:]
    view.Update()
    check(rises_to_one(values), "%s: Update: the representation's progress rises to 1 "
          "(%d events: %s)" % (mapper, len(values), ", ".join("%.2f" % v for v in values)))
    # (the handler drops an event within ProgressInterval, at least 0.01 s, of the last one it
    # relayed, so the final 100 %% may be among the dropped; on a loaded machine all but one of
    # the steps may fall within that interval of another filter's or step's event, so one
    # relayed step above 0 is what is required)
    texts = set(t for t, _ in relayed if t.startswith("gum Volume"))
    percents = [p for t, p in relayed if t in texts]
    check(len(texts) == 1 and len(percents) >= 1 and percents[-1] > 0 and
          all(b >= a for a, b in zip(percents, percents[1:])),
          "%s: the progress handler relays it, rising (%r: %s %%)" % (
              mapper, sorted(texts), " ".join(str(p) for p in percents)))
    check(builds() == 1, "%s: Update built the per-cell data once (%d)" % (
        mapper, builds()))

    del values[:]
    del relayed[:]
    mapper_values = []
    gm = rep.GetActiveVolumeMapper()
    mtag = gm.AddObserver("ProgressEvent", lambda o, e: mapper_values.append(o.GetProgress()))
    Render(view)
    check(values == [], "%s: the first Render: no progress of the representation (%r)" % (
        mapper, values))
    check(not [t for t, _ in relayed if t.startswith("gum Volume")],
          "%s: the first Render: nothing relayed under gum Volume's text" % mapper)
    check(builds() == 1,
          "%s: the Render reused the prepared data (builds %d)" % (mapper, builds()))
    check(drew(), "%s: the Render drew the volume" % mapper)
    # the mapper's own event still covers its first frame (tables, sort, upload)
    run = frame_events(mapper_values)
    check(rises_to_one(run), "%s: the mapper's own progress in the first Render (%s)" %
          (mapper, ", ".join("%.2f" % v for v in run)))
    gm.RemoveObserver(mtag)

    del values[:]
    view.CameraPosition = [3.1, 2.3, 4.2]
    Render(view)
    view.Update()
    check(values == [], "%s: a re-render and an unchanged Update report nothing (%r)" % (
        mapper, values))

    src.TargetNumberOfCells = 50000
    view.Update()
    check(rises_to_one(values), "%s: a data change reports a new run in its Update (%d events)" % (
        mapper, len(values)))
    Render(view)
    check(builds() == 2, "%s: builds after the data change: %d" % (
        mapper, builds()))
    Delete(disp)
    Delete(view)
    Delete(src)

print("OK" if not failures else "FAILED: %d checks" % len(failures), flush=True)
if not GUI:  # the GUI's runner reads the last line; SystemExit would end its Python shell
    sys.exit(1 if failures else 0)
