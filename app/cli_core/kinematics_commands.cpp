// The command-line front end's kinematics commands.
#include "kinematics_commands.hpp"

#include <cmath>
#include <sstream>

#include "angles.hpp"
#include "forward_kinematics.hpp"
#include "jacobian.hpp"
#include "json_writer.hpp"
#include "robot_argument.hpp"
#include "numerical_ik.hpp"
#include "orientation.hpp"
#include "robot_library.hpp"
#include "scara_ik.hpp"
#include "text_report.hpp"

namespace kinelab {
namespace {

const std::vector<std::string> kTaskRowLabels{"vx", "vy", "vz", "wx", "wy", "wz"};

/// Joint values from positional arguments first..first+dof; degrees for revolute joints with --deg.
Eigen::VectorXd readConfiguration(const CommandLine& line, const Robot& robot, std::size_t first) {
  const std::size_t given = line.positional.size() - first;
  if (given != static_cast<std::size_t>(robot.dof()))
    throw UsageError(robot.name() + " has " + std::to_string(robot.dof()) + " joints; " + std::to_string(given) +
                     " joint values given");
  Eigen::VectorXd q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.joints()[i];
    q[i] = j.isRevolute() ? line.number(first + i, "joint " + j.name, ranges::kAngle, line.flag("deg") ? degToRad(1.0) : 1.0)
                          : line.number(first + i, "joint " + j.name, ranges::kLength);
  }
  return q;
}

/// The joints whose given value lies outside their limits: FK and the Jacobian are still
/// evaluated there (a class may ask what happens), but the output says so.
std::vector<int> jointsOutsideLimits(const Robot& robot, const Eigen::VectorXd& q) {
  std::vector<int> outside;
  for (int i = 0; i < robot.dof(); ++i)
    if (!robot.joints()[i].withinLimits(q[i])) outside.push_back(i);
  return outside;
}

/// "warning: d3 = 2 m is outside its limits [0.25, 1] m" per joint, for the text output.
void printLimitWarnings(std::ostream& out, const Robot& robot, const Eigen::VectorXd& q) {
  for (const int i : jointsOutsideLimits(robot, q)) {
    const Joint& j = robot.joints()[i];
    const double shown = j.isRevolute() ? radToDeg(1.0) : 1.0;
    const char* unit = j.isRevolute() ? "deg" : "m";
    out << "warning: " << j.name << " = " << numberText(q[i] * shown) << ' ' << unit << " is outside its limits ["
        << numberText(j.lower * shown) << ", " << numberText(j.upper * shown) << "] " << unit << '\n';
  }
}

/// The same for --json: "outside_limits": [{"joint", "value", "lower", "upper"}] in SI units.
void writeLimitWarnings(JsonWriter& json, const Robot& robot, const Eigen::VectorXd& q) {
  json.key("outside_limits").beginArray();
  for (const int i : jointsOutsideLimits(robot, q)) {
    const Joint& j = robot.joints()[i];
    json.beginObject().key("joint").value(j.name).key("value").value(q[i]).key("lower").value(j.lower);
    json.key("upper").value(j.upper).endObject();
  }
  json.endArray();
}

void writeEuler(JsonWriter& json, const EulerAngles& e, const char* a, const char* b, const char* c) {
  json.beginObject().key(a).value(e.first).key(b).value(e.second).key(c).value(e.third).key("singular").value(e.singular);
  if (e.singular) json.key("note").value(e.note);
  json.endObject();
}

void writePoseJson(JsonWriter& json, const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d R = pose.linear();
  json.key("pose").value(Eigen::MatrixXd(pose.matrix()));
  json.key("position").value(Eigen::MatrixXd(pose.translation()));
  json.key("zyz");
  writeEuler(json, zyzFromRotation(R), "phi", "theta", "psi");
  json.key("rpy");
  writeEuler(json, rpyFromRotation(R), "roll", "pitch", "yaw");
  const AxisAngle aa = axisAngleFromRotation(R);
  json.key("axis_angle").beginObject().key("axis").value(Eigen::MatrixXd(aa.axis)).key("angle").value(aa.angle);
  json.key("singular").value(aa.singular);
  if (aa.singular) json.key("note").value(aa.note);
  json.endObject();
  const Eigen::Quaterniond quat = quaternionFromRotation(R);
  json.key("quaternion").beginObject().key("w").value(quat.w()).key("x").value(quat.x()).key("y").value(quat.y());
  json.key("z").value(quat.z()).endObject();
}

void beginRobotJson(JsonWriter& json, const Robot& robot) {
  json.beginObject();
  json.key("robot").value(robot.name());
  json.key("units").beginObject().key("length").value("m").key("angle").value("rad").endObject();
  json.key("joints").beginArray();
  for (const Joint& j : robot.joints()) json.value(j.name);
  json.endArray();
}

std::string violatedJoints(const Robot& robot, unsigned mask) {
  std::string list;
  for (int i = 0; i < robot.dof(); ++i)
    if (mask & (1u << i)) list += (list.empty() ? "" : ", ") + robot.joints()[i].name;
  return list;
}

void printJacobianReport(std::ostream& out, const Robot& robot, const Eigen::VectorXd& q) {
  const Matrix6Xd J = geometricJacobian(robot, q);
  out << "Geometric Jacobian J_base (rows: linear velocity, angular velocity in the base frame; columns: ";
  for (int i = 0; i < robot.dof(); ++i) out << (i ? ", " : "") << robot.joints()[i].name;
  out << "):\n";
  printMatrix(out, J, "  ", kTaskRowLabels);
  out << "Geometric Jacobian J_tool (the same velocities in the tool frame):\n";
  printMatrix(out, toolJacobian(robot, q), "  ", kTaskRowLabels);
  for (const EulerConvention convention : {EulerConvention::Zyz, EulerConvention::Rpy}) {
    const bool zyz = convention == EulerConvention::Zyz;
    const AnalyticalJacobian JA = analyticalJacobian(robot, q, convention);
    out << "Analytical Jacobian (" << (zyz ? "ZYZ" : "roll-pitch-yaw") << "): ";
    if (!JA.defined) {
      out << JA.reason << '\n';
      continue;
    }
    out << "rows x, y, z, " << (zyz ? "phi, theta, psi" : "roll, pitch, yaw") << " rates\n";
    printMatrix(out, JA.J, "  ", zyz ? std::vector<std::string>{"    x", "    y", "    z", "  phi", "theta", "  psi"}
                                    : std::vector<std::string>{"    x", "    y", "    z", " roll", "pitch", "  yaw"});
  }
  const JacobianAnalysis a = analyzeJacobian(J);
  out << "Singular values of J_base: " << a.singular_values.transpose() << '\n';
  out << "Rank " << a.rank << " of " << std::min<int>(6, robot.dof()) << ", condition number "
      << (std::isfinite(a.condition_number) ? std::to_string(a.condition_number) : std::string("infinite"))
      << ", manipulability " << a.manipulability << '\n';
  if (a.rank < std::min<int>(6, robot.dof()))
    out << "  warning: kinematic singularity: J_base loses rank, some tool motions need infinite joint rates\n";
  const Eigen::MatrixXd Jv = J.topRows<3>();
  const JacobianAnalysis av = analyzeJacobian(Jv);
  const VelocityEllipsoid ellipsoid = velocityEllipsoid(Jv);
  out << "Position part J_v: singular values " << av.singular_values.transpose() << ", manipulability "
      << av.manipulability << '\n';
  out << "Velocity ellipsoid (unit joint-rate sphere): semi-axes " << ellipsoid.radii.transpose() << " m/s along\n";
  printMatrix(out, ellipsoid.axes, "  ");
}

void writeJacobianJson(JsonWriter& json, const Robot& robot, const Eigen::VectorXd& q) {
  const Matrix6Xd J = geometricJacobian(robot, q);
  json.key("J_base").value(Eigen::MatrixXd(J));
  json.key("J_tool").value(Eigen::MatrixXd(toolJacobian(robot, q)));
  json.key("analytical").beginObject();
  for (const EulerConvention convention : {EulerConvention::Zyz, EulerConvention::Rpy}) {
    const AnalyticalJacobian JA = analyticalJacobian(robot, q, convention);
    json.key(convention == EulerConvention::Zyz ? "zyz" : "rpy").beginObject().key("defined").value(JA.defined);
    if (JA.defined) json.key("J").value(Eigen::MatrixXd(JA.J));
    else json.key("reason").value(JA.reason);
    json.endObject();
  }
  json.endObject();
  const JacobianAnalysis a = analyzeJacobian(J);
  json.key("singular_values").value(Eigen::MatrixXd(a.singular_values));
  json.key("rank").value(a.rank);
  json.key("condition_number").value(a.condition_number);
  json.key("manipulability").value(a.manipulability);
  json.key("singular").value(a.rank < std::min<int>(6, robot.dof()));
  const Eigen::MatrixXd Jv = J.topRows<3>();
  const JacobianAnalysis av = analyzeJacobian(Jv);
  const VelocityEllipsoid e = velocityEllipsoid(Jv);
  json.key("position_part").beginObject().key("singular_values").value(Eigen::MatrixXd(av.singular_values));
  json.key("manipulability").value(av.manipulability);
  json.key("ellipsoid_axes").value(Eigen::MatrixXd(e.axes)).key("ellipsoid_radii").value(Eigen::MatrixXd(e.radii));
  json.endObject();
}

}  // namespace

