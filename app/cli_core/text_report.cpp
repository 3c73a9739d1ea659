// Readable text for matrices, poses and orientations.
#include "text_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "angles.hpp"
#include "number_range.hpp"

namespace kinelab {

std::string fixed(double v, int width, int precision) {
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

}  // namespace kinelab
