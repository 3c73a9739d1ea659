// Robot.from_dh: a robot from a D-H table given as an array, validated by the library's factory.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <numbers>

#include "array_views.hpp"
#include "py_robot.hpp"

namespace py = pybind11;

namespace kinelab::python {

namespace {

/// An (n, columns) float64 array, named `what` in messages.
py::array_t<double, py::array::c_style> table(const py::handle& value, py::ssize_t columns, py::ssize_t rows,
                                              const char* what) {
  auto array = numbers(value, what);
  if (array.ndim() != 2 || array.shape(1) != columns || (rows >= 0 && array.shape(0) != rows))
    throw py::value_error(std::string(what) + " must have shape (" + (rows >= 0 ? std::to_string(rows) : "n") + ", " +
                          std::to_string(columns) + ")");
  return array;
}

}  // namespace

PyRobot robotFromDh(const py::handle& rows, const std::string& convention,
                    const std::optional<std::vector<std::string>>& joint_types, const py::handle& limits,
                    const std::string& name) {
  const auto dh = table(rows, 4, -1, "rows ([a, alpha, d, theta] per joint)");
  const py::ssize_t n = dh.shape(0);
  const std::optional<DhConvention> parsed = kDhConventionNames.parse(convention);
  if (!parsed) throw py::value_error("convention " + convention + " is not one of: " + kDhConventionNames.list());
  if (joint_types && static_cast<py::ssize_t>(joint_types->size()) != n)
    throw py::value_error("joint_types has " + std::to_string(joint_types->size()) + " entries for " +
                          std::to_string(n) + " rows");
  std::optional<py::array_t<double, py::array::c_style>> bounds;
  if (!limits.is_none()) bounds = table(limits, 2, n, "limits ([lower, upper] per joint)");
  std::vector<Joint> joints;
  DhTable t{*parsed, {}};
  for (py::ssize_t i = 0; i < n; ++i) {
    Joint joint{"q" + std::to_string(i + 1), JointType::Revolute, -std::numbers::pi, std::numbers::pi, false};
    if (joint_types) {
      const std::optional<JointType> type = kJointTypeNames.parse((*joint_types)[static_cast<std::size_t>(i)]);
      if (!type)
        throw py::value_error("joint_types[" + std::to_string(i) + "]: " + (*joint_types)[static_cast<std::size_t>(i)] +
                              " is not one of: " + kJointTypeNames.list());
      joint.type = *type;
    }
    if (bounds) {
      joint.lower = bounds->at(i, 0);
      joint.upper = bounds->at(i, 1);
    } else if (!joint.isRevolute()) {
      throw py::value_error("joint " + joint.name + " is prismatic: give its limits (limits=, in m)");
    }
    joints.push_back(joint);
    t.rows.push_back({dh.at(i, 0), dh.at(i, 1), dh.at(i, 2), dh.at(i, 3)});
  }
  Robot::Info info;
  info.name = name;
  info.source = "Robot.from_dh";
  return {std::make_shared<const Robot>(Robot::fromDh(std::move(info), std::move(joints), std::move(t)))};
}

}  // namespace kinelab::python
