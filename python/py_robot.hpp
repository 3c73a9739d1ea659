// The Python Robot's C++ side: a shared robot, so that what it hands out (arrays, IK results) may
// outlive the Python object.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "robot.hpp"
#include "urdf_file.hpp"

namespace kinelab::python {

struct PyRobot {
  std::shared_ptr<const Robot> robot;
};

/// How a URDF is read for tip= (its chain's last link); ValueError for a tip given with what is not a URDF.
UrdfOptions urdfOptionsFor(const std::string& name_or_path, const std::optional<std::string>& tip);

/// Robot.from_dh (from_dh.cpp): rows (n, 4) [a, alpha, d, theta]; throws ValueError or TypeError
/// naming what is wrong, and the library's std::invalid_argument for a table it refuses.
PyRobot robotFromDh(const pybind11::handle& rows, const std::string& convention,
                    const std::optional<std::vector<std::string>>& joint_types, const pybind11::handle& limits,
                    const std::string& name);

}  // namespace kinelab::python
