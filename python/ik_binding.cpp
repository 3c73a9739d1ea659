// IkSolution and IkResult, and the dispatch between the closed forms and the numerical solver.
#include "ik_binding.hpp"

#include <pybind11/stl.h>

#include "array_views.hpp"
#include "bindings.hpp"
#include "forward_kinematics.hpp"
#include "ik_branches.hpp"
#include "numerical_ik.hpp"
#include "orientation.hpp"
#include "scara_ik.hpp"

namespace py = pybind11;

namespace kinelab::python {
namespace {

/// Whether the branch's tool pose is the target's, to 1 micrometre and 1 microradian.
bool reaches(const Robot& robot, const Eigen::VectorXd& q, const Eigen::Isometry3d& target) {
  const Eigen::Matrix<double, 6, 1> error = poseError(target, forwardKinematics(robot, q));
  return error.head<3>().norm() < 1e-6 && error.tail<3>().norm() < 1e-6;
}

/// A SCARA's tool turns about the base z axis only: a target tilted from its reachable rotations
/// has no solution, though the closed form (position and heading) gives branches.
bool tiltedForScara(const Robot& robot, const Eigen::Isometry3d& target) {
  if (!ScaraGeometry::fromRobot(robot)) return false;
  const Eigen::Matrix3d home = forwardKinematics(robot, Eigen::VectorXd::Zero(robot.dof())).linear();
  const Eigen::Matrix3d turn = target.linear() * home.transpose();  // about z, for a reachable target
  return (turn.col(2) - Eigen::Vector3d::UnitZ()).norm() > 1e-6;
}

IkResultView closedForm(const Robot& robot, const IkBranches& ik, const Eigen::Isometry3d& target) {
  if (tiltedForScara(robot, target))
    return {{},
            ikStatusName(IkStatus::OutOfReach),
            "the target tilts the tool: " + robot.name() + "'s tool turns about the base z axis only",
            ""};
  IkResultView result{{}, ikStatusName(ik.status), ik.reason, ik.singularity};
  for (const IkBranch& b : ik.branches)
    if (reaches(robot, b.q, target))  // a branch that misses the pose is no solution (none should)
      result.solutions.push_back({vectorArray(b.q), b.within_limits, b.name, false});
  if (result.solutions.empty() && !ik.branches.empty())
    return {{}, ikStatusName(IkStatus::OutOfReach), "no closed-form branch reaches the target's whole pose", ""};
  return result;
}

IkResultView numerical(const Robot& robot, const Eigen::Isometry3d& target) {
  const NumericalIkResult ik = solveIkNumerical(robot, target);
  IkResultView result{{}, ikStatusName(ik.status), ik.reason, ""};
  if (ik.status == IkStatus::Solved) result.solutions.push_back({vectorArray(ik.q), true, "numerical", true});
  return result;
}

}  // namespace

IkResultView solveEveryBranch(const Robot& robot, const Eigen::Isometry3d& target) {
  const EulerAngles rpy = rpyFromRotation(target.linear());
  const JogTarget jog{target.translation(), toolHeading(target.linear()),
                      Eigen::Vector3d(rpy.first, rpy.second, rpy.third)};
  if (const std::optional<IkBranches> ik = closedFormBranches(robot, jog)) return closedForm(robot, *ik, target);
  return numerical(robot, target);
}

void bindIk(py::module_& module) {
  py::class_<IkSolutionView>(module, "IkSolution", "One IK solution.")
      .def_readonly("q", &IkSolutionView::q, "The joint values (rad for revolute joints, m for prismatic).")
      .def_readonly("within_limits", &IkSolutionView::within_limits, "Whether q keeps every joint limit.")
      .def_readonly("branch", &IkSolutionView::branch,
                    "The branch's name, e.g. 'q2 < 0 elbow'; 'numerical' for the numerical solver's.")
      .def_readonly("numerical", &IkSolutionView::numerical,
                    "True when the arm has no closed form and the numerical solver found q.")
      .def("__repr__", [](const IkSolutionView& s) {
        return "IkSolution(branch=" + std::string(py::repr(py::str(s.branch))) +
               ", within_limits=" + (s.within_limits ? "True" : "False") + ", q=" + std::string(py::repr(s.q)) + ")";
      });
  py::class_<IkResultView>(module, "IkResult",
                           "Every IK solution for a target, those within the joint limits first; empty when there is "
                           "none, with .reason saying why (nothing is raised).")
      .def_readonly("solutions", &IkResultView::solutions)
      .def_readonly("status", &IkResultView::status,
                    "'solved', 'outside joint limits', 'out of reach', 'not converged' or 'not applicable'.")
      .def_readonly("reason", &IkResultView::reason, "Why there is no solution within the limits; '' when solved.")
      .def_readonly("singularity", &IkResultView::singularity,
                    "What a singular pose means for the branches; '' when the pose is not singular.")
      .def("__len__", [](const IkResultView& r) { return r.solutions.size(); })
      .def("__bool__", [](const IkResultView& r) { return !r.solutions.empty(); })
      .def(
          "__getitem__",
          [](const IkResultView& r, py::ssize_t i) {
            const auto n = static_cast<py::ssize_t>(r.solutions.size());
            if (i < 0) i += n;
            if (i < 0 || i >= n) throw py::index_error("IkResult has " + std::to_string(n) + " solutions");
            return r.solutions[static_cast<std::size_t>(i)];
          },
          py::arg("index"))
      .def(
          "__iter__", [](const IkResultView& r) { return py::make_iterator(r.solutions.begin(), r.solutions.end()); },
          py::keep_alive<0, 1>())
      .def("__repr__", [](const IkResultView& r) {
        std::string text = "IkResult(" + r.status + ", " + std::to_string(r.solutions.size()) + " solutions";
        if (!r.reason.empty()) text += ": " + r.reason;
        return text + ")";
      });
}

}  // namespace kinelab::python
