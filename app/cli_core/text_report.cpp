// Readable text for matrices, poses and orientations.
#include "text_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "angles.hpp"
#include "number_range.hpp"
#include "orientation.hpp"

namespace kinelab {
namespace {

/// `v` right-aligned in `width` characters: fixed-point with `precision` decimals while that fits
/// in 16 significant digits, scientific beyond (1e+308 would be 309 digits); never cut off.
std::string fixed(double v, int width = 10, int precision = 6) {
  v = withoutNegativeZero(v, precision);
  char buffer[48];  // "%.*e" of any double with precision <= 17 fits, as does "%.6f" below 1e15
  if (std::isfinite(v) && std::abs(v) < 1e9)
    std::snprintf(buffer, sizeof buffer, "%.*f", precision, v);
  else
    std::snprintf(buffer, sizeof buffer, "%.*e", precision, v);
  const std::string text = buffer;
  return text.size() >= static_cast<std::size_t>(width) ? text : std::string(width - text.size(), ' ') + text;
}

std::string deg(double rad) { return fixed(radToDeg(rad), 0, 4) + " deg"; }

}  // namespace

void printMatrix(std::ostream& out, const Eigen::MatrixXd& m, const std::string& indent,
                 const std::vector<std::string>& row_labels) {
  for (int r = 0; r < m.rows(); ++r) {
    out << indent;
    if (r < static_cast<int>(row_labels.size())) out << row_labels[r] << ' ';
    out << '[';
    for (int c = 0; c < m.cols(); ++c) out << ' ' << fixed(m(r, c), 10);  // a space between columns however wide
    out << " ]\n";
  }
}

std::string describeConfiguration(const Robot& robot, const Eigen::VectorXd& q) {
  std::ostringstream out;
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.joints()[i];
    if (i) out << ", ";
    out << j.name << " = " << fixed(q[i], 0, 6) << ' ' << j.unit();
    if (j.isRevolute()) out << " (" << deg(q[i]) << ')';
  }
  return out.str();
}

std::string describeRobot(const Robot& robot) {
  std::ostringstream out;
  out << robot.name() << ": " << robot.dof() << " joints (";
  for (int i = 0; i < robot.dof(); ++i)
    out << (i ? ", " : "") << robot.joints()[i].name << ' ' << jointTypeName(robot.joints()[i].type);
  out << "), described by ";
  switch (robot.primary()) {
    case DescriptionKind::DenavitHartenberg:
      out << dhConventionName(robot.dh()->convention) << " D-H parameters";
      break;
    case DescriptionKind::ElementaryTransforms: out << "elementary transforms"; break;
    case DescriptionKind::Screws: out << "screw axes (product of exponentials)"; break;
  }
  return out.str();
}

std::string rangesTable() {
  std::ostringstream out;
  out << "kinelab help ranges\n  Every number Kinelab takes is checked against its range, whether it comes from a "
         "robot or\n"
      << "  scene file, the command line or the app, and refused with the range in the message.\n";
  for (const NumberRange* range : ranges::kAll) {
    out << "  " << range->what << ": " << rangeText(*range) << "\n      (" << range->where << ")\n";
  }
  return out.str();
}

void printPose(std::ostream& out, const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d p = pose.translation();
  const Eigen::Matrix3d R = pose.linear();
  out << "Tool pose base_T_tool:\n";
  printMatrix(out, pose.matrix());
  out << "Position [m]: x = " << fixed(p.x(), 0) << ", y = " << fixed(p.y(), 0) << ", z = " << fixed(p.z(), 0) << '\n';
  const EulerAngles zyz = zyzFromRotation(R);
  out << "ZYZ Euler: phi = " << deg(zyz.first) << ", theta = " << deg(zyz.second) << ", psi = " << deg(zyz.third)
      << '\n';
  if (zyz.singular) out << "  note: " << zyz.note << '\n';
  const EulerAngles rpy = rpyFromRotation(R);
  out << "Roll-pitch-yaw (R = Rz(yaw) Ry(pitch) Rx(roll)): roll = " << deg(rpy.first) << ", pitch = " << deg(rpy.second)
      << ", yaw = " << deg(rpy.third) << '\n';
  if (rpy.singular) out << "  note: " << rpy.note << '\n';
  const AxisAngle aa = axisAngleFromRotation(R);
  out << "Axis-angle: angle = " << deg(aa.angle) << " about [" << fixed(aa.axis.x(), 0) << ", " << fixed(aa.axis.y(), 0)
      << ", " << fixed(aa.axis.z(), 0) << "]\n";
  if (aa.singular) out << "  note: " << aa.note << '\n';
  const Eigen::Quaterniond quat = quaternionFromRotation(R);
  out << "Quaternion (w, x, y, z): " << fixed(quat.w(), 0) << ", " << fixed(quat.x(), 0) << ", " << fixed(quat.y(), 0)
      << ", " << fixed(quat.z(), 0) << "  (w >= 0; -q is the same rotation)\n";
}

}  // namespace kinelab
