# The plugin under ParaView's own programs. Every test prints "OK" at its end (REQUIRE_OK).
set(_gum_plugin "$<TARGET_FILE:gumPlugin>")

# pvpython / pvbatch load the plugin, list its proxies and run every filter.
foreach (exe IN ITEMS pvbatch pvpython)
  string(TOUPPER "${exe}" _var)
  if (GUM_${_var})
    gum_add_python_test(NAME Plugin.${exe}
      RUNNER "${GUM_${_var}}" --force-offscreen-rendering
      SCRIPT TestPlugin.py ARGS "${_gum_plugin}"
      LABELS gum ParaView REQUIRE_OK)
  endif ()
endforeach ()

# uniform grids: gum Image Source, gum Critical Points, gum Topology-Guided Downsampling
if (GUM_PVBATCH)
  gum_add_python_test(NAME Plugin.Image.pvbatch
    RUNNER "${GUM_PVBATCH}" --force-offscreen-rendering
    SCRIPT TestImagePlugin.py ARGS "${_gum_plugin}"
    LABELS gum ParaView REQUIRE_OK)
endif ()

# client/server: pvpython drives a pvserver that loads the plugin (private network namespace;
# run_client_server.sh runs TestClientServer.py, or skips where namespaces are not available)
if (GUM_PVPYTHON AND GUM_PVSERVER)
  gum_add_python_test(NAME Plugin.ClientServer
    RUNNER "${CMAKE_CURRENT_SOURCE_DIR}/run_client_server.sh"
    ARGS "${GUM_PVPYTHON}" "${GUM_PVSERVER}" "${_gum_plugin}"
    LABELS gum ParaView REQUIRE_OK TIMEOUT 180)
endif ()

