#!/usr/bin/env python3
"""Image regression of gum's pre-integrated projected tetrahedra (the 8-bit window, volume over
a grey background), against baselines in Rendering/VolumeOpenGL2/Testing/Data/Baseline, with
the project's criterion (gum_image_metrics.compare: RMS <= 1/255 and 99.9th percentile <=
8/255). Scenes: the sphere-distance mesh with the two-ring transfer function (thesis Fig. 3.3),
the same in perspective, three isosurfaces (two-sided colours), isosurfaces mixed with the
volume, the three-tetrahedron cycle (Eq. 4.1) and the trefoil tube (non-convex). Every scene's
threshold is shown to reject its own render with the camera turned by 2 degrees, and the
two-ring scene also a transfer function 10 % more opaque.

Set GUM_UPDATE_BASELINE=1 to (re)write the baselines from this machine's renders."""
import os
import shutil
import unittest

import gum
import pt_scenes as S

BASELINES = os.path.join(S.SRC, "Rendering", "VolumeOpenGL2", "Testing", "Data", "Baseline")
SIZE = (128, 128)


def sphere():
    return S.mesh(gum.gumMeshSource.SPHERE_DISTANCE, 8000)


def save(sc, name):
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    path = os.path.join(S.OUT, name + ".png")
    os.makedirs(S.OUT, exist_ok=True)
    w2i = vtkWindowToImageFilter()
    w2i.SetInput(sc.window)
    w2i.ReadFrontBufferOff()
    w2i.Update()
    wr = vtkPNGWriter()
    wr.SetFileName(path)
    wr.SetInputConnection(w2i.GetOutputPort())
    wr.Write()
    return path


def scene(grid, prop, cam, setup=None):
    sc = S.Scene(grid, prop, cam, SIZE)
    sc.renderer.SetBackground(0.3, 0.3, 0.3)
    if setup:
        setup(sc.mapper)
    return sc


def render(sc, name):
    sc.render()
    return save(sc, name), sc.screenshot()


def isos(values, only):
    colors = [((1.0, 0.8, 0.2), (0.3, 0.3, 1.0)), ((0.2, 1.0, 0.4), (1.0, 0.2, 0.6)),
              ((0.9, 0.9, 0.9), (0.5, 0.5, 0.1))]

    def setup(m):
        m.SetNumberOfIsoValues(len(values))
        for i, v in enumerate(values):
            m.SetIsoValue(i, v)
            m.SetIsoColor(i, *colors[i][0])
            m.SetIsoBackColor(i, *colors[i][1])
        m.SetIsoSurfacesOnly(only)
    return setup


def cycle_scene():
    grid = S.mesh(gum.gumMeshSource.THREE_TET_CYCLE, 3)
    b = grid.GetBounds()
    r = grid.GetPointData().GetScalars().GetRange()
    # unit 0.12 of the width (0.3 before LINEAR_ATTENUATION, 2.5 times thinner at o = 0.9,
    # became the default): the cycle stays as dense as it was
    prop = S.two_rings(unit=0.12 * (b[1] - b[0]), rings=())
    prop.GetScalarOpacity().RemoveAllPoints()
    prop.GetScalarOpacity().AddPoint(r[0], 0.4)
    prop.GetScalarOpacity().AddPoint(r[1], 0.9)
    focal = (0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]))
    cam = S.camera(azimuth=0.0, elevation=0.0, focal=focal, distance=10.0 * (b[1] - b[0]),
                   scale=0.7 * max(b[1] - b[0], b[3] - b[2]))
    return grid, prop, cam


def trefoil_scene():
    grid = S.mesh(gum.gumMeshSource.TREFOIL_TUBE, 8000)
    r = grid.GetPointData().GetScalars().GetRange()
    prop = S.two_rings(unit=0.5, rings=())
    prop.GetScalarOpacity().RemoveAllPoints()
    prop.GetScalarOpacity().AddPoint(r[0], 0.2)
    prop.GetScalarOpacity().AddPoint(r[1], 0.9)
    return grid, prop, S.camera(elevation=50.0, scale=1.6)


# The sphere-distance field is symmetric about the sphere's centre: a camera turning about it
# would see the same rings. These cameras turn about a point off the centre, so 2 degrees move
# the rings by about a pixel.
OFF = (0.5, 0.3, 0.0)
SCENES = {
    "gumPT_TwoRings": lambda: (sphere(), S.two_rings(), S.camera(focal=OFF, scale=1.4), None),
    "gumPT_TwoRingsPerspective": lambda: (sphere(), S.two_rings(),
                                          S.camera(parallel=False, distance=4.0, angle=45.0,
                                                   focal=OFF),
                                          None),
    "gumPT_Isosurfaces": lambda: (sphere(), S.two_rings(), S.camera(),
                                  isos((0.12, 0.3, 0.55), True)),
    "gumPT_IsoMixed": lambda: (sphere(), S.two_rings(), S.camera(), isos((0.32,), False)),
    "gumPT_ThreeTetCycle": lambda: cycle_scene() + (None,),
    "gumPT_Trefoil": lambda: trefoil_scene() + (None,),
}


class TestPreIntegratedPTImage(unittest.TestCase):
    def check(self, name):
        grid, prop, cam, setup = SCENES[name]()
        sc = scene(grid, prop, cam, setup)
        path, image = render(sc, name)
        baseline = os.path.join(BASELINES, name + ".png")
        if os.environ.get("GUM_UPDATE_BASELINE") == "1":
            shutil.copyfile(path, baseline)
        ref = S.metrics.read_png(baseline)
        ok, report = S.metrics.compare(image, ref)
        print("%s vs baseline: %s" % (name, report))
        self.assertTrue(ok, report + " (result: %s)" % path)
        self.assertGreater(image.std(), 5.0, "the image is not blank")
        # the same criterion rejects this scene turned by 2 degrees (same window, new camera)
        sc.renderer.GetActiveCamera().Azimuth(2.0)
        _, turned = render(sc, name + "-turned")
        ok, report = S.metrics.compare(turned, ref)
        print("%s turned 2 degrees vs baseline: %s" % (name, report))
        self.assertFalse(ok, "a camera turned by 2 degrees must fail: " + report)
        sc.renderer.GetActiveCamera().Azimuth(-2.0)
        return ref, sc, prop

    def test_two_rings(self):
        ref, sc, prop = self.check("gumPT_TwoRings")
        # the same window with a transfer function 10 % more opaque
        more = S.two_rings(scale=1.1).GetScalarOpacity()
        prop.GetScalarOpacity().DeepCopy(more)
        _, wrong = render(sc, "gumPT_TwoRings-opacity")
        # the edit reached the tables (a local update: it leaves the range outside the rings)
        self.assertEqual((sc.mapper.GetNumberOfTableBuilds(),
                          sc.mapper.GetNumberOfTableUpdates()), (1, 1))
        ok, report = S.metrics.compare(wrong, ref)
        print("opacity +10% vs baseline:", report)
        self.assertFalse(ok, "a transfer function 10% more opaque must fail: " + report)

    def test_two_rings_perspective(self):
        self.check("gumPT_TwoRingsPerspective")

    def test_isosurfaces(self):
        self.check("gumPT_Isosurfaces")

    def test_iso_mixed(self):
        self.check("gumPT_IsoMixed")

    def test_three_tet_cycle(self):
        self.check("gumPT_ThreeTetCycle")

    def test_trefoil(self):
        self.check("gumPT_Trefoil")


if __name__ == "__main__":
    unittest.main(verbosity=2)
