if (VTK_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()