int runFk(const CommandLine& line, std::ostream& out) {
  line.allowOnly(withUrdfOptions({"deg", "json", "frames"}));
  const Robot robot = robotArgument(line);
  const Eigen::VectorXd q = readConfiguration(line, robot, 1);
  const Eigen::Isometry3d pose = forwardKinematics(robot, q);
  const FrameSet frames = linkFrames(robot, q);
  if (line.flag("json")) {
    JsonWriter json;
    beginRobotJson(json, robot);
    json.key("q").value(Eigen::MatrixXd(q));
    writeLimitWarnings(json, robot, q);
    writePoseJson(json, pose);
    if (line.flag("frames")) {
      json.key("frames").beginArray();
      for (std::size_t i = 0; i < frames.link.size(); ++i) json.value(Eigen::MatrixXd(frames.link[i].matrix()));
      json.endArray();
    }
    json.endObject();
    out << json.str() << '\n';
    return 0;
  }
  out << describeRobot(robot) << '\n' << "q: " << describeConfiguration(robot, q) << '\n';
  printLimitWarnings(out, robot, q);
  printPose(out, pose);
  if (line.flag("frames")) {
    for (std::size_t i = 0; i < frames.link.size(); ++i) {
      out << "Frame " << i << (i == 0 ? " (base_T_frame0)" : "") << ":\n";
      printMatrix(out, frames.link[i].matrix(), "  ");
    }
  }
  return 0;
}

