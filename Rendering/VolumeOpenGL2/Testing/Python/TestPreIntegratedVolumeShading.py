#!/usr/bin/env python3
"""gumPreIntegratedVolumeMapper's shaded isosurfaces (thesis §5.1; the volume property's Shade,
Ambient, Diffuse, Specular, SpecularPower and the renderer's lights) against gumReferenceRenderer's
image-data path, which lights every exact crossing with the exact gradient of the trilinear field
(gum::ShadeIsosurface in double). Every bound is shown to reject a wrong image: the mapper with
shading off, and with the light moved."""
import unittest

import numpy as np

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkRenderingCore import vtkLight

import gum
import volume_scenes as V

SIZE = (48, 48)


def lit(prop, shade=True):
    prop.SetShade(1 if shade else 0)
    prop.SetAmbient(0.2)
    prop.SetDiffuse(0.7)
    prop.SetSpecular(0.4)
    prop.SetSpecularPower(20.0)
    return prop


def scene_light(direction, color=(1.0, 1.0, 1.0), intensity=1.0, kind="scene"):
    """A directional light shining from `direction` (towards the focal point at the origin, or
    in camera coordinates for a camera light)."""
    light = vtkLight()
    if kind == "camera":
        light.SetLightTypeToCameraLight()
    else:
        light.SetLightTypeToSceneLight()
    light.SetPositional(0)
    light.SetPosition(*direction)
    light.SetFocalPoint(0.0, 0.0, 0.0)
    light.SetColor(*color)
    light.SetIntensity(intensity)
    return light


