// Denavit-Hartenberg tables, standard (Siciliano/Corke) and modified (Craig).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "joint.hpp"
#include "name_table.hpp"

namespace kinelab {

enum class DhConvention {
  /// A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i): frame i sits on joint i+1's axis.
  Standard,
  /// A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i): frame i sits on joint i's axis.
  Modified,
};

inline constexpr NameTable<DhConvention, 2> kDhConventionNames{
    {{{DhConvention::Standard, "standard"}, {DhConvention::Modified, "modified"}}}};
inline const char* dhConventionName(DhConvention c) { return kDhConventionNames.name(c); }

/// One row: lengths in m, angles in rad. For a revolute joint `theta` is the constant offset added
/// to the joint variable; for a prismatic joint `d` is. In the modified convention `a` and `alpha`
/// are the row's own a_{i-1} and alpha_{i-1} (Craig's table layout).
struct DhRow {
  double a = 0.0;
  double alpha = 0.0;
  double d = 0.0;
  double theta = 0.0;
};

struct DhTable {
  DhConvention convention = DhConvention::Standard;
  std::vector<DhRow> rows;
};

/// The row's homogeneous transform A_i(q) from frame i-1 to frame i, in closed form
/// (Siciliano eq. 2.52 for standard, Craig eq. 3.6 for modified). q in rad or m by `type`.
Eigen::Isometry3d dhTransform(DhConvention convention, const DhRow& row, JointType type, double q);

}  // namespace kinelab
