// The analytical Jacobian J_A = [J_v; T(angles)^-1 J_w] symbolically (Siciliano eq. 3.66), for ZYZ
// and roll-pitch-yaw, in the joint variables and the three Euler angles as symbols (phi theta psi;
// roll pitch yaw), as the report's section 3.2 writes it: T^-1 = adj(T) / det T, so each rate row
// is a polynomial over det T, and where det T vanishes J_A is undefined. When the tool's R33
// (ZYZ) or R31 (RPY) is the same +-1 at every q, the angles sit on that set for good: the seed
// SCARA's ZYZ Jacobian is undefined everywhere (ERRATA 8).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "jacobian.hpp"
#include "symbolic_jacobian.hpp"

namespace kinelab::symbolic {

/// numerator / denominator; a denominator of 1 when it cancelled.
struct Quotient {
  Polynomial numerator, denominator;
  double evaluate(const std::vector<double>& q, const std::vector<double>& parameters) const {
    return numerator.evaluate(q, parameters) / denominator.evaluate(q, parameters);
  }
};

struct SymbolicAnalyticalJacobian {
  EulerConvention convention = EulerConvention::Zyz;
  /// The derivation's names with the three angles appended to its parameters (in the order
  /// zyzFromRotation / rpyFromRotation return them); `angle_index` is the first one's index.
  SymbolNames names;
  std::size_t angle_index = 0;
  Polynomial determinant;  ///< det T(angles): -sin(theta) for ZYZ, cos(pitch) for RPY
  /// Per column, the angle rates adj(T) J_w / det T, the sign of det T in the numerator and det T
  /// cancelled where it divides it (the SCARA's yaw rate is 1, not cos(pitch)/cos(pitch)); the rows
  /// vx vy vz are the geometric Jacobian's.
  std::vector<std::array<Quotient, 3>> rates;
  bool undefined_everywhere = false;
  std::string singular;  ///< where it is undefined, in words
};

/// The angles' names, in the order the rate rows take them.
std::array<const char*, 3> eulerAngleNames(EulerConvention convention);

/// Throws std::invalid_argument when the kept parameters leave no room (64) for the three angles.
SymbolicAnalyticalJacobian deriveAnalyticalJacobian(const SymbolicForwardKinematics& fk, const SymbolicJacobian& J,
                                                    EulerConvention convention);

}  // namespace kinelab::symbolic
