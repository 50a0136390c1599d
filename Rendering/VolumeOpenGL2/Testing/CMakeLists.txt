# Tests of gum's pre-integrated projected tetrahedra: C++ accuracy against the reference
# renderer (float images), Python features, bad input and image regression with baselines.
add_executable(gumTestPreIntegratedPTAccuracy Cxx/TestPreIntegratedPTAccuracy.cxx)
target_link_libraries(gumTestPreIntegratedPTAccuracy PRIVATE
  gum::RenderingVolumeOpenGL2 gum::RenderingVolume gum::FiltersSources gum::FiltersAdaptors
  gumCore VTK::RenderingOpenGL2 VTK::RenderingCore VTK::CommonDataModel)
vtk_module_autoinit(TARGETS gumTestPreIntegratedPTAccuracy
  MODULES VTK::RenderingOpenGL2 gum::RenderingVolumeOpenGL2)
foreach (part IN ITEMS sphere sphere256 meshes cycle modes)
  add_test(NAME RenderingVolumeOpenGL2.Accuracy.${part}
    COMMAND gumTestPreIntegratedPTAccuracy ${part})
  set_tests_properties(RenderingVolumeOpenGL2.Accuracy.${part} PROPERTIES
    LABELS "gum"
    FAIL_REGULAR_EXPRESSION "ERR\\||Segmentation fault"
    TIMEOUT 120)
endforeach ()

# Python tests: one ctest per test method (each a few seconds); the bad-input tests provoke the
# mapper's errors and check them through observers (their classes are named *BadInput)
function (gum_pt_python_test script class)
  set(expects)
  if (class MATCHES "BadInput$")
    set(expects EXPECTS_VTK_ERRORS)
  endif ()
  foreach (method IN LISTS ARGN)
    gum_add_python_test(NAME RenderingVolumeOpenGL2.${script}.${method}
      SCRIPT Python/Test${script}.py ARGS ${class}.test_${method} TIMEOUT 120 ${expects})
  endforeach ()
endfunction ()

if (VTK_WRAP_PYTHON)
  gum_pt_python_test(PreIntegratedPT TestPreIntegratedPT
    factory_gives_opengl_mapper caches host_copies_released table_local_update smooth_isosurface
    smooth_isosurface_fast_2d flat_isosurface_without_cracks
    semi_transparent_isosurface culling_counts_transparent_cells opaque_geometry
    imaginary_cells_never_drawn lod_budget modes_differ)
  # one mapper in several windows: alternating, and after a window's context is lost
  gum_pt_python_test(PreIntegratedPTWindows TestPTWindows
    windows_alternate lost_context_exact_isovalues lost_context_fast_2d_knots)
  gum_pt_python_test(PreIntegratedPTBadInput TestBadInput
    good_input_is_silent no_scalars cell_scalars_only non_tetrahedral_cells nan_scalars
    empty_mesh zero_size_window flat_cell)
  # issue 14's findings in the mapper (vector scalars, NaN isovalues, a volume scaled by 0,
  # THESIS_PT's table cost bounded)
  gum_pt_python_test(PreIntegratedPTFindings TestFindingsBadInput
    vector_scalars_use_component_0 non_finite_isovalues_are_named volume_scaled_by_zero
    tiny_scene thesis_pt_table_of_many_points_is_refused)
  gum_pt_python_test(UnsharedPoints TestUnsharedPoints
    sorted_as_the_merged_twin rendered_as_the_merged_twin ray_cast_as_the_merged_twin
    discontinuous_field_keeps_both_sides gpu_points_merged_on_upload)
  # progress events of a first frame (issue 15 item 4), both unstructured mappers
  gum_pt_python_test(MapperProgress TestMapperProgress
    projected_tetrahedra ray_caster prepare_projected_tetrahedra prepare_ray_caster
    check_rejects_wrong_progress)
  gum_pt_python_test(MapperProgress TestMapperProgressBadInput
    camera_error_projected_tetrahedra camera_error_ray_caster)
  # the PT mapper's memory accounting at 1 M tets against VmRSS / VmHWM (issue 15 item 2)
  gum_pt_python_test(MapperMemory TestMapperMemory reported_bytes_per_tet)
  gum_pt_python_test(PreIntegratedPTTables TestTableAxes
    thesis_pt_narrow_tent fast_2d_narrow_tent exact_has_no_table_estimate)
  gum_pt_python_test(PreIntegratedPTImage TestPreIntegratedPTImage
    two_rings two_rings_perspective isosurfaces iso_mixed three_tet_cycle trefoil)
  # EXACT on narrow transfer-function features against the reference (issue 13)
  gum_pt_python_test(PreIntegratedPTNarrow TestNarrow
    tent_1_200 tent_1_1000 tent_1_10000 non_convex unshared_points thick_cells three_tet_cycle
    bounds_reject_wrong_images isovalues_split_exactly transmittance_peak_0_999
    transmittance_peak_1)
  gum_pt_python_test(PreIntegratedPTNarrow TestNarrowBadInput
    nan_control_point unit_distance_zero_or_negative zero_width_scalar_range
    thousands_of_control_points added_points_in_statistics)
