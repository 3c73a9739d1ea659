// IK as Python sees it: every closed-form branch (or the numerical solution, marked), each with its
// q, whether it keeps the joint limits and its branch's name; empty with the reason when none.
#pragma once

#include <pybind11/numpy.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "robot.hpp"

namespace kinelab::python {

struct IkSolutionView {
  pybind11::array_t<double> q;
  bool within_limits = false;
  std::string branch;
  bool numerical = false;
};

struct IkResultView {
  std::vector<IkSolutionView> solutions;  ///< those within the limits first
  std::string status;                     ///< kIkStatusNames' word
  std::string reason;                     ///< empty when solved
  std::string singularity;                ///< what a singular pose means for the branches; empty when none
};

/// Every solution for `target` (base frame): the closed form where the arm has one (a SCARA's
/// position and heading, a spherical wrist's pose), else the numerical solver's. A closed-form
/// branch that does not reach the target's whole pose (a SCARA asked to tilt its tool) is not a
/// solution: the result is then empty and says why.
IkResultView solveEveryBranch(const Robot& robot, const Eigen::Isometry3d& target);

}  // namespace kinelab::python
