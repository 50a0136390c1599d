#!/usr/bin/env python3
"""shaders/gumAdaptiveTextureLookup.glsl (thesis §5.3, Eqs. 5.1-5.3) compiles as a fragment
shader in the driver's GLSL (with a main that calls gumAdaptiveLookup), and the check rejects a
broken copy of it (a misspelt function), so it can fail. What the lookup computes is tested on
its CPU mirror, gum::AdaptiveLookup (Core.AdaptiveVolumeTexture.*)."""
import os
import unittest

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow
from vtkmodules.vtkRenderingOpenGL2 import vtkShader

SOURCE_DIR = os.environ.get("GUM_SOURCE_DIR", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", ".."))
GLSL = os.path.join(SOURCE_DIR, "Rendering", "VolumeOpenGL2", "shaders", "gumAdaptiveTextureLookup.glsl")
MAIN = "\nout vec4 colour;\nvoid main() { colour = vec4(gumAdaptiveLookup(vec3(0.25, 0.5, 0.75))); }\n"


class AdaptiveTextureLookupGLSL(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.window = vtkRenderWindow()
        cls.window.SetOffScreenRendering(1)
        cls.window.AddRenderer(vtkRenderer())
        cls.window.SetSize(8, 8)
        cls.window.Render()

    def compile(self, source):
        self.window.MakeCurrent()
        s = vtkShader()
        s.SetType(vtkShader.Fragment)
        s.SetSource("#version 150\n" + source + MAIN)
        return s.Compile(), s.GetError()

    def test_compiles(self):
        with open(GLSL) as f:
            source = f.read()
        ok, error = self.compile(source)
        self.assertTrue(ok, error)
        broken, _ = self.compile(source.replace("mix(c0, c1, f.z)", "mixx(c0, c1, f.z)"))
        self.assertFalse(broken, "a broken shader must not compile")


if __name__ == "__main__":
    unittest.main()
