// A derivation's expressions as strings in one notation, and the labels its columns use: what
// `kinelab derive`'s three formats and the Derivation panel share.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "derivation.hpp"

namespace kinelab {

using Strings = std::vector<std::vector<std::string>>;

/// What a derivation's output holds beyond the tool pose.
struct DerivationParts {
  bool frames = false;      ///< each joint's A_i and T_0^i
  bool jacobian = false;    ///< the geometric Jacobian column by column and its determinant
  bool analytical = false;  ///< the ZYZ and roll-pitch-yaw analytical Jacobians
  bool ik = false;          ///< the closed-form IK formulas
};

/// Entries of a matrix of polynomials, row by row.
using Polynomials = std::vector<std::vector<symbolic::Polynomial>>;

/// A transform's 4 x 4 and a Jacobian's 6 x n entries as every format shows them: angle sums written.
Polynomials shown(const symbolic::Transform& T);
Polynomials shown(const symbolic::SymbolicJacobian& J);

/// The derivation's expressions as strings in one notation, angle sums written as such.
struct Writer {
  const symbolic::SymbolNames& names;
  symbolic::Notation notation;
  std::string operator()(const symbolic::Polynomial& p) const {
    return symbolic::text(p.withAngleSums(), names, notation);
  }
  /// Entries already shown (angle sums written), as text.
  Strings strings(const Polynomials& rows) const;
  Strings transform(const symbolic::Transform& T) const { return strings(shown(T)); }
  Strings jacobian(const symbolic::SymbolicJacobian& J) const { return strings(shown(J)); }
  std::string row(const symbolic::Vector3& v) const {
    return "[" + (*this)(v[0]) + ", " + (*this)(v[1]) + ", " + (*this)(v[2]) + "]";
  }
};

/// An analytical Jacobian's angle-rate rows (3 x n): each entry its numerator over det T (its sign
/// taken up), or the numerator alone where det T cancelled: "(cos(phi)*...)/sin(theta)", "1".
Strings analyticalRates(const symbolic::SymbolicAnalyticalJacobian& A, symbolic::Notation notation);

/// What joint j's column is written with: z_{j-1} and p_{j-1} of a standard table (z0 for the
/// first joint), z_j of a modified one; w_j and r_j (axis and point) for ETS and screws.
std::pair<std::string, std::string> axisLabels(const symbolic::Derivation& d, int j);
/// "standard D-H table", "elementary transforms Rz(q1) tx(0.5) ...", "screws (...)".
std::string descriptionText(const symbolic::Derivation& d);
/// The determinant's rows by name: "vx vy vz wz".
std::string determinantRows(const symbolic::TaskDeterminant& det);

}  // namespace kinelab
