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
