"""Runs TestVolumeRepresentation.py inside the ParaView GUI (the Qt client, builtin session):

    GUM_TEST_SOURCE_DIR=THIS_DIR GUM_TEST_PLUGIN=PLUGIN.so GUM_TEST_OUTDIR=DIR \
        paraview --dr --script=THIS_DIR/RunInParaViewGUI.py --exit

The GUI's Python shell runs this file with no arguments of its own, so the plugin and the output
folder come from the environment. The same checks as in pvbatch then hold in the GUI process:
the plugin loads into the Qt client, "gum Volume" is offered for an unstructured grid, its
options reach the mapper that renders in the GUI's OpenGL context, and the image matches gum's
reference renderer while the stock "Volume" does not. The GUI keeps running after an
exception, so the outcome is the last line printed: OK, or ERROR / FAIL (ctest's regexes).
"""
import os
import runpy
import sys

_here = os.environ["GUM_TEST_SOURCE_DIR"]  # this folder (the GUI gives no __file__)
sys.path.insert(0, _here)  # for the tests' shared helpers (pv_test_support)
# GUM_TEST_SCRIPT: another test of this folder to run in the GUI (TestVolumeProgress.py), with
# the plugin and --gui as its arguments
_script = os.environ.get("GUM_TEST_SCRIPT", "TestVolumeRepresentation.py")
_test = os.path.join(_here, _script)
if _script == "TestVolumeRepresentation.py":
    sys.argv = [_test, os.environ["GUM_TEST_PLUGIN"], os.environ["GUM_TEST_OUTDIR"], "--gui"]
else:
    sys.argv = [_test, os.environ["GUM_TEST_PLUGIN"], "--gui"]
try:
    runpy.run_path(_test, run_name="__main__")
except SystemExit as e:
    if e.code not in (None, 0):
        print("ERROR: the test exited with %s" % e.code, flush=True)
except Exception as e:  # noqa: BLE001  (reported, the GUI would only log it)
    print("ERROR: %s: %s" % (type(e).__name__, e), flush=True)
    raise
