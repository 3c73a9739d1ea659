// Jacobians: geometric (base and tool frame), analytical for ZYZ and roll-pitch-yaw through the
// T(phi) map, and their analysis (singular values, condition number, manipulability, ellipsoid).
#pragma once

#include <Eigen/Dense>
#include <string>

#include "robot.hpp"

namespace kinelab {

using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// Geometric Jacobian J_base (6 x dof): rows (v_x, v_y, v_z, w_x, w_y, w_z) are the linear velocity
/// of the tool-frame origin and the angular velocity, both in the base frame (Siciliano eq. 3.30).
/// Column i: revolute (z_i x (p - p_i); z_i), prismatic (z_i; 0). Defined everywhere; at a
/// kinematic singularity it simply loses rank.
Matrix6Xd geometricJacobian(const Robot& robot, const Eigen::VectorXd& q);

/// Fills J (resized to 6 x dof) and the tool pose in one pass; for hot loops.
void geometricJacobian(const Robot& robot, const Eigen::VectorXd& q, Matrix6Xd& J, Eigen::Isometry3d& base_T_tool);

/// The kernel of the above without checks, for loops that have validated q already: J is any
/// 6 x dof Eigen matrix (fixed-size ones let the compiler unroll), R and p receive the tool pose
/// (p alone when kToolRotation is false: position-only tasks skip the last rotation product).
/// This form takes the joints' sines and cosines (jointTrig, or advanceJointTrig in an
/// integration loop); it is always inlined so that the loop reads J from registers, not from
/// stores it must wait on.
template <bool kToolRotation = true, typename JacobianMatrix>
[[gnu::always_inline]] inline void geometricJacobianKernel(const FoldedChain& chain, const JointTrig& trig,
                                                           JacobianMatrix& J, Eigen::Matrix3d& R, Eigen::Vector3d& p) {
  // First pass: joint axes and origins into J (axis in the angular rows, origin parked in the
  // linear rows); second pass, once the tool point is known: the cross products.
  constexpr int kDof = JacobianMatrix::ColsAtCompileTime;  // Eigen::Dynamic (-1) when not fixed
  walkChain<kToolRotation, kDof>(chain, trig, R, p,
                                 [&](int i, const Eigen::Matrix3d& joint_R, const Eigen::Vector3d& joint_p) {
                                   J.col(i).template tail<3>() = joint_R.col(static_cast<int>(chain.joints[i].axis));
                                   J.col(i).template head<3>() = joint_p;
                                 });
  const int n = chainDof<kDof>(chain);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d z = J.col(i).template tail<3>();
    if (chain.joints[i].type == JointType::Revolute) {
      const Eigen::Vector3d r = p - J.col(i).template head<3>();
      J.col(i).template head<3>() = z.cross(r);
    } else {
      J.col(i).template head<3>() = z;
      J.col(i).template tail<3>().setZero();
    }
  }
}

/// The same at joint values q.
template <bool kToolRotation = true, typename JacobianMatrix>
inline void geometricJacobianKernel(const FoldedChain& chain, const double* q, JacobianMatrix& J, Eigen::Matrix3d& R,
                                    Eigen::Vector3d& p) {
  JointTrig trig;
  jointTrig<JacobianMatrix::ColsAtCompileTime>(chain, q, trig);
  geometricJacobianKernel<kToolRotation>(chain, trig, J, R, p);
}

/// J_tool: the same velocities expressed in the tool frame, blockdiag(R^T, R^T) J_base.
Matrix6Xd toolJacobian(const Robot& robot, const Eigen::VectorXd& q);

enum class EulerConvention { Zyz, Rpy };

/// Analytical Jacobian J_A = [J_v; T(angles)^-1 J_w], mapping joint rates to (p_dot, angle rates),
/// angles as zyzFromRotation / rpyFromRotation return them (ZYZ: phi, theta, psi; RPY: roll, pitch,
/// yaw). At a representation singularity T is singular and J_A is undefined: `defined` is false and
/// `reason` says why; J is then left empty.
struct AnalyticalJacobian {
  bool defined = false;
  std::string reason;
  Eigen::Vector3d angles = Eigen::Vector3d::Zero();
  Matrix6Xd J;
};
AnalyticalJacobian analyticalJacobian(const Robot& robot, const Eigen::VectorXd& q, EulerConvention convention);

/// The map T with omega = T(angles) * angle rates.
Eigen::Matrix3d eulerRateMap(EulerConvention convention, const Eigen::Vector3d& angles);

/// Singular values (descending), rank, condition number sigma_max/sigma_min (infinity when rank
/// deficient), and manipulability = product of the min(m, n) singular values: Yoshikawa's
/// sqrt(det(J J^T)) when m <= n, and sqrt(det(J^T J)) (the volume measure of the reachable velocity
/// set) when m > n, e.g. a 4-joint SCARA's 6-row Jacobian. It is 0 at a kinematic singularity.
struct JacobianAnalysis {
  Eigen::VectorXd singular_values;
  int rank = 0;
  double condition_number = 0.0;
  double manipulability = 0.0;
};
JacobianAnalysis analyzeJacobian(const Eigen::MatrixXd& J, double rank_tolerance = 1e-9);

/// Velocity-manipulability ellipsoid of the linear part J_v (3 x n): v = J_v qdot with |qdot| = 1
/// sweeps an ellipsoid with semi-axes `radii[k]` along the unit columns of `axes` (largest first).
struct VelocityEllipsoid {
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d radii = Eigen::Vector3d::Zero();
};
VelocityEllipsoid velocityEllipsoid(const Eigen::MatrixXd& J_linear);

}  // namespace kinelab