# "gum Volume": gum's mapper as a representation of unstructured grids, in pvbatch and in
# client/server (pvpython + pvserver in a private network namespace); the test also computes
# gum's reference image, so it needs the gum Python package.
if (TARGET gum::RenderingVolumeOpenGL2)
  set(_gum_volume_out "${CMAKE_BINARY_DIR}/Testing/Temporary")
  if (GUM_PVBATCH)
    gum_add_python_test(NAME Plugin.VolumeRepresentation.pvbatch
      RUNNER "${GUM_PVBATCH}" --force-offscreen-rendering
      SCRIPT TestVolumeRepresentation.py ARGS "${_gum_plugin}" "${_gum_volume_out}"
      LABELS gum ParaView REQUIRE_OK TIMEOUT 180)
    # "gum Volume" of image data: gum's pre-integrated volume mapper
    gum_add_python_test(NAME Plugin.ImageVolumeRepresentation.pvbatch
      RUNNER "${GUM_PVBATCH}" --force-offscreen-rendering
      SCRIPT TestImageVolumeRepresentation.py ARGS "${_gum_plugin}" "${_gum_volume_out}"
      LABELS gum ParaView REQUIRE_OK TIMEOUT 180)
  endif ()
  # issue 14: switching the representation's mapper back and forth, then deleting the view
  # before the representation (the pre-integrated mapper kept a raw pointer to the window)
  if (GUM_PVBATCH)
    gum_add_python_test(NAME Plugin.VolumeRepresentation.SwitchMappers
      RUNNER "${GUM_PVBATCH}" --force-offscreen-rendering
      SCRIPT TestSwitchMappers.py ARGS "${_gum_plugin}"
      LABELS gum ParaView REQUIRE_OK TIMEOUT 180)
  endif ()
  # issue 15 item 4: the first frame's preparation as the representation's progress in its
  # RequestData, none during a render
  if (GUM_PVBATCH)
    gum_add_python_test(NAME Plugin.VolumeRepresentation.Progress
      RUNNER "${GUM_PVBATCH}" --force-offscreen-rendering
      SCRIPT TestVolumeProgress.py ARGS "${_gum_plugin}"
      LABELS gum ParaView REQUIRE_OK TIMEOUT 120)
  endif ()
  if (GUM_PVPYTHON AND GUM_PVSERVER)
    gum_add_python_test(NAME Plugin.VolumeRepresentation.ClientServer
      RUNNER "${CMAKE_CURRENT_SOURCE_DIR}/run_netns.sh" "${GUM_PVPYTHON}"
             --force-offscreen-rendering
      SCRIPT TestVolumeRepresentation.py
      ARGS "${_gum_plugin}" "${_gum_volume_out}" --pvserver "${GUM_PVSERVER}" --port 11113
      LABELS gum ParaView REQUIRE_OK TIMEOUT 180 RESOURCE_LOCK gum_pvserver)
  endif ()
  # two MPI ranks of pvbatch against the serial image (run_mpi.sh; skipped without mpirun)
  if (GUM_PVBATCH)
    gum_add_python_test(NAME Plugin.VolumeRepresentation.MPI
      RUNNER "${CMAKE_CURRENT_SOURCE_DIR}/run_mpi.sh" "${GUM_PVBATCH}"
      ARGS "${_gum_plugin}" "${_gum_volume_out}"
      LABELS gum ParaView REQUIRE_OK TIMEOUT 180)
    # it leaves the serial image that the client/server run below compares with
    set_tests_properties(Plugin.VolumeRepresentation.MPI PROPERTIES
      FIXTURES_SETUP gum_mpi_serial)
  endif ()
  # client/server: pvpython against mpirun -np 2 pvserver, the same scene and criterion
  if (GUM_PVBATCH AND GUM_PVPYTHON AND GUM_PVSERVER)
    gum_add_python_test(NAME Plugin.VolumeRepresentation.ClientServerMPI
      RUNNER "${CMAKE_CURRENT_SOURCE_DIR}/run_netns.sh" "${CMAKE_CURRENT_SOURCE_DIR}/run_mpi.sh"
             "${GUM_PVBATCH}"
      ARGS "${_gum_plugin}" "${_gum_volume_out}"
           --client-server "${GUM_PVPYTHON}" "${GUM_PVSERVER}" 11114
      LABELS gum ParaView REQUIRE_OK TIMEOUT 180 RESOURCE_LOCK gum_pvserver)
    set_tests_properties(Plugin.VolumeRepresentation.ClientServerMPI PROPERTIES
      FIXTURES_REQUIRED gum_mpi_serial)
  endif ()
  # the same checks inside the ParaView GUI (the Qt client; needs an X display, as every
  # rendering test here: the README's test command runs ctest under Xvfb)
  if (GUM_PARAVIEW)
    gum_add_python_test(NAME Plugin.VolumeRepresentation.GUI
      RUNNER "${GUM_PARAVIEW}" --dr
      ARGS "--script=${CMAKE_CURRENT_SOURCE_DIR}/RunInParaViewGUI.py" --exit
      ENVIRONMENT "GUM_TEST_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}"
                  "GUM_TEST_PLUGIN=${_gum_plugin}" "GUM_TEST_OUTDIR=${_gum_volume_out}"
      LABELS gum ParaView REQUIRE_OK TIMEOUT 180)
    # the first frame's progress in the GUI: the progress bar follows it during Update, nothing
    # in the render (issue 15 item 4; b99a745's render-time progress broke the GUI's GL state)
    gum_add_python_test(NAME Plugin.VolumeRepresentation.ProgressGUI
      RUNNER "${GUM_PARAVIEW}" --dr
      ARGS "--script=${CMAKE_CURRENT_SOURCE_DIR}/RunInParaViewGUI.py" --exit
      ENVIRONMENT "GUM_TEST_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}"
                  "GUM_TEST_PLUGIN=${_gum_plugin}" "GUM_TEST_SCRIPT=TestVolumeProgress.py"
      LABELS gum ParaView REQUIRE_OK TIMEOUT 180)
  endif ()
  if (GUM_PVBATCH)
    # gumOpacityMapping against ParaView's own Volume representation; no warning on a
    # ParaView-like render
    gum_add_python_test(NAME Plugin.VolumeRepresentation.OpacityConvention
      RUNNER "${GUM_PVBATCH}" --force-offscreen-rendering
      SCRIPT TestOpacityConvention.py ARGS "${_gum_plugin}" "${_gum_volume_out}"
      LABELS gum ParaView REQUIRE_OK TIMEOUT 180)
    # the representation's mapper choice "gum ray cast" (gumTetrahedralRayCastMapper)
    gum_add_python_test(NAME Plugin.VolumeRepresentation.RayCast
      RUNNER "${GUM_PVBATCH}" --force-offscreen-rendering
      SCRIPT TestRayCastRepresentation.py ARGS "${_gum_plugin}" "${_gum_volume_out}"
      LABELS gum ParaView REQUIRE_OK TIMEOUT 180)
  endif ()
endif ()
