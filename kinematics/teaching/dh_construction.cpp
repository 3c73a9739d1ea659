// The construction read off the table's own frames: each row's axes, normal and lengths are where
// its transform puts them, so the picture and the table cannot disagree.
#include "dh_construction.hpp"

#include <stdexcept>

#include "value_text.hpp"

namespace kinelab {
namespace {

constexpr double kGeometric = 1e-9;  // m, and the sine of an angle between axes

AxisLie lieOf(const Eigen::Vector3d& z_before, const Eigen::Vector3d& z_after, double a) {
  const bool crossing = z_before.cross(z_after).norm() > kGeometric;
  if (crossing) return std::abs(a) > kGeometric ? AxisLie::Skew : AxisLie::Meeting;
  return std::abs(a) > kGeometric ? AxisLie::Parallel : AxisLie::Coinciding;
}

/// "z1 and z2 are parallel: the common normal is not unique; ..." for the step, with its numbers.
std::string sentenceOf(const DhConstructionStep& s, DhConvention convention, bool last) {
  const bool standard = convention == DhConvention::Standard;
  const std::string k = std::to_string(s.row), before = std::to_string(s.row - 1);
  const std::string link = standard ? k : before;  // a's, alpha's and x's index
  const std::string axes = "z" + before + " and z" + k;
  const std::string a = "a" + link + " = " + valueText(s.values.a) + " m",
                    alpha = "alpha" + link + " = " + degreesText(s.values.alpha);
  const std::string d = "d" + k + " = " + valueText(s.values.d) + " m",
                    theta = "theta" + k + " = " + degreesText(s.values.theta);
  std::string text;
  switch (s.lie) {
    case AxisLie::Skew:
      text = axes + " are skew: their common normal is unique; x" + link + " runs along it, " + a + " long, and " +
             alpha + " turns z" + before + " onto z" + k + " about it";
      break;
    case AxisLie::Meeting:
      text = axes + " meet: x" + link + " is normal to both (z" + before + " x z" + k +
             ", or against it) where they meet, so " + a + ", and " + alpha + " turns z" + before + " onto z" + k;
      break;
    case AxisLie::Parallel:  // standard: row k's d picks the normal; modified: O_(k-1), set the row before
      text =
          axes + " are parallel: the common normal is not unique; this table takes the one " +
          (standard ? d + " along z" + before + (std::abs(s.values.d) < kGeometric ? " (through O" + before + ")" : "")
                    : "through O" + before) +
          ", " + a + " long, and " + alpha;
      break;
    case AxisLie::Coinciding:  // standard: x_k is row k's own choice; modified: x_(k-1), the row before's
      text = axes + " coincide: any line across them is a common normal, so x" + link + " is free" +
             (standard ? " and this table turns it " + theta + " from x" + before : " (the row before chose it)") +
             ", with " + a + " and " + alpha;
      break;
  }
  if (s.lie != AxisLie::Coinciding || !standard)
    text += "; " + theta + " turns x" + before + " about z" + (standard ? before : k);
  if (s.lie != AxisLie::Parallel || !standard) text += ", and " + d + " runs along z" + (standard ? before : k);
  if (last && standard) text += " (frame " + k + " is the flange's; the tool takes the rest)";
  return text;
}

}  // namespace

std::vector<DhConstructionStep> dhConstruction(const Robot& robot, const Eigen::VectorXd& q) {
  if (!robot.dh()) throw std::invalid_argument("the D-H construction needs a D-H table; " + robot.name() + " has none");
  robot.checkConfiguration(q);
  const DhTable& table = *robot.dh();
  const bool standard = table.convention == DhConvention::Standard;
  std::vector<DhConstructionStep> steps;
  Eigen::Isometry3d frame = robot.base();
  for (int k = 0; k < robot.dof(); ++k) {
    DhConstructionStep s;
    s.row = k + 1;
    s.values = table.rows[k];
    (robot.joints()[k].isRevolute() ? s.values.theta : s.values.d) += q[k];
    s.before = frame;
    s.after = frame * dhTransform(table.convention, table.rows[k], robot.joints()[k].type, q[k]);
    const Eigen::Vector3d z_before = s.before.linear().col(2), z_after = s.after.linear().col(2);
    if (standard) {  // Rz(theta) Tz(d) Tx(a) Rx(alpha): d along z_(k-1), then a along x_k to O_k
      s.d_from = s.before.translation();
      s.d_to = s.normal_from = s.d_from + s.values.d * z_before;
      s.normal_to = s.after.translation();
    } else {  // Rx(alpha) Tx(a) Rz(theta) Tz(d): a along x_(k-1), then d along z_k to O_k
      s.normal_from = s.before.translation();
      s.normal_to = s.d_from = s.normal_from + s.values.a * s.before.linear().col(0);
      s.d_to = s.after.translation();
    }
    s.lie = lieOf(z_before, z_after, s.values.a);
    s.sentence = sentenceOf(s, table.convention, k + 1 == robot.dof());
    steps.push_back(std::move(s));
    frame = steps.back().after;
  }
  return steps;
}

}  // namespace kinelab
