// Jacobian columns from the frames' origins and axes, and the task block's determinant.
#include "symbolic_jacobian.hpp"

#include <bit>
#include <map>
#include <stdexcept>

namespace kinelab::symbolic {
namespace {

// A minor this large makes a determinant nobody reads, and the larger minors after it take long
// (the Puma with every parameter kept reaches it in its 4x4 minors); and the products of terms
// the whole expansion may take (a second at most: each product can fan out into several terms as
// sin^2 is reduced).
constexpr std::size_t kMaxMinorTerms = 5000;
constexpr std::size_t kMaxDeterminantProducts = 250000;

/// Spends `products` of the expansion's budget, throwing std::length_error when it runs out.
void spend(std::size_t& budget, std::size_t products) {
  if (products > budget)
    throw std::length_error("the Jacobian's determinant takes more than " + std::to_string(kMaxDeterminantProducts) +
                            " products of terms, too large to read; keep fewer parameters as symbols");
  budget -= products;
}

Vector3 cross(const Vector3& a, const Vector3& b, int joint) {
  for (const Polynomial& x : a)
    for (const Polynomial& y : b) checkProductSize(x, y, "the Jacobian's column " + std::to_string(joint + 1));
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vector3 minus(const Vector3& a, const Vector3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

/// det of rows[0..k) of J over the columns in `columns` (k of them), by expansion along the last
/// row, each minor computed once (at most 2^dof of them), within `budget` products of terms.
const Polynomial& minor(const SymbolicJacobian& J, const std::vector<int>& rows, std::uint64_t columns,
                        std::map<std::uint64_t, Polynomial>& known, std::size_t& budget) {
  if (const auto found = known.find(columns); found != known.end()) return found->second;
  Polynomial det;
  const int k = std::popcount(columns);
  if (k == 0) {
    det = Polynomial::constant(1.0);
  } else {
    int position = 0;  // the column's place among `columns`: the cofactor's sign
    for (std::uint64_t bits = columns; bits != 0; bits &= bits - 1, ++position) {
      const int c = std::countr_zero(bits);
      const Polynomial& a = J.entry(rows[static_cast<std::size_t>(k - 1)], c);
      if (a.isZero()) continue;
      const Polynomial& rest = minor(J, rows, columns & ~(std::uint64_t{1} << c), known, budget);
      spend(budget, a.terms().size() * rest.terms().size());
      const Polynomial sub = a * rest;
      if ((k - 1 + position) % 2 == 0)
        det += sub;
      else
        det -= sub;
    }
  }
  if (det.terms().size() > kMaxMinorTerms)  // an unreadable determinant: stop before the larger minors
    throw std::length_error("the Jacobian's determinant has a minor of " + std::to_string(det.terms().size()) +
                            " terms, too many to read; keep fewer parameters as symbols");
  return known.emplace(columns, std::move(det)).first->second;
}

}  // namespace

const Polynomial& SymbolicJacobian::entry(int row, int c) const {
  const JacobianColumn& col = columns.at(static_cast<std::size_t>(c));
  return row < 3 ? col.linear.at(static_cast<std::size_t>(row)) : col.angular.at(static_cast<std::size_t>(row - 3));
}

SymbolicJacobian deriveGeometricJacobian(const Robot& robot, const SymbolicForwardKinematics& fk) {
  SymbolicJacobian J;
  const Vector3 p = fk.tool.column(3);
  for (int j = 0; j < robot.dof(); ++j) {
    JacobianColumn c{fk.axes[static_cast<std::size_t>(j)], fk.points[static_cast<std::size_t>(j)], {}, {}};
    if (robot.joints()[static_cast<std::size_t>(j)].isRevolute()) {
      c.linear = cross(c.axis, minus(p, c.origin), j);
      c.angular = c.axis;
    } else {
      c.linear = c.axis;
    }
    J.columns.push_back(std::move(c));
  }
  return J;
}

TaskDeterminant squareBlockDeterminant(const SymbolicJacobian& J) {
  TaskDeterminant out;
  const int n = static_cast<int>(J.columns.size());
  for (int r = 0; r < 6 && static_cast<int>(out.rows.size()) < n; ++r) {
    bool zero = true;
    for (int c = 0; c < n && zero; ++c) zero = J.entry(r, c).isZero();
    if (!zero) out.rows.push_back(r);
  }
  if (static_cast<int>(out.rows.size()) < n) {
    out.why_none = "J has " + std::to_string(out.rows.size()) + " rows that are not identically zero and " +
                   std::to_string(n) + " columns: more joints than task rows (redundant), no square block";
    out.rows.clear();
    return out;
  }
  std::map<std::uint64_t, Polynomial> known;
  const std::uint64_t all = n == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1;
  std::size_t budget = kMaxDeterminantProducts;
  try {
    out.value = minor(J, out.rows, all, known, budget).withAngleSums();
  } catch (const std::length_error& e) {  // the Jacobian itself is still worth showing
    out.why_none = e.what();
    out.rows.clear();
    return out;
  }
  out.factored = commonFactor(out.value);
  return out;
}

std::string singularSetText(const TaskDeterminant& det, const SymbolNames& names) {
  if (det.rows.empty()) return det.why_none;
  if (det.value.isZero()) return "everywhere: the determinant is identically 0";
  std::string out;
  auto condition = [&](const std::string& expression) { out += (out.empty() ? "" : " or ") + expression + " = 0"; };
  for (const auto& [f, exponent] : det.factored.factors) condition(factorText(f, names));
  if (!det.factored.rest.isConstant()) condition(text(det.factored.rest, names));
  return out.empty() ? "never: the determinant is a nonzero constant" : out;
}

}  // namespace kinelab::symbolic
