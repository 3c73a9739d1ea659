// The `kinelab._kinelab` extension: each part registers its classes and functions.
#include <pybind11/pybind11.h>

#include "bindings.hpp"

PYBIND11_MODULE(_kinelab, module) {
  module.doc() =
      "Kinelab's kinematics library: robots, FK, Jacobians, IK and workspaces; scenes run, rendered and plotted (SI "
      "units: m, rad).";
  kinelab::python::bindErrors(module);
  kinelab::python::bindIk(module);
  kinelab::python::bindRobot(module);
  kinelab::python::bindDerive(module);
  kinelab::python::bindStills(module);
  kinelab::python::bindClikRun(module);
  kinelab::python::bindScene(module);
}
