// The module's parts, each in its own file, registered by module.cpp in this order (the types a
// method returns before the class whose method it is).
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
/// Robot._derive: the derivation's three forms, which kinelab.Derivation (derivation.py) reads.
void bindDerive(pybind11::module_& module);
/// Image and Svg: what Scene.render and Scene.plot give.
void bindStills(pybind11::module_& module);
/// ClikRun: a run's summary and its log's columns.
void bindClikRun(pybind11::module_& module);
/// Scene: its run changed, run, rendered and plotted.
void bindScene(pybind11::module_& module);

}  // namespace kinelab::python
