// Readable text for matrices, poses and orientations on the terminal.
#pragma once

#include <Eigen/Dense>
#include <ostream>
#include <string>

#include "robot.hpp"

namespace kinelab {

/// `v` right-aligned in `width` characters: fixed-point with `precision` decimals while that fits
/// in 16 significant digits, scientific beyond (1e+308 would be 309 digits); never cut off.
std::string fixed(double v, int width = 10, int precision = 6);
/// An angle given in rad as "12.3456 deg".
std::string deg(double rad);

/// Rows of right-aligned fixed-point numbers, each row indented by `indent`; optional row labels.
void printMatrix(std::ostream& out, const Eigen::MatrixXd& m, const std::string& indent = "  ",
                 const std::vector<std::string>& row_labels = {});

/// The joint values with names and units (degrees shown beside radians).
std::string describeConfiguration(const Robot& robot, const Eigen::VectorXd& q);

/// The robot's one-line summary: name, joint count and types, description.
std::string describeRobot(const Robot& robot);

/// Every documented range (ranges::kAll) as a table, for `kinelab help ranges`.
std::string rangesTable();

}  // namespace kinelab
