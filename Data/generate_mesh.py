#!/usr/bin/env python3
"""Writes one of the thesis's synthetic tetrahedral meshes to a .vtu file (gumMeshSource).

    usage: generate_mesh.py {SphereDistance,TrefoilTube,HeatSink,ThreeTetCycle} OUT.vtu
                            [--cells N] [--seed S] [--jitter J]

The same arguments always give the same mesh (see Data/README.md). Needs the gum Python package
(PYTHONPATH=<build>/lib/python3.11/site-packages:/usr/lib/python3/dist-packages).
"""
import argparse
import sys

from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

import gum

TYPES = {"SphereDistance": gum.gumMeshSource.SPHERE_DISTANCE,
         "TrefoilTube": gum.gumMeshSource.TREFOIL_TUBE,
         "HeatSink": gum.gumMeshSource.HEAT_SINK,
         "ThreeTetCycle": gum.gumMeshSource.THREE_TET_CYCLE}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mesh", choices=sorted(TYPES))
    ap.add_argument("output")
    ap.add_argument("--cells", type=int, default=20000, help="target number of tets (1 to 2e7)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jitter", type=float, default=0.0, help="interior jitter, 0 to 0.25")
    args = ap.parse_args(argv)
    src = gum.gumMeshSource()
    src.SetMeshType(TYPES[args.mesh])
    src.SetTargetNumberOfCells(args.cells)
    src.SetSeed(args.seed)
    src.SetJitter(args.jitter)
    w = vtkXMLUnstructuredGridWriter()
    w.SetInputConnection(src.GetOutputPort())
    w.SetFileName(args.output)
    w.SetDataModeToAppended()
    w.SetCompressorTypeToZLib()
    if not w.Write():
        print("writing %s failed" % args.output, file=sys.stderr)
        return 1
    out = src.GetOutput()
    print("%s: %d tets, %d points -> %s" % (args.mesh, out.GetNumberOfCells(),
                                            out.GetNumberOfPoints(), args.output))
    return 0


if __name__ == "__main__":
    sys.exit(main())
