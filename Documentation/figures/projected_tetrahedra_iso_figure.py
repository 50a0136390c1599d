#!/usr/bin/env python3
"""Renders Documentation/images/projected-tetrahedra-iso.png (or PNG) for
Documentation/algorithms/projected-tetrahedra.md: gum mapper isosurfaces, iso 0.3 of the sphere
distance (12 k cells): TABLE (the thesis's isosurface table, with its cracks), FLAT (crossings per
fragment), SMOOTH (ambient 0.1, diffuse 0.7, specular 0.3, power 20), semi-transparent (opacity
0.5) TABLE and FLAT.

    usage (from the repository root, with gum built in BUILD):
      PYTHONPATH=BUILD/lib/python3.11/site-packages:/usr/lib/python3/dist-packages \\
        scripts/with-xvfb.sh /usr/bin/python3 \\
        Documentation/figures/projected_tetrahedra_iso_figure.py [PNG]
"""
import os
import sys
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "Rendering", "VolumeOpenGL2", "Testing",
                                "Python"))
import numpy as np
import gum
import pt_scenes as S
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.util.numpy_support import numpy_to_vtk

grid = S.mesh(gum.gumMeshSource.SPHERE_DISTANCE, 12000)
M = gum.gumPreIntegratedProjectedTetrahedraMapper
panels = []
for shading, opacity, light in ((M.TABLE, 1.0, (0, 1, 0, 1)), (M.FLAT, 1.0, (0, 1, 0, 1)),
                                (M.SMOOTH, 1.0, (0.1, 0.7, 0.3, 20)),
                                (M.TABLE, 0.5, (1, 0, 0, 1)), (M.FLAT, 0.5, (1, 0, 0, 1))):
    prop = S.two_rings()
    prop.SetAmbient(light[0]); prop.SetDiffuse(light[1])
    prop.SetSpecular(light[2]); prop.SetSpecularPower(light[3])
    sc = S.Scene(grid, prop, S.camera(), (256, 256))
    m = sc.mapper
    m.SetIsoValue(0, 0.3)
    m.SetIsoColor(0, 1.0, 0.75, 0.3)
    m.SetIsoBackColor(0, 1.0, 0.75, 0.3)
    m.SetIsoOpacity(0, opacity)
    m.IsoSurfacesOnlyOn()
    m.SetIsoSurfaceShading(shading)
    img = sc.render()
    rgb = img[..., :3] + (1.0 - img[..., 3:4]) * 0.0  # over black
    panels.append(np.clip(rgb, 0, 1))
out = np.concatenate(panels, axis=1)
u8 = (255 * out + 0.5).astype(np.uint8)
h, w = u8.shape[:2]
im = vtkImageData(); im.SetDimensions(w, h, 1)
im.GetPointData().SetScalars(numpy_to_vtk(u8.reshape(-1, 3)))
path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "images",
                                                         "projected-tetrahedra-iso.png")
wr = vtkPNGWriter(); wr.SetFileName(path); wr.SetInputData(im); wr.Write()
print("wrote", path, w, h)
