// The module's parts, each in its own file, registered by module.cpp in this order (the IK
// result types before the Robot methods that return them).
#pragma once

#include <pybind11/pybind11.h>

namespace kinelab::python {

/// Kinelab's exceptions as Python's: FileError and std::invalid_argument as ValueError (the
/// message kept, with file:line where there is one), a missing file as FileNotFoundError.
void bindErrors(pybind11::module_& module);
/// IkSolution and IkResult.
void bindIk(pybind11::module_& module);
/// Robot: presets, robot files and URDF; fk, jacobian (single and batch), ik, workspace, from_dh.
void bindRobot(pybind11::module_& module);

}  // namespace kinelab::python
