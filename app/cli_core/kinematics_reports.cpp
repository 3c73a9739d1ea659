// The fk and jacobian commands' results, and their text and JSON forms.
#include "kinematics_reports.hpp"

#include <cmath>

#include "angles.hpp"
#include "forward_kinematics.hpp"
#include "number_range.hpp"
#include "text_report.hpp"

namespace kinelab {
namespace {

const std::vector<std::string> kTaskRowLabels{"vx", "vy", "vz", "wx", "wy", "wz"};

Json eulerJson(const EulerAngles& e, const char* a, const char* b, const char* c) {
  Json angles{{a, e.first}, {b, e.second}, {c, e.third}, {"singular", e.singular}};
  if (e.singular) angles["note"] = e.note;
  return angles;
}

Json configurationJson(const Robot& robot, const ConfigurationReport& at) {
  Json json = robotJson(robot);
  json["q"] = jsonMatrix(at.q);
  // "outside_limits": [{"joint", "value", "lower", "upper"}] in SI units.
  Json& outside = json["outside_limits"] = Json::array();
  for (const int i : at.outside_limits) {
    const Joint& j = robot.joints()[i];
    outside.push_back({{"joint", j.name}, {"value", at.q[i]}, {"lower", j.lower}, {"upper", j.upper}});
  }
  return json;
}

void addPoseJson(Json& json, const PoseReport& p) {
  json["pose"] = jsonMatrix(p.pose.matrix());
  json["position"] = jsonMatrix(p.pose.translation());
  json["zyz"] = eulerJson(p.zyz, "phi", "theta", "psi");
  json["rpy"] = eulerJson(p.rpy, "roll", "pitch", "yaw");
  Json axis_angle{
      {"axis", jsonMatrix(p.axis_angle.axis)}, {"angle", p.axis_angle.angle}, {"singular", p.axis_angle.singular}};
  if (p.axis_angle.singular) axis_angle["note"] = p.axis_angle.note;
  json["axis_angle"] = std::move(axis_angle);
  const Eigen::Quaterniond& quat = p.quaternion;
  json["quaternion"] = {{"w", quat.w()}, {"x", quat.x()}, {"y", quat.y()}, {"z", quat.z()}};
}

Json analyticalJson(const AnalyticalJacobian& JA) {
  Json entry{{"defined", JA.defined}};
  if (JA.defined)
    entry["J"] = jsonMatrix(JA.J);
  else
    entry["reason"] = JA.reason;
  return entry;
}

/// The robot, the configuration, and "warning: d3 = 2 m is outside its limits [0.25, 1] m" per joint.
void printConfiguration(std::ostream& out, const Robot& robot, const ConfigurationReport& at) {
  out << describeRobot(robot) << '\n' << "q: " << describeConfiguration(robot, at.q) << '\n';
  for (const int i : at.outside_limits) {
    const Joint& j = robot.joints()[i];
    const double shown = j.isRevolute() ? radToDeg(1.0) : 1.0;
    const char* unit = j.isRevolute() ? "deg" : "m";
    out << "warning: " << j.name << " = " << numberText(at.q[i] * shown) << ' ' << unit << " is outside its limits ["
        << numberText(j.lower * shown) << ", " << numberText(j.upper * shown) << "] " << unit << '\n';
  }
}

void printAnalytical(std::ostream& out, const AnalyticalJacobian& JA, EulerConvention convention) {
  const bool zyz = convention == EulerConvention::Zyz;
  out << "Analytical Jacobian (" << (zyz ? "ZYZ" : "roll-pitch-yaw") << "): ";
  if (!JA.defined) {
    out << JA.reason << '\n';
    return;
  }
  out << "rows x, y, z, " << (zyz ? "phi, theta, psi" : "roll, pitch, yaw") << " rates\n";
  printMatrix(out, JA.J, "  ",
              zyz ? std::vector<std::string>{"    x", "    y", "    z", "  phi", "theta", "  psi"}
                  : std::vector<std::string>{"    x", "    y", "    z", " roll", "pitch", "  yaw"});
}

}  // namespace

ConfigurationReport::ConfigurationReport(const Robot& robot, Eigen::VectorXd q_) : q(std::move(q_)) {
  for (int i = 0; i < robot.dof(); ++i)
    if (!robot.joints()[i].withinLimits(q[i])) outside_limits.push_back(i);
}

PoseReport::PoseReport(const Eigen::Isometry3d& pose_)
    : pose(pose_),
      zyz(zyzFromRotation(pose_.linear())),
      rpy(rpyFromRotation(pose_.linear())),
      axis_angle(axisAngleFromRotation(pose_.linear())),
      quaternion(quaternionFromRotation(pose_.linear())) {}

FkReport::FkReport(const Robot& robot, const Eigen::VectorXd& q, bool with_frames)
    : at(robot, q), tool(forwardKinematics(robot, q)) {
  if (with_frames) frames = linkFrames(robot, q).link;
}

JacobianReport::JacobianReport(const Robot& robot, const Eigen::VectorXd& q)
    : at(robot, q),
      base(geometricJacobian(robot, q)),
      tool(toolJacobian(robot, q)),
      zyz(analyticalJacobian(robot, q, EulerConvention::Zyz)),
      rpy(analyticalJacobian(robot, q, EulerConvention::Rpy)),
      full(analyzeJacobian(base)),
      position(analyzeJacobian(base.topRows<3>())),
      ellipsoid(velocityEllipsoid(base.topRows<3>())),
      singular(full.rank < std::min<int>(6, robot.dof())) {}

Json robotJson(const Robot& robot) {
  Json joints = Json::array();
  for (const Joint& j : robot.joints()) joints.push_back(j.name);
  return {{"robot", robot.name()}, {"units", {{"length", "m"}, {"angle", "rad"}}}, {"joints", std::move(joints)}};
}

Json toJson(const Robot& robot, const FkReport& report) {
  Json json = configurationJson(robot, report.at);
  addPoseJson(json, report.tool);
  if (!report.frames.empty()) {
    Json& listed = json["frames"] = Json::array();
    for (const Eigen::Isometry3d& frame : report.frames) listed.push_back(jsonMatrix(frame.matrix()));
  }
  return json;
}

Json toJson(const Robot& robot, const JacobianReport& r) {
  Json json = configurationJson(robot, r.at);
  json["J_base"] = jsonMatrix(r.base);
  json["J_tool"] = jsonMatrix(r.tool);
  json["analytical"] = {{"zyz", analyticalJson(r.zyz)}, {"rpy", analyticalJson(r.rpy)}};
  json["singular_values"] = jsonMatrix(r.full.singular_values);
  json["rank"] = r.full.rank;
  json["condition_number"] = r.full.condition_number;
  json["manipulability"] = r.full.manipulability;
  json["singular"] = r.singular;
  json["position_part"] = {{"singular_values", jsonMatrix(r.position.singular_values)},
                           {"manipulability", r.position.manipulability},
                           {"ellipsoid_axes", jsonMatrix(r.ellipsoid.axes)},
                           {"ellipsoid_radii", jsonMatrix(r.ellipsoid.radii)}};
  return json;
}

void printPose(std::ostream& out, const PoseReport& r) {
  const Eigen::Vector3d p = r.pose.translation();
  out << "Tool pose base_T_tool:\n";
  printMatrix(out, r.pose.matrix());
  out << "Position [m]: x = " << fixed(p.x(), 0) << ", y = " << fixed(p.y(), 0) << ", z = " << fixed(p.z(), 0) << '\n';
  out << "ZYZ Euler: phi = " << deg(r.zyz.first) << ", theta = " << deg(r.zyz.second) << ", psi = " << deg(r.zyz.third)
      << '\n';
  if (r.zyz.singular) out << "  note: " << r.zyz.note << '\n';
  out << "Roll-pitch-yaw (R = Rz(yaw) Ry(pitch) Rx(roll)): roll = " << deg(r.rpy.first)
      << ", pitch = " << deg(r.rpy.second) << ", yaw = " << deg(r.rpy.third) << '\n';
  if (r.rpy.singular) out << "  note: " << r.rpy.note << '\n';
  const AxisAngle& aa = r.axis_angle;
  out << "Axis-angle: angle = " << deg(aa.angle) << " about [" << fixed(aa.axis.x(), 0) << ", " << fixed(aa.axis.y(), 0)
      << ", " << fixed(aa.axis.z(), 0) << "]\n";
  if (aa.singular) out << "  note: " << aa.note << '\n';
  const Eigen::Quaterniond& quat = r.quaternion;
  out << "Quaternion (w, x, y, z): " << fixed(quat.w(), 0) << ", " << fixed(quat.x(), 0) << ", " << fixed(quat.y(), 0)
      << ", " << fixed(quat.z(), 0) << "  (w >= 0; -q is the same rotation)\n";
}

void printReport(std::ostream& out, const Robot& robot, const FkReport& report) {
  printConfiguration(out, robot, report.at);
  printPose(out, report.tool);
  for (std::size_t i = 0; i < report.frames.size(); ++i) {
    out << "Frame " << i << (i == 0 ? " (base_T_frame0)" : "") << ":\n";
    printMatrix(out, report.frames[i].matrix(), "  ");
  }
}

void printJacobian(std::ostream& out, const Robot& robot, const JacobianReport& r) {
  out << "Geometric Jacobian J_base (rows: linear velocity, angular velocity in the base frame; columns: ";
  for (int i = 0; i < robot.dof(); ++i) out << (i ? ", " : "") << robot.joints()[i].name;
  out << "):\n";
  printMatrix(out, r.base, "  ", kTaskRowLabels);
  out << "Geometric Jacobian J_tool (the same velocities in the tool frame):\n";
  printMatrix(out, r.tool, "  ", kTaskRowLabels);
  printAnalytical(out, r.zyz, EulerConvention::Zyz);
  printAnalytical(out, r.rpy, EulerConvention::Rpy);
  out << "Singular values of J_base: " << r.full.singular_values.transpose() << '\n';
  out << "Rank " << r.full.rank << " of " << std::min<int>(6, robot.dof()) << ", condition number "
      << (std::isfinite(r.full.condition_number) ? std::to_string(r.full.condition_number) : std::string("infinite"))
      << ", manipulability " << r.full.manipulability << '\n';
  if (r.singular)
    out << "  warning: kinematic singularity: J_base loses rank, some tool motions need infinite joint rates\n";
  out << "Position part J_v: singular values " << r.position.singular_values.transpose() << ", manipulability "
      << r.position.manipulability << '\n';
  out << "Velocity ellipsoid (unit joint-rate sphere): semi-axes " << r.ellipsoid.radii.transpose() << " m/s along\n";
  printMatrix(out, r.ellipsoid.axes, "  ");
}

void printReport(std::ostream& out, const Robot& robot, const JacobianReport& report) {
  printConfiguration(out, robot, report.at);
  printJacobian(out, robot, report);
}

}  // namespace kinelab
