# Tests of gum's pre-integrated projected tetrahedra: C++ accuracy against the reference
# renderer (float images), Python features, bad input and image regression with baselines.
set(gum_pt_env
  "PYTHONPATH=${GUM_PYTHONPATH}:/usr/lib/python3/dist-packages"
  "GUM_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  "GUM_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary")

add_executable(gumTestPreIntegratedPTAccuracy Cxx/TestPreIntegratedPTAccuracy.cxx)
target_link_libraries(gumTestPreIntegratedPTAccuracy PRIVATE
  gum::RenderingVolumeOpenGL2 gum::RenderingVolume gum::FiltersSources gum::FiltersTetrahedra
  gumCore VTK::RenderingOpenGL2 VTK::RenderingCore VTK::CommonDataModel)
vtk_module_autoinit(TARGETS gumTestPreIntegratedPTAccuracy
  MODULES VTK::RenderingOpenGL2 gum::RenderingVolumeOpenGL2)
foreach (part IN ITEMS sphere meshes modes)
  add_test(NAME RenderingVolumeOpenGL2.Accuracy.${part}
    COMMAND gumTestPreIntegratedPTAccuracy ${part})
  set_tests_properties(RenderingVolumeOpenGL2.Accuracy.${part} PROPERTIES
    LABELS "gum"
    FAIL_REGULAR_EXPRESSION "ERR\\||Segmentation fault"
    TIMEOUT 120)
endforeach ()

if (VTK_WRAP_PYTHON)
  foreach (test IN ITEMS PreIntegratedPT PreIntegratedPTBadInput PreIntegratedPTImage)
    add_test(NAME RenderingVolumeOpenGL2.${test}
      COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/Test${test}.py")
    set_tests_properties(RenderingVolumeOpenGL2.${test} PROPERTIES
      LABELS "gum;Python"
      ENVIRONMENT "${gum_pt_env}"
      SKIP_RETURN_CODE 125
      TIMEOUT 120)
    if (NOT test STREQUAL "PreIntegratedPTBadInput")
      set_tests_properties(RenderingVolumeOpenGL2.${test} PROPERTIES
        FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: |ERR\\||Segmentation fault")
    endif ()
  endforeach ()
endif ()
