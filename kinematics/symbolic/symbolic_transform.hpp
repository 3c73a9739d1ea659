// Homogeneous transforms of polynomials and the pieces every description is built from: the
// elementary turn-and-shift about one axis, constant angles folded exactly (within 1e-9 rad of a
// multiple of 90 deg: 0 and +-1, so the Panda's 1.570796326794897 leaves no 6.1e-17 terms), and
// the table of kept parameters.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "polynomial_text.hpp"

namespace kinelab::symbolic {

using Vector3 = std::array<Polynomial, 3>;

/// A 4x4 homogeneous transform of polynomials (the last row 0 0 0 1).
struct Transform {
  std::array<std::array<Polynomial, 4>, 4> m;
  static Transform identity();
  /// A numeric transform, its entries within 1e-9 of 0 or +-1 folded to them.
  static Transform numeric(const Eigen::Isometry3d& T);
  friend Transform operator*(const Transform& a, const Transform& b);
  Transform withAngleSums() const;
  Vector3 column(int c) const { return {m[0][c], m[1][c], m[2][c]}; }
  /// The numeric value at joint values q and parameter values.
  Eigen::Matrix4d evaluate(const std::vector<double>& q, const std::vector<double>& parameters) const;
};

/// The most terms a derived transform may have over its entries: beyond it the text is unreadable
/// and the time grows without bound (a product of n general joints has up to 2^n terms per entry).
inline constexpr std::size_t kMaxTransformTerms = 100000;

/// Throws std::length_error naming the robot and the joint when T has more than kMaxTransformTerms
/// terms (so a long chain, or every parameter kept, fails in moments instead of hanging).
void checkSize(const Transform& T, const std::string& robot, int joint);

/// A number within 1e-9 of 0 or +-1 as exactly that.
double folded(double value);

/// An angle: the joints' angles and kept angle parameters in it (bit masks) plus a number.
struct Angle {
  std::uint64_t joints = 0, parameters = 0;
  double offset = 0.0;
};

/// A turn by `turn` about base axis `axis` (0 x, 1 y, 2 z) and a shift `length` along it: Rz(theta)
/// Tz(d) for axis 2, Rx(alpha) Tx(a) for axis 0.
Transform elementary(int axis, const Angle& turn, const Polynomial& length);

/// The kept parameters' names and values, as a derivation meets them; `kept[k]` says whether
/// parameter k of the description (its order of parameterNames) is a symbol.
struct ParameterTable {
  SymbolNames& names;
  std::vector<double>& values;
  const std::vector<bool>& kept;
  /// Parameter k, a length: its value, or a symbol named `name`.
  Polynomial length(std::size_t k, const std::string& name, double value);
  /// Parameter k, an angle: its value, or a kept symbol that cos and sin are taken of.
  Angle angle(std::size_t k, const std::string& name, double value);

 private:
  bool keeps(std::size_t k) const { return k < kept.size() && kept[k]; }
  std::uint64_t add(const std::string& name, double value);
};

}  // namespace kinelab::symbolic
