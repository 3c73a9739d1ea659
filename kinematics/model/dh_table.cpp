// Denavit-Hartenberg tables, standard (Siciliano/Corke) and modified (Craig).
#include "dh_table.hpp"

#include <cmath>

namespace kinelab {

Eigen::Isometry3d dhTransform(DhConvention convention, const DhRow& row, JointType type, double q) {
  const double theta = row.theta + (type == JointType::Revolute ? q : 0.0);
  const double d = row.d + (type == JointType::Prismatic ? q : 0.0);
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(row.alpha), sa = std::sin(row.alpha);
  Eigen::Matrix4d A;
  if (convention == DhConvention::Standard) {
    A << ct, -st * ca, st * sa, row.a * ct,  //
        st, ct * ca, -ct * sa, row.a * st,   //
        0.0, sa, ca, d,                      //
        0.0, 0.0, 0.0, 1.0;
  } else {
    A << ct, -st, 0.0, row.a,            //
        st * ca, ct * ca, -sa, -sa * d,  //
        st * sa, ct * sa, ca, ca * d,    //
        0.0, 0.0, 0.0, 1.0;
  }
  return Eigen::Isometry3d(A);
}

}  // namespace kinelab
