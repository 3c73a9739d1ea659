// Jacobians and their analysis.
#include "jacobian.hpp"

#include <cmath>
#include <limits>

#include "forward_kinematics.hpp"
#include "orientation.hpp"

namespace kinelab {

void geometricJacobian(const Robot& robot, const Eigen::VectorXd& q, Matrix6Xd& J, Eigen::Isometry3d& base_T_tool) {
  robot.checkConfiguration(q);
  const int n = robot.dof();
  const FoldedChain& chain = robot.folded();
  J.resize(6, n);
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  geometricJacobianKernel(chain, q.data(), J, R, p);
  base_T_tool.linear() = R;
  base_T_tool.translation() = p;
  base_T_tool.makeAffine();
}

Matrix6Xd geometricJacobian(const Robot& robot, const Eigen::VectorXd& q) {
  Matrix6Xd J;
  Eigen::Isometry3d pose;
  geometricJacobian(robot, q, J, pose);
  return J;
}

Matrix6Xd toolJacobian(const Robot& robot, const Eigen::VectorXd& q) {
  Matrix6Xd J;
  Eigen::Isometry3d pose;
  geometricJacobian(robot, q, J, pose);
  const Eigen::Matrix3d Rt = pose.linear().transpose();
  J.topRows<3>() = Rt * J.topRows<3>();
  J.bottomRows<3>() = Rt * J.bottomRows<3>();
  return J;
}

Eigen::Matrix3d eulerRateMap(EulerConvention convention, const Eigen::Vector3d& angles) {
  Eigen::Matrix3d T;
  if (convention == EulerConvention::Zyz) {  // angles (phi, theta, psi); Siciliano eq. 3.64
    const double sp = std::sin(angles[0]), cp = std::cos(angles[0]);
    const double st = std::sin(angles[1]), ct = std::cos(angles[1]);
    T << 0.0, -sp, cp * st,  //
        0.0, cp, sp * st,    //
        1.0, 0.0, ct;
  } else {  // angles (roll, pitch, yaw), R = Rz(yaw) Ry(pitch) Rx(roll)
    const double sy = std::sin(angles[2]), cy = std::cos(angles[2]);
    const double sp = std::sin(angles[1]), cp = std::cos(angles[1]);
    T << cy * cp, -sy, 0.0,  //
        sy * cp, cy, 0.0,    //
        -sp, 0.0, 1.0;
  }
  return T;
}

AnalyticalJacobian analyticalJacobian(const Robot& robot, const Eigen::VectorXd& q, EulerConvention convention) {
  AnalyticalJacobian result;
  Matrix6Xd J;
  Eigen::Isometry3d pose;
  geometricJacobian(robot, q, J, pose);
  const EulerAngles e =
      convention == EulerConvention::Zyz ? zyzFromRotation(pose.linear()) : rpyFromRotation(pose.linear());
  result.angles = Eigen::Vector3d(e.first, e.second, e.third);
  if (e.singular) {
    result.reason = "analytical Jacobian undefined: T(angles) is singular here (" + e.note + ")";
    return result;
  }
  const Eigen::Matrix3d T = eulerRateMap(convention, result.angles);
  result.defined = true;
  result.J = J;
  result.J.bottomRows(3) = T.inverse() * J.bottomRows<3>();
  return result;
}

JacobianAnalysis analyzeJacobian(const Eigen::MatrixXd& J, double rank_tolerance) {
  JacobianAnalysis a;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  a.singular_values = svd.singularValues();
  const int k = static_cast<int>(a.singular_values.size());
  a.manipulability = 1.0;
  for (int i = 0; i < k; ++i) {
    if (a.singular_values[i] > rank_tolerance) ++a.rank;
    a.manipulability *= a.singular_values[i];
  }
  if (k == 0 || a.rank < k) {
    a.condition_number = std::numeric_limits<double>::infinity();
  } else {
    a.condition_number = a.singular_values[0] / a.singular_values[k - 1];
  }
  return a;
}

VelocityEllipsoid velocityEllipsoid(const Eigen::MatrixXd& J_linear) {
  VelocityEllipsoid e;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J_linear, Eigen::ComputeFullU);
  e.axes = svd.matrixU();
  e.radii.setZero();
  for (int i = 0; i < svd.singularValues().size() && i < 3; ++i) e.radii[i] = svd.singularValues()[i];
  if (e.axes.determinant() < 0.0) e.axes.col(2) = -e.axes.col(2);  // keep a right-handed frame
  return e;
}

}  // namespace kinelab
