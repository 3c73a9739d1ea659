// Readable text for matrices, poses and orientations on the terminal.
#pragma once

#include <Eigen/Dense>
#include <ostream>
#include <string>

#include "robot.hpp"

namespace kinelab {

/// Rows of right-aligned fixed-point numbers, each row indented by `indent`; optional row labels.
void printMatrix(std::ostream& out, const Eigen::MatrixXd& m, const std::string& indent = "  ",
                 const std::vector<std::string>& row_labels = {});

/// The joint values with names and units (degrees shown beside radians).
std::string describeConfiguration(const Robot& robot, const Eigen::VectorXd& q);

/// The robot's one-line summary: name, joint count and types, description.
std::string describeRobot(const Robot& robot);

/// Every documented range (ranges::kAll) as a table, for `kinelab help ranges`.
std::string rangesTable();

/// Position, the 4x4 matrix, ZYZ, RPY, axis-angle and quaternion, singularities explained.
void printPose(std::ostream& out, const Eigen::Isometry3d& pose);

}  // namespace kinelab
