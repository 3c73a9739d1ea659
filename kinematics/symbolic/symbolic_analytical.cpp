// T(angles) symbolically, its adjugate and determinant, and the rate rows adj(T) J_w.
#include "symbolic_analytical.hpp"

#include <stdexcept>

namespace kinelab::symbolic {
namespace {

using Matrix3 = std::array<std::array<Polynomial, 3>, 3>;

Polynomial angleCos(std::size_t k) { return Polynomial::factor(Factor::cos(0, std::uint64_t{1} << k)); }
Polynomial angleSin(std::size_t k) { return Polynomial::factor(Factor::sin(0, std::uint64_t{1} << k)); }

/// omega = T(angles) angle rates, as eulerRateMap has it, the angles parameters a, a+1, a+2.
Matrix3 rateMap(EulerConvention convention, std::size_t a) {
  const Polynomial zero, one = Polynomial::constant(1.0);
  if (convention == EulerConvention::Zyz) {  // (phi, theta, psi)
    const Polynomial cp = angleCos(a), sp = angleSin(a), ct = angleCos(a + 1), st = angleSin(a + 1);
    return {{{zero, -1.0 * sp, cp * st}, {zero, cp, sp * st}, {one, zero, ct}}};
  }
  // (roll, pitch, yaw), R = Rz(yaw) Ry(pitch) Rx(roll)
  const Polynomial cp = angleCos(a + 1), sp = angleSin(a + 1), cy = angleCos(a + 2), sy = angleSin(a + 2);
  return {{{cy * cp, -1.0 * sy, zero}, {sy * cp, cy, zero}, {-1.0 * sp, zero, one}}};
}

Matrix3 adjugate(const Matrix3& T) {
  Matrix3 adj;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      // cofactor of T(j, i), the rows and columns other than j and i taken cyclically
      const int r1 = (j + 1) % 3, r2 = (j + 2) % 3, c1 = (i + 1) % 3, c2 = (i + 2) % 3;
      adj[i][j] = (T[r1][c1] * T[r2][c2] - T[r1][c2] * T[r2][c1]).withAngleSums();
    }
  return adj;
}

/// Whether the tool's rotation entry (row, column) is the same +-1 at every q.
bool alwaysUnit(const SymbolicForwardKinematics& fk, int row, int column, double& value) {
  return fk.tool.m[row][column].withAngleSums().isConstant(&value) && std::abs(std::abs(value) - 1.0) < 1e-12;
}

std::string singularText(const SymbolicForwardKinematics& fk, EulerConvention convention, bool& everywhere) {
  double value = 0.0;
  if (convention == EulerConvention::Zyz) {
    everywhere = alwaysUnit(fk, 2, 2, value);
    if (everywhere)
      return std::string("undefined everywhere: the tool's R33 = ") + (value < 0 ? "-1" : "1") +
             " at every q, so theta = " + (value < 0 ? "pi" : "0") + " and T(phi) is singular (only phi " +
             (value < 0 ? "-" : "+") + " psi is defined)";
    return "singular where sin(theta) = 0: theta = 0 or pi, the tool's z axis along +-z0";
  }
  everywhere = alwaysUnit(fk, 2, 0, value);
  if (everywhere)
    return std::string("undefined everywhere: the tool's R31 = ") + (value < 0 ? "-1" : "1") +
           " at every q, so pitch = " + (value < 0 ? "90" : "-90") + " deg and T is singular";
  return "singular where cos(pitch) = 0: pitch = +-90 deg, the tool's x axis along +-z0";
}

/// rate / det with det's sign moved up and det cancelled when it divides the rate.
Quotient quotient(const Polynomial& rate, const Polynomial& det) {
  const bool negative = !det.isZero() && det.terms().begin()->second < 0.0;
  Quotient out{(negative ? -1.0 : 1.0) * rate, (negative ? -1.0 : 1.0) * det};
  if (out.denominator.terms().size() != 1) return out;
  const auto& [m, c] = *out.denominator.terms().begin();
  if (Polynomial reduced; divideByTerm(out.numerator, m, c, reduced))
    out = {reduced.withAngleSums(), Polynomial::constant(1.0)};
  return out;
}

}  // namespace

std::array<const char*, 3> eulerAngleNames(EulerConvention convention) {
  if (convention == EulerConvention::Zyz) return {"phi", "theta", "psi"};
  return {"roll", "pitch", "yaw"};
}

SymbolicAnalyticalJacobian deriveAnalyticalJacobian(const SymbolicForwardKinematics& fk, const SymbolicJacobian& J,
                                                    EulerConvention convention) {
  SymbolicAnalyticalJacobian out;
  out.convention = convention;
  out.names = fk.names;
  out.angle_index = out.names.parameters.size();
  if (out.angle_index + 3 > 64)
    throw std::invalid_argument("symbolic kinematics keeps at most 64 parameters, and the analytical Jacobian adds 3");
  for (const char* name : eulerAngleNames(convention)) out.names.parameters.push_back(name);
  const Matrix3 T = rateMap(convention, out.angle_index);
  const Matrix3 adj = adjugate(T);
  for (int k = 0; k < 3; ++k) out.determinant += T[0][k] * adj[k][0];
  out.determinant = out.determinant.withAngleSums();
  for (const JacobianColumn& c : J.columns) {
    std::array<Quotient, 3> rates;
    for (int i = 0; i < 3; ++i) {
      Polynomial rate;
      for (int k = 0; k < 3; ++k)
        if (!adj[i][k].isZero() && !c.angular[k].isZero()) rate += adj[i][k] * c.angular[k];
      rates[static_cast<std::size_t>(i)] = quotient(rate.withAngleSums(), out.determinant);
    }
    out.rates.push_back(rates);
  }
  out.singular = singularText(fk, convention, out.undefined_everywhere);
  return out;
}

}  // namespace kinelab::symbolic
