# python: the `kinelab` module for Python and Jupyter, pybind11 bindings of the same library (no
# second implementation): robots, FK and Jacobians one at a time or in batches with the
# interpreter's lock released, IK with every branch, the workspace. Built for Debian's own Python
# (/usr/bin/python3, which sees python3-numpy and the rest), named to CMake by the root list; the
# package lands in ${CMAKE_BINARY_DIR}/python (`./setup.sh python` puts it on the user's path).

pybind11_add_module(kinelab_python MODULE NO_EXTRAS  # no LTO: the libraries it links are not LTO objects
  module.cpp
  array_views.cpp
  errors.cpp
  from_dh.cpp
  ik_binding.cpp
  robot_binding.cpp
  clik_run_binding.cpp
  derive_binding.cpp
  scene_binding.cpp
  still_binding.cpp
)
target_link_libraries(kinelab_python PRIVATE kinelab_cli_core kinelab_app_still kinelab_warnings)  # cli_core: its text reports (repr), the derivation's writers; still: frames and plots
set(KINELAB_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/kinelab)
set_target_properties(kinelab_python PROPERTIES OUTPUT_NAME _kinelab LIBRARY_OUTPUT_DIRECTORY ${KINELAB_PYTHON_PACKAGE})
# The package's Python files and type stubs beside the compiled part, copied when they change.
set(copied "")
foreach(file __init__.py __init__.pyi derivation.py py.typed)
  add_custom_command(OUTPUT ${KINELAB_PYTHON_PACKAGE}/${file} DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kinelab/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/kinelab/${file} ${KINELAB_PYTHON_PACKAGE}/${file})
  list(APPEND copied ${KINELAB_PYTHON_PACKAGE}/${file})
endforeach()
add_custom_target(kinelab_python_files DEPENDS ${copied})
add_dependencies(kinelab_python kinelab_python_files)