int runJacobian(const CommandLine& line, std::ostream& out) {
  line.allowOnly(withUrdfOptions({"deg", "json"}));
  const Robot robot = robotArgument(line);
  const Eigen::VectorXd q = readConfiguration(line, robot, 1);
  if (line.flag("json")) {
    JsonWriter json;
    beginRobotJson(json, robot);
    json.key("q").value(Eigen::MatrixXd(q));
    writeLimitWarnings(json, robot, q);
    writeJacobianJson(json, robot, q);
    json.endObject();
    out << json.str() << '\n';
    return 0;
  }
  out << describeRobot(robot) << '\n' << "q: " << describeConfiguration(robot, q) << '\n';
  printLimitWarnings(out, robot, q);
  printJacobianReport(out, robot, q);
  return 0;
}

IkRequest parseIkRequest(const CommandLine& line) {
  line.allowOnly(withUrdfOptions({"deg", "json", "numerical", "max-iter"}));
  IkRequest r(robotArgument(line));
  const std::size_t values = line.positional.size() - 1;
  r.scara = ScaraGeometry::fromRobot(r.robot, &r.not_scara);
  const std::size_t orientation_values = r.scara ? 1 : 3;
  if (values != 3 && values != 3 + orientation_values)
    throw UsageError("ik " + r.robot.name() + " takes x y z" +
                     (r.scara ? std::string(" [tool angle phi]") : std::string(" [roll pitch yaw]")) + " (" +
                     std::to_string(values) + " values given)");
  const double angle_unit = line.flag("deg") ? degToRad(1.0) : 1.0;
  r.position = Eigen::Vector3d(line.number(1, "x", ranges::kLength), line.number(2, "y", ranges::kLength),
                               line.number(3, "z", ranges::kLength));
  for (std::size_t k = 0; k + 3 < values; ++k) r.orientation.push_back(line.number(4 + k, "orientation", ranges::kAngle, angle_unit));
  // Checked whichever solver answers, so that a bad value is never silently ignored.
  r.max_iterations = static_cast<int>(line.countOption("max-iter", r.max_iterations, ranges::kIkIterations));
  if (!r.scara) r.wrist = SphericalWristGeometry::fromRobot(r.robot);
  // The spherical wrist's closed form needs the whole pose; with the position alone the numerical solver answers.
  r.numerical = line.flag("numerical") || !(r.scara || (r.wrist && r.orientation.size() == 3));
  r.json = line.flag("json");
  return r;
}