endif ()

# gum's tetrahedral ray caster (gumTetrahedralRayCastMapper): accuracy against the reference
# renderer, counters, caching and bad input
if (VTK_WRAP_PYTHON)
  gum_pt_python_test(TetrahedralRayCast TestTetrahedralRayCast
    factory_gives_opengl_mapper convex heat_sink_reentry trefoil_reentry convexified
    three_tet_cycle rays_through_vertices_and_edges slivers narrow_transfer_functions narrow_heat_sink
    narrow_bounds_reject_wrong_images bounds_reject_wrong_images
    counters_and_limits empty_space_skipping_changes_no_pixel camera_inside_the_mesh
    opaque_geometry caches both_opacity_mappings isosurfaces smooth_isosurfaces isosurfaces_only_table_and_split
    orthographic_camera_inside_the_mesh progressive_refinement jump_over_transparent_cells
    perspective_far_near_1e7 shade_warning_once_per_property_change)
  gum_pt_python_test(TetrahedralRayCast TestTetrahedralRayCastBadInput
    good_input_is_silent no_scalars non_tetrahedral_cells nan_scalars flat_cell empty_mesh
    too_large_for_the_gpu nan_control_point unit_distance_zero_or_negative zero_width_scalar_range
    thousands_of_control_points)
endif ()

# gum's pre-integrated volume mapper for image data (gumPreIntegratedVolumeMapper): accuracy
# against the exact references, skipping, caching, opaque geometry, sample distance, bad input
if (VTK_WRAP_PYTHON)
  gum_pt_python_test(PreIntegratedVolume TestPreIntegratedVolume
    factory_gives_opengl_mapper linear_field_narrow_200_parallel
    linear_field_narrow_1000_perspective fast_2d_table empty_space_skipping_changes_no_pixel
    caches opaque_geometry opacity_mappings camera_inside_the_box sample_distance scalar_types
    trilinear_smooth_ramp narrow_blobs_200_parallel narrow_blobs_200_perspective
    narrow_blobs_1000_parallel narrow_blobs_1000_perspective narrow_frog_200_parallel
    narrow_frog_200_perspective narrow_frog_1000_parallel narrow_frog_1000_perspective
    isosurfaces_mixed isosurfaces_only isosurfaces_frog_perspective
    hybrid_narrow_tents hybrid_skipping_changes_no_pixel)
  # shaded isosurfaces (thesis §5.1) against the reference's exact gradients and lights
  gum_pt_python_test(PreIntegratedVolumeShading TestPreIntegratedVolumeShading
    headlight_parallel_blobs headlight_parallel_frog scene_lights_perspective frog_perspective fast_2d_shades_as_exact
    shade_off_is_flat too_many_lights shade_warning_once_per_property_change)
  gum_pt_python_test(PreIntegratedVolumeBadInput TestPreIntegratedVolumeBadInput
    good_input_is_silent no_scalars cell_scalars nan_voxels empty_image one_voxel_thick
    texture_larger_than_the_gpu_allows bad_isovalues)
  gum_pt_python_test(PreIntegratedVolume TestNativeTextures uint8_and_uint16_within_bounds)
  # TextureMode ADAPTIVE (thesis §5.3): within the image bound derived from the data bound
  gum_pt_python_test(AdaptiveVolumeMapper TestAdaptiveVolume
    half_empty_within_bound frog_within_bound bound_zero_is_full
    rebuilt_only_when_data_or_bound_change skipping_uses_the_adaptive_blocks empty_range
    volume_too_large_for_full full_falls_back_to_adaptive full_falls_back_after_out_of_memory
    native_texels)
  gum_pt_python_test(AdaptiveVolumeMapper TestAdaptiveVolumeBadInput
    good_input_is_silent negative_bound nan_bound nan_voxels bad_block_size bad_empty_range
    nothing_fits)
endif ()

# the scene's depth is copied only for opaque geometry that draws something (an empty actor
# does not, ParaView keeps one in every view)
if (VTK_WRAP_PYTHON)
  gum_pt_python_test(SceneDepth TestSceneDepth empty_actor_needs_no_depth)
endif ()

# the adaptive-texture lookup (thesis §5.3) compiles; its arithmetic is tested on the CPU mirror
gum_add_python_test(NAME RenderingVolumeOpenGL2.AdaptiveTextureLookupGLSL
  SCRIPT Python/TestAdaptiveTextureLookupGLSL.py TIMEOUT 60)
