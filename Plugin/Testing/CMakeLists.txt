# pvpython / pvbatch load the plugin, list its proxies and run every filter.
find_program(GUM_PVBATCH NAMES pvbatch HINTS "${ParaView_PREFIX_PATH}/bin")
find_program(GUM_PVPYTHON NAMES pvpython HINTS "${ParaView_PREFIX_PATH}/bin")
foreach (exe IN ITEMS pvbatch pvpython)
  string(TOUPPER "${exe}" _var)
  if (NOT GUM_${_var})
    continue ()
  endif ()
  add_test(NAME Plugin.${exe}
    COMMAND "${GUM_${_var}}" --force-offscreen-rendering
            "${CMAKE_CURRENT_SOURCE_DIR}/TestPlugin.py" "$<TARGET_FILE:gumPlugin>")
  set_tests_properties(Plugin.${exe} PROPERTIES
    LABELS "gum;ParaView"
    PASS_REGULAR_EXPRESSION "(\n|^)OK"
    FAIL_REGULAR_EXPRESSION "(\n|^)ERROR|(\n|^)FAIL|Segmentation fault|Traceback"
    TIMEOUT 300)
endforeach ()

# uniform grids: gum Image Source, gum Critical Points, gum Topology-Guided Downsampling
if (GUM_PVBATCH)
  add_test(NAME Plugin.Image.pvbatch
    COMMAND "${GUM_PVBATCH}" --force-offscreen-rendering
            "${CMAKE_CURRENT_SOURCE_DIR}/TestImagePlugin.py" "$<TARGET_FILE:gumPlugin>")
  set_tests_properties(Plugin.Image.pvbatch PROPERTIES
    LABELS "gum;ParaView"
    PASS_REGULAR_EXPRESSION "(\n|^)OK"
    FAIL_REGULAR_EXPRESSION "(\n|^)ERROR|(\n|^)FAIL|Segmentation fault|Traceback"
    TIMEOUT 300)
endif ()

# client/server: pvpython drives a pvserver that loads the plugin (private network namespace)
find_program(GUM_PVSERVER NAMES pvserver HINTS "${ParaView_PREFIX_PATH}/bin")
if (GUM_PVPYTHON AND GUM_PVSERVER)
  add_test(NAME Plugin.ClientServer
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_client_server.sh"
            "${GUM_PVPYTHON}" "${GUM_PVSERVER}" "$<TARGET_FILE:gumPlugin>")
  set_tests_properties(Plugin.ClientServer PROPERTIES
    LABELS "gum;ParaView"
    PASS_REGULAR_EXPRESSION "(\n|^)OK"
    FAIL_REGULAR_EXPRESSION "(\n|^)ERROR|(\n|^)FAIL|Segmentation fault|Traceback"
    SKIP_RETURN_CODE 125
    TIMEOUT 180)
endif ()

# "gum Volume": gum's mapper as a representation of unstructured grids, in pvbatch and in
# client/server (pvpython + pvserver in a private network namespace); the test also computes
# gum's reference image, so it needs the gum Python package.
if (TARGET gum::RenderingVolumeOpenGL2)
  set(_gum_volume_test "${CMAKE_CURRENT_SOURCE_DIR}/TestVolumeRepresentation.py")
  set(_gum_volume_out "${CMAKE_BINARY_DIR}/Testing/Temporary")
  if (GUM_PVBATCH)
    add_test(NAME Plugin.VolumeRepresentation.pvbatch
      COMMAND "${GUM_PVBATCH}" --force-offscreen-rendering "${_gum_volume_test}"
              "$<TARGET_FILE:gumPlugin>" "${_gum_volume_out}")
    set_tests_properties(Plugin.VolumeRepresentation.pvbatch PROPERTIES
      ENVIRONMENT "PYTHONPATH=${GUM_PYTHONPATH}")
  endif ()
  if (GUM_PVPYTHON AND GUM_PVSERVER)
    add_test(NAME Plugin.VolumeRepresentation.ClientServer
      COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_netns.sh"
              "${GUM_PVPYTHON}" --force-offscreen-rendering "${_gum_volume_test}"
              "$<TARGET_FILE:gumPlugin>" "${_gum_volume_out}"
              --pvserver "${GUM_PVSERVER}" --port 11113)
    set_tests_properties(Plugin.VolumeRepresentation.ClientServer PROPERTIES
      ENVIRONMENT "PYTHONPATH=${GUM_PYTHONPATH}"
      SKIP_RETURN_CODE 125
      RESOURCE_LOCK gum_pvserver)
  endif ()
  # the same checks inside the ParaView GUI (the Qt client; needs an X display, as every
  # rendering test here: the README's test command runs ctest under Xvfb)
  find_program(GUM_PARAVIEW NAMES paraview HINTS "${ParaView_PREFIX_PATH}/bin")
  if (GUM_PARAVIEW)
    add_test(NAME Plugin.VolumeRepresentation.GUI
      COMMAND "${GUM_PARAVIEW}" --dr
              "--script=${CMAKE_CURRENT_SOURCE_DIR}/RunInParaViewGUI.py" --exit)
    set(_gum_gui_env "PYTHONPATH=${GUM_PYTHONPATH}"
      "GUM_TEST_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}"
      "GUM_TEST_PLUGIN=$<TARGET_FILE:gumPlugin>" "GUM_TEST_OUTDIR=${_gum_volume_out}")
    set_tests_properties(Plugin.VolumeRepresentation.GUI PROPERTIES
      ENVIRONMENT "${_gum_gui_env}")
  endif ()
  foreach (_t IN ITEMS pvbatch ClientServer GUI)
    if (TEST Plugin.VolumeRepresentation.${_t})
      set_tests_properties(Plugin.VolumeRepresentation.${_t} PROPERTIES
        LABELS "gum;ParaView"
        PASS_REGULAR_EXPRESSION "(\n|^)OK"
        FAIL_REGULAR_EXPRESSION "(\n|^)ERROR|(\n|^)FAIL|Segmentation fault|Traceback|ERR\\|"
        TIMEOUT 180)
    endif ()
  endforeach ()
endif ()