namespace {

/// What the chosen solver found.
struct IkAnswer {
  std::optional<ScaraIkResult> closed_form;
  std::optional<WristIkResult> wrist;
  std::optional<NumericalIkResult> numerical;
  IkStatus status() const { return closed_form ? closed_form->status : wrist ? wrist->status : numerical->status; }
  bool solved() const { return status() == IkStatus::Solved; }
  const std::string& reason() const { return closed_form ? closed_form->reason : wrist ? wrist->reason : numerical->reason; }
};

/// The numerical solver's target and task mask: the full pose, the SCARA's tool angle with the
/// tool pointing as at home (--numerical on a SCARA), or the position alone.
Eigen::Isometry3d numericalTarget(const IkRequest& r, NumericalIkOptions& options) {
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = r.position;
  if (r.orientation.size() == 3) {
    target.linear() = rotationFromRpy(r.orientation[0], r.orientation[1], r.orientation[2]);
  } else if (r.orientation.size() == 1) {
    const Eigen::Isometry3d home = forwardKinematics(r.robot, Eigen::VectorXd::Zero(r.robot.dof()));
    target.linear() = Eigen::AngleAxisd(r.orientation[0] - toolHeading(home.linear()), Eigen::Vector3d::UnitZ()) * home.linear();
    options.mask = {true, true, true, false, false, true};
  } else {
    options.mask = kPositionOnly;
  }
  return target;
}

IkAnswer solveRequest(const IkRequest& r) {
  IkAnswer answer;
  if (r.numerical) {
    NumericalIkOptions options;
    options.max_iterations = r.max_iterations;
    const Eigen::Isometry3d target = numericalTarget(r, options);
    answer.numerical = solveIkNumerical(r.robot, target, options);
  } else if (r.scara) {
    ScaraTarget target{r.position, {}};
    if (!r.orientation.empty()) target.heading = r.orientation[0];
    answer.closed_form = solveScaraIk(r.robot, *r.scara, target);
  } else {
    NumericalIkOptions unused;
    answer.wrist = solveSphericalWristIk(r.robot, *r.wrist, numericalTarget(r, unused));
  }
  return answer;
}

const char* elbowName(Elbow elbow) { return elbow == Elbow::Negative ? "q2<0" : "q2>=0"; }

/// A closed-form solver's answer: the status, the reason, and every solution with its limits
/// verdict, the joints it breaks, and what `label` names its branch ("elbow" or "branch").
template <class Result, class Label>
void writeClosedFormJson(const IkRequest& r, const Result& result, const char* solver, const char* label_key, Label&& label,
                         JsonWriter& json) {
  json.key("solver").value(solver).key("status").value(ikStatusName(result.status));
  if (result.status != IkStatus::Solved) json.key("reason").value(result.reason);
  json.key("solutions").beginArray();
  for (int k = 0; k < result.count; ++k) {
    const auto& s = result.solutions[k];
    json.beginObject().key("q").value(Eigen::MatrixXd(Eigen::VectorXd(s.q))).key("within_limits").value(s.within_limits);
    json.key(label_key).value(label(s));
    json.key("violated").beginArray();
    for (int i = 0; i < r.robot.dof(); ++i)
      if (s.violated_joints & (1u << i)) json.value(r.robot.joints()[i].name);
    json.endArray().endObject();
  }
  json.endArray();
}

void writeNumericalJson(const NumericalIkResult& result, JsonWriter& json) {
  const bool solved = result.status == IkStatus::Solved;
  json.key("solver").value("numerical (damped least squares)").key("status").value(ikStatusName(result.status));
  if (!solved) json.key("reason").value(result.reason);
  json.key("iterations").value(result.iterations).key("attempts").value(result.attempts);
  json.key("residual").value(result.residual);
  json.key("solutions").beginArray();
  if (solved) json.beginObject().key("q").value(Eigen::MatrixXd(result.q)).key("within_limits").value(true).endObject();
  json.endArray();
}

std::string ikJson(const IkRequest& r, const IkAnswer& answer) {
  JsonWriter json;
  beginRobotJson(json, r.robot);
  json.key("target").beginObject().key("position").value(Eigen::MatrixXd(r.position));
  if (!r.orientation.empty()) {
    json.key(r.scara ? "tool_angle" : "rpy").beginArray();
    for (double v : r.orientation) json.value(v);
    json.endArray();
  }
  json.endObject();
  if (answer.closed_form)
    writeClosedFormJson(r, *answer.closed_form, "closed-form SCARA", "elbow", [](const ScaraSolution& s) { return elbowName(s.elbow); }, json);
  else if (answer.wrist)
    writeClosedFormJson(r, *answer.wrist, "closed-form spherical wrist", "branch", [](const WristIkSolution& s) { return s.name(); }, json);
  else writeNumericalJson(*answer.numerical, json);
  json.endObject();
  return json.str() + "\n";
}

void writeClosedFormText(const IkRequest& r, const ScaraIkResult& result, std::ostream& text) {
  text << "Closed-form SCARA IK: " << ikStatusName(result.status) << ", " << result.count << " solution(s)"
       << (r.orientation.empty() ? " (tool angle not given: q4 free, set to 0)" : "") << '\n';
  for (int k = 0; k < result.count; ++k) {
    const ScaraSolution& s = result.solutions[k];
    text << "  [" << (s.within_limits ? "within limits" : "OUTSIDE limits: " + violatedJoints(r.robot, s.violated_joints))
         << "] elbow " << (s.elbow == Elbow::Negative ? "q2 < 0" : "q2 >= 0") << ": " << describeConfiguration(r.robot, Eigen::VectorXd(s.q))
         << '\n';
  }
  if (result.truncated) text << "  (more solutions exist: list truncated)\n";
}

void writeWristText(const IkRequest& r, const WristIkResult& result, std::ostream& text) {
  text << "Closed-form IK (spherical wrist, Pieper's case): " << ikStatusName(result.status) << ", " << result.count << " solution(s)\n";
  for (int k = 0; k < result.count; ++k) {
    const WristIkSolution& s = result.solutions[k];
    text << "  [" << (s.within_limits ? "within limits" : "OUTSIDE limits: " + violatedJoints(r.robot, s.violated_joints)) << "] "
         << s.name() << ": " << describeConfiguration(r.robot, Eigen::VectorXd(s.q)) << '\n';
  }
  if (result.status != IkStatus::Solved) text << "  " << result.reason << '\n';
}

void writeNumericalText(const IkRequest& r, const NumericalIkResult& result, std::ostream& text) {
  text << "Numerical IK (" << (r.orientation.empty() ? "position only" : "position and orientation")
       << "): " << ikStatusName(result.status) << " after " << result.iterations << " iterations (" << result.attempts
       << " start(s)), residual " << result.residual << '\n';
  if (result.status == IkStatus::Solved) text << "  [within limits] " << describeConfiguration(r.robot, result.q) << '\n';
  if (r.wrist) text << "  (one solution; give roll pitch yaw for every closed-form branch)\n";
  else if (!r.scara) text << "  (one solution; " << r.not_scara << ")\n";
}

std::string ikText(const IkRequest& r, const IkAnswer& answer) {
  std::ostringstream text;
  text << describeRobot(r.robot) << '\n';
  if (answer.closed_form) writeClosedFormText(r, *answer.closed_form, text);
  else if (answer.wrist) writeWristText(r, *answer.wrist, text);
  else writeNumericalText(r, *answer.numerical, text);
  return text.str();
}

}  // namespace

