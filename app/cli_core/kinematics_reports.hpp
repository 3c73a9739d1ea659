// What `kinelab fk` and `kinelab jacobian` find at a configuration: computed once, then printed as
// text or as JSON from the same result, so that the two outputs cannot tell different stories.
#pragma once

#include <Eigen/Geometry>
#include <ostream>
#include <vector>

#include "jacobian.hpp"
#include "json_values.hpp"
#include "orientation.hpp"
#include "robot.hpp"

namespace kinelab {

/// The configuration asked about and the joints whose value lies outside their limits: FK and the
/// Jacobian are still evaluated there (a class may ask what happens), but the output says so.
struct ConfigurationReport {
  ConfigurationReport(const Robot& robot, Eigen::VectorXd q);
  Eigen::VectorXd q;
  std::vector<int> outside_limits;
};

/// A pose and each of its orientation representations, with their singularities.
struct PoseReport {
  explicit PoseReport(const Eigen::Isometry3d& pose);
  Eigen::Isometry3d pose;
  EulerAngles zyz, rpy;
  AxisAngle axis_angle;
  Eigen::Quaterniond quaternion;
};

struct FkReport {
  FkReport(const Robot& robot, const Eigen::VectorXd& q, bool with_frames);
  ConfigurationReport at;
  PoseReport tool;
  std::vector<Eigen::Isometry3d> frames;  ///< every link frame (frame 0 = base) when asked for, else empty
};

struct JacobianReport {
  JacobianReport(const Robot& robot, const Eigen::VectorXd& q);
  ConfigurationReport at;
  Matrix6Xd base, tool;             ///< geometric, velocities in the base and in the tool frame
  AnalyticalJacobian zyz, rpy;      ///< or why each is undefined
  JacobianAnalysis full, position;  ///< of J_base and of its position part J_v
  VelocityEllipsoid ellipsoid;      ///< of J_v
  bool singular = false;            ///< J_base has lost rank
};

/// The JSON every robot command starts with: the robot, the units, the joint names.
Json robotJson(const Robot& robot);
Json toJson(const Robot& robot, const FkReport& report);
Json toJson(const Robot& robot, const JacobianReport& report);

/// The text output: the robot, the configuration, warnings for joints outside their limits, then the report.
void printReport(std::ostream& out, const Robot& robot, const FkReport& report);
void printReport(std::ostream& out, const Robot& robot, const JacobianReport& report);
/// The Jacobian part of the text alone (`kinelab demo`).
void printJacobian(std::ostream& out, const Robot& robot, const JacobianReport& report);
void printPose(std::ostream& out, const PoseReport& pose);

}  // namespace kinelab
