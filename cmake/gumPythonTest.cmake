# gum_add_python_test: the one way a Python test is registered (plain python3, pvbatch,
# pvpython, the ParaView GUI or a wrapper script), with one environment and one failure rule.
#
#   gum_add_python_test(NAME <test> [SCRIPT <file.py>] [ARGS <arg>...]
#     [RUNNER <program> [<arg>...]]   default: the Python the gum package is built for
#     [LABELS <label>...]             default: gum;Python
#     [ENVIRONMENT <VAR=value>...]    added to the common environment below
#     [TIMEOUT <seconds>]             default: 300
#     [RESOURCE_LOCK <lock>...]
#     [REQUIRE_OK]                    pass only when the output has a line "OK" (scripts that are
#                                     not unittest programs, and runners whose exit code does not
#                                     follow the script's: pvbatch, pvpython, paraview)
#     [EXPECTS_VTK_ERRORS])           the test provokes VTK errors itself and checks them through
#                                     observers, so VTK's own error lines do not fail it
#
# The command is RUNNER... SCRIPT ARGS... Every test gets
#   PYTHONPATH     the gum package (GUM_PYTHONPATH) and VTK's / ParaView's Python modules
#                  (GUM_VTK_PYTHONPATH, from VTK's CMake package)
#   GUM_SOURCE_DIR, GUM_TEST_OUTPUT (Testing/Temporary of the build tree)
# and fails on a line starting with ERROR or FAIL (unittest's and the scripts' reports), a VTK
# error line ("ERR|", unless EXPECTS_VTK_ERRORS), a Python traceback (an exception inside a VTK
# observer does not change the exit code) or a crash; exit code 125 means skipped.
set(GUM_TEST_FAIL_REGEX "(\n|^)ERROR|(\n|^)FAIL|ERR\\||Traceback|Segmentation fault")
set(GUM_TEST_FAIL_REGEX_EXPECTED_ERRORS "(\n|^)FAIL|Traceback|Segmentation fault")

function (gum_add_python_test)
  cmake_parse_arguments(PARSE_ARGV 0 arg "REQUIRE_OK;EXPECTS_VTK_ERRORS" "NAME;SCRIPT;TIMEOUT"
    "ARGS;RUNNER;LABELS;ENVIRONMENT;RESOURCE_LOCK")
  if (NOT arg_NAME)
    message(FATAL_ERROR "gum_add_python_test: NAME is required")
  endif ()
  if (arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "gum_add_python_test(${arg_NAME}): unknown arguments "
      "${arg_UNPARSED_ARGUMENTS}")
  endif ()
  if (NOT arg_RUNNER)
    set(arg_RUNNER "${Python3_EXECUTABLE}")
  endif ()
  if (NOT arg_LABELS)
    set(arg_LABELS gum Python)
  endif ()
  if (NOT arg_TIMEOUT)
    set(arg_TIMEOUT 300)
  endif ()
  set(command ${arg_RUNNER})
  if (arg_SCRIPT)
    get_filename_component(script "${arg_SCRIPT}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND command "${script}")
  endif ()
  add_test(NAME "${arg_NAME}" COMMAND ${command} ${arg_ARGS})

  set(environment
    "PYTHONPATH=${GUM_PYTHONPATH}:${GUM_VTK_PYTHONPATH}"
    "GUM_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
    "GUM_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary"
    ${arg_ENVIRONMENT})
  if (arg_EXPECTS_VTK_ERRORS)
    set(fail "${GUM_TEST_FAIL_REGEX_EXPECTED_ERRORS}")
  else ()
    set(fail "${GUM_TEST_FAIL_REGEX}")
  endif ()
  set_tests_properties("${arg_NAME}" PROPERTIES
    LABELS "${arg_LABELS}"
    ENVIRONMENT "${environment}"
    FAIL_REGULAR_EXPRESSION "${fail}"
    SKIP_RETURN_CODE 125
    TIMEOUT "${arg_TIMEOUT}")
  if (arg_REQUIRE_OK)
    set_tests_properties("${arg_NAME}" PROPERTIES PASS_REGULAR_EXPRESSION "(\n|^)OK")
  endif ()
  if (arg_RESOURCE_LOCK)
    set_tests_properties("${arg_NAME}" PROPERTIES RESOURCE_LOCK "${arg_RESOURCE_LOCK}")
  endif ()
endfunction ()

# ParaView's programs the plugin tests run under (each test is skipped when its program is
# missing)
if (GUM_BUILD_PLUGIN)
  find_program(GUM_PVBATCH NAMES pvbatch HINTS "${ParaView_PREFIX_PATH}/bin")
  find_program(GUM_PVPYTHON NAMES pvpython HINTS "${ParaView_PREFIX_PATH}/bin")
  find_program(GUM_PVSERVER NAMES pvserver HINTS "${ParaView_PREFIX_PATH}/bin")
  find_program(GUM_PARAVIEW NAMES paraview HINTS "${ParaView_PREFIX_PATH}/bin")
endif ()