class TestPreIntegratedVolumeShading(unittest.TestCase):
    def scene(self, name, parallel, only):
        img = V.blobs(32) if name == "blobs" else V.frog()
        lo, hi = img.GetPointData().GetScalars().GetRange()
        values = (lo + 0.45 * (hi - lo) + 0.0137, lo + 0.7 * (hi - lo) + 0.0137)
        prop = lit(V.ramp(unit=max(img.GetBounds()[1::2]) / 4.0, low=lo, high=hi, peak=0.3))
        cam = V.view_of(img, parallel=parallel)

        def isos(r):
            r.SetNumberOfIsoValues(2)
            r.SetIsoValue(0, values[0])
            r.SetIsoValue(1, values[1])
            r.SetIsoColor(0, 1.0, 0.6, 0.2)
            r.SetIsoBackColor(0, 0.2, 0.5, 1.0)
            r.SetIsoOpacity(0, 0.5)
            r.SetIsoSurfacesOnly(only)
        return img, prop, cam, isos

    def reference(self, img, prop, cam, isos, lights=()):
        ref = gum.gumReferenceRenderer()
        ref.SetOpacityMapping(ref.TRANSMITTANCE)
        ref.SetInputData(img)
        ref.SetVolumeProperty(prop)
        ref.SetCamera(cam)
        ref.SetSize(*SIZE)
        for light in lights:
            ref.AddLight(light)
        isos(ref)
        ref.Update()
        return vtk_to_numpy(ref.GetOutput().GetPointData().GetArray("gumRGBA")).reshape(
            SIZE[1], SIZE[0], 4).astype(np.float64)

    def mapper_image(self, img, prop, cam, isos, lights=(), mode=0, shade=True):
        m = V.mapper(mode)
        m.SetEarlyTerminationOpacity(1.0)
        m.SetSampleDistanceToOneVoxel()
        isos(m)
        prop.SetShade(1 if shade else 0)
        s = V.Scene(img, prop, cam, size=SIZE, mode=mode, mapper=m)
        for light in lights:
            s.renderer.AddLight(light)
        a = s.render()
        prop.SetShade(1)
        return a, s

    def check(self, name, parallel, only, bound, lights=(), moved=None):
        img, prop, cam, isos = self.scene(name, parallel, only)
        r = self.reference(img, prop, cam, isos, lights)
        self.assertGreater(r[..., 3].max(), 0.9)
        a, _ = self.mapper_image(img, prop, cam, isos, lights)
        mx, err = V.covered_errors(a, r)
        flat = V.covered_errors(self.mapper_image(img, prop, cam, isos, lights, shade=False)[0], r)[1]
        wrong = V.covered_errors(self.mapper_image(img, prop, cam, isos, moved)[0], r)[1]
        print("shaded isosurfaces %s %s %s, %d light(s): RMS %.3f max %.2f /255; shading off "
              "%.2f, light moved %.2f" % (name, "parallel" if parallel else "perspective",
                                          "only" if only else "mixed", max(len(lights), 1), err,
                                          mx, flat, wrong))
        self.assertLessEqual(err, bound)
        self.assertGreater(flat, bound, "the bound rejects the flat isosurfaces")
        self.assertGreater(wrong, bound, "the bound rejects the light moved")
        return a

    def check_headlight_parallel(self, name):
        # the renderer's automatic headlight (measured RMS 0.000 / 0.043 blobs, 0.001 / 0.038 frog,
        # only / mixed); negative controls: shading off 16-40, a light 40 degrees off the view 10-26
        _, _, cam, _ = self.scene(name, True, True)
        p, f = np.array(cam.GetPosition()), np.array(cam.GetFocalPoint())
        d = (p - f) / np.linalg.norm(p - f)
        side = np.cross(d, np.array(cam.GetViewUp()))
        moved = scene_light(tuple(np.cos(0.7) * d + np.sin(0.7) * side))
        self.check(name, True, True, 0.2, moved=[moved])
        self.check(name, True, False, 0.2, moved=[moved])

    def test_headlight_parallel_blobs(self):
        self.check_headlight_parallel("blobs")

    def test_headlight_parallel_frog(self):
        self.check_headlight_parallel("frog")

    def test_scene_lights_perspective(self):
        # two coloured scene lights and a camera light (measured 0.007 / 0.044); negative controls:
        # shading off 12-28, the first light moved 12-28
        lights = [scene_light((1.0, 2.0, 3.0), (1.0, 0.9, 0.7), 0.8),
                  scene_light((-2.0, 0.5, 1.0), (0.4, 0.5, 1.0), 0.6),
                  scene_light((0.3, 0.4, 1.0), kind="camera", intensity=0.5)]
        moved = [scene_light((-1.0, -2.0, 3.0), (1.0, 0.9, 0.7), 0.8)] + lights[1:]
        self.check("blobs", False, True, 0.2, lights, moved)
        self.check("blobs", False, False, 0.2, lights, moved)

    def test_frog_perspective(self):
        # the real volume in perspective, headlight (the rays set up in double on the host);
        # measured 0.004 only, 0.033 mixed; negative controls: shading off 26-36, a light 40
        # degrees off the view 16-21
        _, _, cam, _ = self.scene("frog", False, True)
        p, f = np.array(cam.GetPosition()), np.array(cam.GetFocalPoint())
        d = (p - f) / np.linalg.norm(p - f)
        side = np.cross(d, np.array(cam.GetViewUp()))
        moved = [scene_light(tuple(np.cos(0.7) * d + np.sin(0.7) * side))]
        self.check("frog", False, True, 0.2, moved=moved)
        self.check("frog", False, False, 0.2, moved=moved)

    def test_fast_2d_shades_as_exact(self):
        # FAST_2D renders isosurfaces through the exact cells (as EXACT), shading included
        img, prop, cam, isos = self.scene("blobs", True, False)
        a = self.mapper_image(img, prop, cam, isos, mode=0)[0]
        b = self.mapper_image(img, prop, cam, isos, mode=1)[0]
        self.assertEqual(float(np.abs(a - b).max()), 0.0)
        flat = self.mapper_image(img, prop, cam, isos, mode=1, shade=False)[0]
        self.assertGreater(float(np.abs(a - flat).max()), 0.1)

    def test_shade_off_is_flat(self):
        # Shade off gives the flat image of the mapper before shading, exactly; the statistics
        img, prop, cam, isos = self.scene("frog", True, True)
        prop.SetShade(0)
        r = self.reference(img, prop, cam, isos)
        a = self.mapper_image(img, prop, cam, isos, shade=False)[0]
        mx, err = V.covered_errors(a, r)
        print("flat (Shade off) frog parallel: RMS %.3f max %.2f /255" % (err, mx))
        self.assertLessEqual(err, 0.1)
        # the lighting coefficients do not matter while Shade is off
        prop.SetAmbient(1.0)
        prop.SetDiffuse(0.0)
        b = self.mapper_image(img, prop, cam, isos, shade=False)[0]
        self.assertEqual(float(np.abs(a - b).max()), 0.0)

    def test_too_many_lights(self):
        # at most MaximumIsoLights (8) lights: a 9th is left out with a warning (the image is
        # that of the first eight), a positional light is used as a directional one (a note)
        from gum_test_grids import observe
        img, prop, cam, isos = self.scene("blobs", True, True)
        lights = [scene_light((np.cos(k), np.sin(k), 2.0), intensity=0.12) for k in range(9)]
        m = V.mapper()
        m.SetEarlyTerminationOpacity(1.0)
        isos(m)
        msgs = observe(m)
        s = V.Scene(img, prop, cam, size=SIZE, mapper=m)
        for light in lights:
            s.renderer.AddLight(light)
        nine = s.render()
        self.assertTrue(any("beyond the first 8" in w for w in msgs.warnings), msgs.warnings)
        s.renderer.RemoveLight(lights[8])
        eight = s.render()
        self.assertEqual(float(np.abs(nine - eight).max()), 0.0)
        s.renderer.RemoveLight(lights[7])
        self.assertGreater(float(np.abs(s.render() - eight).max()), 0.0, "the 8th light is used")
        lights[0].SetPositional(1)
        s.render()
        self.assertTrue(any("positional" in w for w in msgs.warnings), msgs.warnings)


    def test_shade_warning_once_per_property_change(self):
        # Shade on without isosurfaces: the property's note "shading of the volume is ignored"
        # is given once per change of the property (object and MTime), not per frame; a table
        # setting that re-reads the same property does not repeat it; a changed property (here
        # Shade off and on again, then another coefficient) gives it again
        from gum_test_grids import observe
        img = V.blobs(16)
        lo, hi = img.GetPointData().GetScalars().GetRange()
        prop = lit(V.ramp(unit=4.0, low=lo, high=hi, peak=0.3))
        m = V.mapper()
        msgs = observe(m)
        s = V.Scene(img, prop, V.view_of(img, parallel=True), size=(24, 24), mapper=m)

        def shading_notes():
            return sum("shading of the volume is ignored" in w for w in msgs.warnings)
        s.render()
        self.assertEqual(shading_notes(), 1, msgs.warnings)
        s.render()
        s.render()
        self.assertEqual(shading_notes(), 1, "the same property again: no second note")
        m.SetTableSize(m.GetTableSize() // 2)  # re-reads the unchanged property
        s.render()
        self.assertEqual(shading_notes(), 1, "a table setting: the same property, no note")
        prop.SetShade(0)
        s.render()
        self.assertEqual(shading_notes(), 1, "Shade off: no note")
        prop.SetShade(1)
        s.render()
        self.assertEqual(shading_notes(), 2, "Shade on again: the note again")
        prop.SetAmbient(0.3)
        s.render()
        s.render()
        self.assertEqual(shading_notes(), 3, "a changed property: the note once more")
        self.assertEqual(msgs.errors, [])


if __name__ == "__main__":
    unittest.main()
