// kinelab.Robot: a preset, robot file or URDF (or a D-H table from an array), and what the library
// computes of it. Arrays in are read where they lie; the batch calls release the interpreter's lock.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <sstream>

#include "array_views.hpp"
#include "batch_kinematics.hpp"
#include "bindings.hpp"
#include "errors.hpp"
#include "ik_binding.hpp"
#include "py_robot.hpp"
#include "robot_library.hpp"
#include "text_report.hpp"
#include "urdf_file.hpp"
#include "workspace.hpp"

namespace py = pybind11;

namespace kinelab::python {

UrdfOptions urdfOptionsFor(const std::string& name_or_path, const std::optional<std::string>& tip) {
  if (tip && !isUrdfPath(name_or_path))
    throw py::value_error("tip= picks a URDF's chain; " + name_or_path + " is not a URDF file");
  return UrdfOptions{tip.value_or(""), {}};
}

namespace {

PyRobot load(const std::string& name_or_path, const std::optional<std::string>& tip) {
  requireFileIfPath(name_or_path, "robot");
  return {std::make_shared<const Robot>(loadRobot(name_or_path, urdfOptionsFor(name_or_path, tip)))};
}

/// fk or jacobian of one configuration or a batch: `rows` x `columns` per configuration.
template <typename Batch>
py::array_t<double> perConfiguration(const PyRobot& self, const py::handle& q, py::ssize_t rows, py::ssize_t columns,
                                     unsigned threads, const Batch& batch) {
  const Robot& robot = *self.robot;
  const Configurations c = configurations(q, robot.dof(), robot.name());
  py::array_t<double> out =
      c.batch ? newArray({static_cast<py::ssize_t>(c.count), rows, columns}) : newArray({rows, columns});
  double* data = out.mutable_data();
  if (c.batch) {
    py::gil_scoped_release unlocked;  // other Python threads run while the cores work
    batch(robot, c.data, c.count, data, threads);
  } else {
    batch(robot, c.data, 1, data, 1);
  }
  return out;
}

py::array_t<double> limits(const Robot& robot) {
  py::array_t<double> out({static_cast<py::ssize_t>(robot.dof()), py::ssize_t{2}});
  auto view = out.mutable_unchecked<2>();
  for (int i = 0; i < robot.dof(); ++i) {
    view(i, 0) = robot.joints()[i].lower;
    view(i, 1) = robot.joints()[i].upper;
  }
  return out;
}

py::array_t<float> workspace(const Robot& robot, long n, std::uint64_t seed, unsigned threads) {
  WorkspaceOptions options;
  options.samples = n;
  options.seed = seed;
  options.threads = threads;
  WorkspaceCloud cloud;
  {
    py::gil_scoped_release unlocked;
    cloud = sampleWorkspace(robot, options);
  }
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "the points lie as N x 3 floats");
  const auto count = static_cast<py::ssize_t>(cloud.points.size());
  return arrayOwning<float>(std::move(cloud.points), {count, 3});
}

py::object dhRows(const Robot& robot) {
  if (!robot.dh()) return py::none();
  py::array_t<double> out({static_cast<py::ssize_t>(robot.dof()), py::ssize_t{4}});
  auto view = out.mutable_unchecked<2>();
  for (int i = 0; i < robot.dof(); ++i) {
    const DhRow& row = robot.dh()->rows[static_cast<std::size_t>(i)];
    view(i, 0) = row.a;
    view(i, 1) = row.alpha;
    view(i, 2) = row.d;
    view(i, 3) = row.theta;
  }
  return out;
}

py::array_t<double> matrixArray(const Eigen::Matrix4d& m) {
  py::array_t<double> out({py::ssize_t{4}, py::ssize_t{4}});
  auto view = out.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) view(r, c) = m(r, c);
  return out;
}

/// The robot's D-H table (or its description's kind), one joint a line, for repr().
std::string tableText(const Robot& robot) {
  std::ostringstream out;
  out << "Robot(" << describeRobot(robot) << ")";
  if (!robot.dh()) return out.str();
  out << "\n  " << dhConventionName(robot.dh()->convention) << " D-H (m, rad):\n"
      << "  joint          type          a      alpha          d      theta     limits";
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.joints()[i];
    const DhRow& row = robot.dh()->rows[static_cast<std::size_t>(i)];
    out << "\n  " << j.name << std::string(j.name.size() < 15 ? 15 - j.name.size() : 1, ' ') << jointTypeName(j.type)
        << std::string(j.isRevolute() ? 2 : 1, ' ') << fixed(row.a, 10, 4) << ' ' << fixed(row.alpha, 10, 4) << ' '
        << fixed(row.d, 10, 4) << ' ' << fixed(row.theta, 10, 4) << "   [" << fixed(j.lower, 0, 4) << ", "
        << fixed(j.upper, 0, 4) << "]";
  }
  return out.str();
}

}  // namespace

