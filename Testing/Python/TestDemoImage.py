#!/usr/bin/env python3
"""Image regression of the demo render (the README's main job: gum's pre-integrated projected
tetrahedra mapper, exact mode), with a baseline, and proof that the threshold rejects wrong
images: a slightly rotated camera, a small painted square, a different transfer-function scale,
a coarser mesh and the same scene drawn by VTK's projected tetrahedra mapper must all fail the
same comparison.

Set GUM_UPDATE_BASELINE=1 to (re)write the baseline from this machine's render."""
import os
import sys
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.environ.get("GUM_SOURCE_DIR", os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(SRC, "scripts"))
sys.path.insert(0, HERE)

import gum_demo  # noqa: E402
import gum_image_metrics as metrics  # noqa: E402

BASELINE = os.path.join(SRC, "Testing", "Data", "Baseline", "gumDemo.png")
OUT = os.environ.get("GUM_TEST_OUTPUT", "/tmp")
SIZE = (400, 400)
CELLS = 20000


def render(name, **kw):
    path = os.path.join(OUT, name)
    os.makedirs(OUT, exist_ok=True)
    gum_demo.render(path, cells=kw.pop("cells", CELLS), size=SIZE, **kw)
    return path, metrics.read_png(path)


class TestDemoImage(unittest.TestCase):
    def assertRejected(self, wrong, what, why):
        """The comparison with the baseline must fail for the image `wrong` (`what` differs)."""
        ok, report = metrics.compare(wrong, self.baseline)
        print(what + " vs baseline:", report)
        self.assertFalse(ok, why + ": " + report)

    @classmethod
    def setUpClass(cls):
        cls.path, cls.image = render("gumDemo.png")
        if os.environ.get("GUM_UPDATE_BASELINE") == "1":
            import shutil
            shutil.copyfile(cls.path, BASELINE)
        cls.baseline = metrics.read_png(BASELINE)

    def test_matches_baseline(self):
        ok, report = metrics.compare(self.image, self.baseline)
        print("demo vs baseline:", report)
        self.assertTrue(ok, report + " (result: %s)" % self.path)
        self.assertGreater(self.image.std(), 10.0, "the image is not blank")

    def test_rotated_camera_fails(self):
        _, wrong = render("gumDemo-rotated.png", azimuth=32.0)
        self.assertRejected(wrong, "2 degrees rotated", "a camera rotated by 2 degrees must fail")

    def test_painted_square_fails(self):
        wrong = self.image.copy()
        wrong[190:210, 190:210, :] = 255.0  # 400 of 160,000 pixels
        self.assertRejected(wrong, "20x20 white square", "a 20x20 white square must fail")

    def test_opacity_ten_percent_off_fails(self):
        _, wrong = render("gumDemo-opacity.png", unit_distance=0.44)
        self.assertRejected(wrong, "opacity unit distance +10%",
                            "a transfer function 10% less opaque must fail")

    def test_vtk_projected_tetra_fails(self):
        _, wrong = render("gumDemo-vtk.png", renderer="vtk")
        self.assertRejected(wrong, "VTK's projected tetra",
                            "the baseline is gum's renderer: VTK's image must fail")

    def test_other_mesh_resolution_fails(self):
        _, wrong = render("gumDemo-coarse.png", cells=10000)
        self.assertRejected(wrong, "half the cells", "a mesh of half the resolution must fail")


if __name__ == "__main__":
    unittest.main(verbosity=2)
