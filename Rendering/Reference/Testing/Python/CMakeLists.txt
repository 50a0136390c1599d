# Reference renderer and image metrics from Python: numbers against closed forms, and the
# comparison with VTK's unstructured-grid ray caster. One file, five ctest entries (each under
# ~10 s): the closed forms and metrics; VTK on the convex mesh (with the wrong gum images that
# must be rejected); VTK in perspective on a finer convex mesh, and VTK's opacity trap; VTK on
# the non-convex meshes; the centred view (rays through vertices, reported).
function (gum_reference_python_test name)
  gum_add_python_test(NAME RenderingReference.${name} SCRIPT TestReferenceRenderer.py
    ARGS ${ARGN})
endfunction ()

set(_vtk TestAgainstVTKRayCaster)
gum_reference_python_test(Python TestImageMetrics TestReferenceRenderer)
gum_reference_python_test(PythonVTKConvex ${_vtk}.test_convex_mesh_within_one_255th)
gum_reference_python_test(PythonVTKConvexFine
  ${_vtk}.test_convex_perspective_fine_mesh_within_one_255th
  ${_vtk}.test_vtk_opacity_trap_is_visible)
gum_reference_python_test(PythonVTKNonConvex ${_vtk}.test_non_convex_meshes)
gum_reference_python_test(PythonVTKCentredView ${_vtk}.test_rays_through_vertices)

# issue 13: the opacity convention against VTK's projected tetrahedra, transfer-function input
# (its bad-input cases observe the executive's 'returned failure' themselves)
gum_add_python_test(NAME RenderingReference.PythonOpacityMapping SCRIPT TestOpacityMapping.py)

# issue 18: the image-data path (trilinear field, voxel-face and control-point cuts) against the
# tet path on a linear field, closed forms, a numpy brute force on a synthetic volume and on the
# frog crop; bad input (its cases observe the executive's 'returned failure' themselves)
gum_add_python_test(NAME RenderingReference.PythonImage SCRIPT TestImageReference.py)
# issue 18: the opacity convention of VTK's image-data GPU ray caster (TRANSMITTANCE) against
# the image-data reference, smooth ramp, small sample distance
gum_add_python_test(NAME RenderingReference.PythonImageOpacityMapping
  SCRIPT TestImageOpacityMapping.py)