int runIk(const CommandLine& line, std::ostream& out, std::ostream& err) {
  const IkRequest r = parseIkRequest(line);
  const IkAnswer answer = solveRequest(r);
  out << (r.json ? ikJson(r, answer) : ikText(r, answer));
  if (!answer.solved()) {
    err << "kinelab: ik: no solution: " << answer.reason() << '\n';
    return 1;
  }
  return 0;
}

int runPresets(const CommandLine& line, std::ostream& out) {
  line.allowOnly({"json"});
  JsonWriter json;
  json.beginArray();
  for (const std::string& name : presetNames()) {
    const Robot robot = loadRobot(name);
    if (line.flag("json")) json.beginObject().key("name").value(name).key("source").value(robot.source()).endObject();
    else out << describeRobot(robot) << "\n    source: " << robot.source() << '\n';
  }
  json.endArray();
  if (line.flag("json")) out << json.str() << '\n';
  return 0;
}

int runDemo(const CommandLine& line, std::ostream& out) {
  line.allowOnly({});
  const Robot robot = loadRobot(kDefaultRobot);
  Eigen::VectorXd q(4);
  q << degToRad(30.0), degToRad(-60.0), 0.5, degToRad(10.0);
  out << "Kinelab - " << describeRobot(robot) << "\nsource: " << robot.source() << "\n\n";
  out << "Forward kinematics at q: " << describeConfiguration(robot, q) << '\n';
  const Eigen::Isometry3d pose = forwardKinematics(robot, q);
  printPose(out, pose);
  out << '\n';
  printJacobianReport(out, robot, q);
  out << "\nInverse kinematics of that pose (closed form, every solution):\n";
  const ScaraIkResult ik = solveScaraIk(robot, *ScaraGeometry::fromRobot(robot),
                                        ScaraTarget{pose.translation(), toolHeading(pose.linear())});
  for (int k = 0; k < ik.count; ++k) {
    const ScaraSolution& s = ik.solutions[k];
    out << "  [" << (s.within_limits ? "within limits" : "OUTSIDE limits: " + violatedJoints(robot, s.violated_joints))
        << "] " << describeConfiguration(robot, s.q) << '\n';
  }
  out << "\nTry: kinelab fk seed-scara 0 0 0.5 0, kinelab ik seed-scara 0.6 0.5 0.5, kinelab --help\n";
  return 0;
}

}  // namespace kinelab
