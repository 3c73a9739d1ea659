// Both conventions' tables compared: each difference found in the numbers, said with them.
#include "convention_comparison.hpp"

#include <cmath>
#include <stdexcept>

#include "angles.hpp"
#include "forward_kinematics.hpp"

#include "value_text.hpp"

namespace kinelab {
namespace {

constexpr double kSame = 1e-9;  // m and rad: the tables' own rounding, far below what is printed

bool same(double a, double b) { return std::abs(a - b) < kSame; }
/// Angles the same up to whole turns.
bool sameAngle(double a, double b) { return angleApart(a, b) < kSame; }

std::string row(int i) { return std::to_string(i); }

/// "a2 = 0.4318 m, alpha2 = 90°", the zeros left out; empty when both are 0.
std::string normalText(const DhRow& r, int index) {
  std::string text;
  if (!same(r.a, 0.0)) text = "a" + row(index) + " = " + valueText(r.a) + " m";
  if (!sameAngle(r.alpha, 0.0))
    text += (text.empty() ? "" : ", ") + std::string("alpha") + row(index) + " = " + degreesText(r.alpha);
  return text;
}

/// a and alpha: the standard row i's (along x_i, from z_{i-1} to z_i) are the modified row i+1's.
void normals(const DhTable& s, const DhTable& m, std::vector<std::string>& out) {
  const int n = static_cast<int>(s.rows.size());
  std::string moved;
  bool all_moved = true;
  for (int i = 1; i < n; ++i) {
    const DhRow &from = s.rows[i - 1], &to = m.rows[i];
    if (same(from.a, to.a) && sameAngle(from.alpha, to.alpha)) {
      const std::string text = normalText(from, i);
      if (!text.empty()) moved += (moved.empty() ? "" : "; ") + text + " in row " + row(i + 1);
    } else {
      all_moved = false;
      out.push_back("row " + row(i) + ": the standard a" + row(i) + " = " + valueText(from.a) + " m, alpha" + row(i) +
                    " = " + degreesText(from.alpha) + ", but the modified row " + row(i + 1) + " has " +
                    valueText(to.a) + " m and " + degreesText(to.alpha) + ": the two tables chose x" + row(i) +
                    " differently");
    }
  }
  const std::string here = !moved.empty() ? " (here: " + moved + ")" : all_moved ? " (here all are 0)" : "";
  out.push_back(
      "a and alpha move one row down: the standard row i measures them along x_i from z_(i-1) to z_i, the "
      "modified row i+1 measures the same normal" +
      here);
}

/// d and theta: both tables measure them along and about joint i's axis, in row i.
void alongAxes(const DhTable& s, const DhTable& m, std::vector<std::string>& out) {
  bool all_same = true;
  for (std::size_t k = 0; k < s.rows.size(); ++k) {
    const DhRow &a = s.rows[k], &b = m.rows[k];
    const std::string i = row(static_cast<int>(k) + 1);
    if (!same(a.d, b.d)) {
      out.push_back("row " + i + ": d" + i + " is " + valueText(a.d) + " m in the standard table, " + valueText(b.d) +
                    " m in the modified: their origins on axis " + i + " differ");
      all_same = false;
    }
    if (!sameAngle(a.theta, b.theta)) {
      out.push_back("row " + i + ": theta" + i + " is " + degreesText(a.theta) + " in the standard table, " +
                    degreesText(b.theta) + " in the modified: their x" + row(static_cast<int>(k)) + " or x" + i +
                    " point otherwise");
      all_same = false;
    }
  }
  if (all_same)
    out.push_back("d and theta stay in their rows, the same numbers: both are measured along and about joint i's axis");
}

/// Where the frames sit, and whether each frame i (but the last) has the same x axis line in both
/// tables (it does where both took the same normals), at q = 0.
std::string frames(const Robot& standard, const Robot& modified) {
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(standard.dof());
  const FrameSet s = linkFrames(standard, q), m = linkFrames(modified, q);
  bool shared = true;
  for (std::size_t i = 1; i + 1 < s.link.size(); ++i) {
    const Eigen::Vector3d x = s.link[i].linear().col(0);
    shared &= (x - m.link[i].linear().col(0)).norm() < kSame &&
              x.cross(s.link[i].translation() - m.link[i].translation()).norm() < kSame;
  }
  return "frames: the standard frame i lies on joint i+1's axis (z_i is axis i+1), the modified frame i on joint "
         "i's own axis (z_i is axis i)" +
         std::string(shared ? "; both put x_i on the normal from axis i to axis i+1, so the standard frame i is "
                              "the modified frame i moved a_i along x_i and turned alpha_i about it"
                            : "");
}

/// What has no row in the other table: the standard last normal, the modified first one.
void ends(const DhTable& s, const DhTable& m, std::vector<std::string>& out) {
  const int n = static_cast<int>(s.rows.size());
  const std::string last = normalText(s.rows.back(), n), first = normalText(m.rows.front(), 0);
  if (!last.empty())
    out.push_back("the standard row " + row(n) + "'s " + last + " has no modified row: the modified table's tool " +
                  "takes it up");
  if (!first.empty())
    out.push_back("the modified row 1's " + first + " has no standard row: the standard table's base takes it up");
}

}  // namespace

ConventionComparison compareConventions(const Robot& robot, DhSignRule rule) {
  ConventionComparison c{
      withPrimaryDescription(robot, DescriptionKind::DenavitHartenberg, DhConvention::Standard, rule).robot,
      withPrimaryDescription(robot, DescriptionKind::DenavitHartenberg, DhConvention::Modified, rule).robot,
      {}};
  c.differences = conventionDifferences(c.standard, c.modified);
  return c;
}

std::vector<std::string> conventionDifferences(const Robot& standard, const Robot& modified) {
  const std::optional<DhTable>&s = standard.dh(), &m = modified.dh();
  if (!s || !m || s->convention != DhConvention::Standard || m->convention != DhConvention::Modified ||
      s->rows.size() != m->rows.size() || s->rows.empty())
    throw std::invalid_argument("conventionDifferences: a standard and a modified table of as many rows are needed");
  std::vector<std::string> out{frames(standard, modified)};
  normals(*s, *m, out);
  alongAxes(*s, *m, out);
  ends(*s, *m, out);
  return out;
}

}  // namespace kinelab
