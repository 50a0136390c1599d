#!/usr/bin/env python3
"""`import gum` from plain /usr/bin/python3 and run a whole pipeline through it."""
import sys
import unittest


class TestImport(unittest.TestCase):
    def test_import_and_pipeline(self):
        import gum
        for name in ("gumMeshSource", "gumTetrahedralize", "gumCleanTetrahedra",
                     "gumMeshProperties"):
            self.assertTrue(hasattr(gum, name), name)
        self.assertTrue(gum.__file__.endswith("__init__.py"))
        src = gum.gumMeshSource()
        src.SetMeshType(gum.gumMeshSource.HEAT_SINK)
        src.SetTargetNumberOfCells(5000)
        clean = gum.gumCleanTetrahedra()
        clean.SetInputConnection(src.GetOutputPort())
        props = gum.gumMeshProperties()
        props.SetInputConnection(clean.GetOutputPort())
        props.Update()
        out = props.GetOutput()
        self.assertGreater(out.GetNumberOfCells(), 3000)
        self.assertEqual(out.GetNumberOfCells(), src.GetOutput().GetNumberOfCells(),
                         "a clean generated mesh loses no cell")
        self.assertFalse(props.GetIsConvex())
        self.assertIsNotNone(out.GetPointData().GetArray("gumGradient"))
        # the class works with ParaView's VTK: it is a vtkAlgorithm of vtkmodules
        from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm
        self.assertIsInstance(props, vtkAlgorithm)

    def test_interpreter(self):
        self.assertEqual(sys.version_info[:2], (3, 11), "the wrappers are built for Python 3.11")


if __name__ == "__main__":
    unittest.main(verbosity=2)