void bindRobot(py::module_& module) {
  py::class_<PyRobot>(module, "Robot",
                      "A serial robot: a preset's name (kinelab.presets()), a robot file (YAML) or a URDF file.\n\n"
                      "Units are SI throughout: joint values in rad (revolute) or m (prismatic), lengths in m.")
      .def(py::init(&load), py::arg("name_or_path"), py::arg("tip") = py::none(),
           "Loads a preset, a robot file or a URDF (tip: the URDF chain's last link; default its only leaf).\n"
           "Raises FileNotFoundError for a file that is not there, ValueError for one that is wrong (file:line: key: "
           "why).")
      .def_property_readonly("name", [](const PyRobot& r) { return r.robot->name(); })
      .def_property_readonly(
          "source", [](const PyRobot& r) { return r.robot->source(); }, "Where the robot's numbers come from.")
      .def_property_readonly(
          "n", [](const PyRobot& r) { return r.robot->dof(); }, "The number of joints.")
      .def_property_readonly("joint_names", [](const PyRobot& r) { return r.robot->jointNames(); })
      .def_property_readonly("joint_types",
                             [](const PyRobot& r) {
                               std::vector<std::string> types;
                               for (const Joint& j : r.robot->joints()) types.push_back(jointTypeName(j.type));
                               return types;
                             })
      .def_property_readonly(
          "limits", [](const PyRobot& r) { return limits(*r.robot); },
          "(n, 2) array of each joint's [lower, upper], rad or m.")
      .def_property_readonly(
          "dh", [](const PyRobot& r) { return dhRows(*r.robot); },
          "The D-H table, (n, 4): [a (m), alpha (rad), d (m), theta (rad)] per joint (the joint's\n"
          "variable adds to theta, or to d for a prismatic joint); None for a robot described otherwise.")
      .def_property_readonly(
          "dh_convention",
          [](const PyRobot& r) -> py::object {
            if (!r.robot->dh()) return py::none();
            return py::str(dhConventionName(r.robot->dh()->convention));
          },
          "'standard' or 'modified'; None without a D-H table.")
      .def_property_readonly(
          "base", [](const PyRobot& r) { return matrixArray(r.robot->base().matrix()); },
          "Frame 0 in the base frame, (4, 4).")
      .def_property_readonly(
          "tool", [](const PyRobot& r) { return matrixArray(r.robot->tool().matrix()); },
          "The tool frame in the flange's (the last link's) frame, (4, 4).")
      .def(
          "fk",
          [](const PyRobot& r, const py::handle& q, unsigned threads) {
            return perConfiguration(r, q, 4, 4, threads, forwardKinematicsBatch);
          },
          py::arg("q"), py::arg("threads") = 0,
          "The tool's pose in the base frame, base_T_tool(q), as a (4, 4) homogeneous transform (m).\n\n"
          "q: shape (n,), joint values in rad (revolute) and m (prismatic); or shape (N, n) for N configurations,\n"
          "which gives (N, 4, 4), computed with the interpreter's lock released over `threads` threads (0: one per "
          "core).\n"
          "Raises ValueError for a wrong shape or a value that is not finite.")
      .def(
          "jacobian",
          [](const PyRobot& r, const py::handle& q, unsigned threads) {
            return perConfiguration(r, q, 6, r.robot->dof(), threads, geometricJacobianBatch);
          },
          py::arg("q"), py::arg("threads") = 0,
          "The geometric Jacobian in the base frame, (6, n): rows vx, vy, vz (m/s) and wx, wy, wz (rad/s) per unit\n"
          "joint rate (rad/s or m/s). Batch form as fk: (N, n) gives (N, 6, n).")
      .def(
          "ik", [](const PyRobot& r, const py::handle& T) { return solveEveryBranch(*r.robot, rigidTransform(T)); },
          py::arg("T"),
          "Every IK solution for the tool pose T ((4, 4), base frame, m): each closed-form branch (SCARA: the\n"
          "position and the heading about z; a spherical wrist: the whole pose), or for an arm without a closed\n"
          "form the numerical solution, marked .numerical. Empty, with .reason, when there is none.")
      .def(
          "workspace",
          [](const PyRobot& r, long n, std::uint64_t seed, unsigned threads) {
            return workspace(*r.robot, n, seed, threads);
          },
          py::arg("n") = 100000, py::arg("seed") = 1, py::arg("threads") = 0,
          "Tool points of n seeded random configurations within the joint limits: an (n, 3) float32 array (m).")
      .def_static(
          "from_dh", &robotFromDh, py::arg("rows"), py::arg("convention") = "standard",
          py::arg("joint_types") = py::none(), py::arg("limits") = py::none(), py::arg("name") = "from_dh",
          "A robot from a D-H table: rows of shape (n, 4), [a (m), alpha (rad), d (m), theta (rad)] each\n"
          "(the joint's own variable adds to theta or d); convention 'standard' or 'modified'; joint_types\n"
          "'revolute' (default) or 'prismatic' per joint; limits (n, 2), default [-pi, pi] for revolute joints\n"
          "(prismatic joints need theirs).")
      .def("__repr__", [](const PyRobot& r) { return tableText(*r.robot); });
  module.def("presets", &presetNames, "The built-in robots' names.");
}

}  // namespace kinelab::python
