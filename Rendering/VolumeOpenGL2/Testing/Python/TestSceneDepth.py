#!/usr/bin/env python3
"""The scene's depth buffer is copied for a volume only where opaque geometry can clip it
(gumOpenGLRenderTarget::HasOpaqueGeometry): a visible actor whose data set is empty (ParaView
keeps such an actor in every view) draws no depth and must not cost a depth copy every frame,
while a real opaque actor must still clip the volume."""
import unittest

from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper

import volume_scenes as V


def actor_of(polydata_or_port):
    pm = vtkPolyDataMapper()
    if isinstance(polydata_or_port, vtkPolyData):
        pm.SetInputData(polydata_or_port)
    else:
        pm.SetInputConnection(polydata_or_port)
    actor = vtkActor()
    actor.SetMapper(pm)
    return actor


class TestSceneDepth(unittest.TestCase):
    def render(self, props):
        img = V.linear_ramp(16)
        cam = V.camera(parallel=True, distance=3.0, azimuth=0.0, elevation=0.0, scale=0.8)
        m = V.mapper()
        scene = V.Scene(img, V.ramp(unit=0.3), cam, size=(64, 64), mapper=m, props=props)
        image = scene.render()
        return m.GetLastFrameUsedSceneDepth(), image

    def test_empty_actor_needs_no_depth(self):
        alone_used, alone = self.render(())
        empty_used, with_empty = self.render((actor_of(vtkPolyData()),))
        no_mapper = vtkActor()  # a visible actor without a mapper
        none_used, _ = self.render((no_mapper,))
        sphere = vtkSphereSource()
        sphere.SetRadius(0.2)
        sphere_used, clipped = self.render((actor_of(sphere.GetOutputPort()),))
        print("scene depth used: alone %s, empty actor %s, actor without mapper %s, sphere %s"
              % (alone_used, empty_used, none_used, sphere_used))
        self.assertFalse(alone_used)
        self.assertFalse(empty_used)
        self.assertFalse(none_used)
        self.assertEqual(float(abs(with_empty - alone).max()), 0.0)
        # the check can fail: a real opaque actor does use the depth and clips the volume
        self.assertTrue(sphere_used)
        self.assertLess(clipped[32, 32, 3], 0.9 * alone[32, 32, 3])


if __name__ == "__main__":
    unittest.main()
