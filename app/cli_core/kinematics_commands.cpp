// The command-line front end's kinematics commands.
#include "kinematics_commands.hpp"

#include <cmath>
#include <sstream>

#include "angles.hpp"
#include "forward_kinematics.hpp"
#include "kinematics_reports.hpp"
#include "robot_argument.hpp"
#include "numerical_ik.hpp"
#include "orientation.hpp"
#include "robot_library.hpp"
#include "scara_ik.hpp"
#include "text_report.hpp"

namespace kinelab {
namespace {

/// Joint values from positional arguments first..first+dof; degrees for revolute joints with --deg.
Eigen::VectorXd readConfiguration(const CommandLine& line, const Robot& robot, std::size_t first) {
  const std::size_t given = line.positional.size() - first;
  if (given != static_cast<std::size_t>(robot.dof()))
    throw UsageError(robot.name() + " has " + std::to_string(robot.dof()) + " joints; " + std::to_string(given) +
                     " joint values given");
  Eigen::VectorXd q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.joints()[i];
    q[i] = j.isRevolute()
               ? line.number(first + i, "joint " + j.name, ranges::kAngle, line.flag("deg") ? degToRad(1.0) : 1.0)
               : line.number(first + i, "joint " + j.name, ranges::kLength);
  }
  return q;
}

std::string violatedJoints(const Robot& robot, unsigned mask) {
  std::string list;
  for (int i = 0; i < robot.dof(); ++i)
    if (mask & (1u << i)) list += (list.empty() ? "" : ", ") + robot.joints()[i].name;
  return list;
}

}  // namespace

namespace {
/// `kinelab help fk`, kept beside the options it describes (a CLI test checks it names every one).
constexpr const char* kFkHelp = R"(kinelab fk ROBOT q1 ... qn [--deg] [--json] [--frames]
  Tool pose base_T_tool at the joint values: the 4x4 matrix, position, ZYZ Euler angles,
  roll-pitch-yaw, axis-angle and quaternion, each with its representation singularity explained.
  --frames  also every link frame (frame 0 = base).
  --tip LINK  a URDF ROBOT's chain ends at LINK;  --package-path DIR[:DIR]  where to find its package:// meshes.
  Example: kinelab fk seed-scara 0 0 0.5 0
)";
}  // namespace

int runFk(const CommandLine& line, std::ostream& out) {
  line.allowOnly(withUrdfOptions({"deg", "json", "frames"}));
  const Robot robot = robotArgument(line);
  const FkReport report(robot, readConfiguration(line, robot, 1), line.flag("frames"));
  if (line.flag("json"))
    out << jsonText(toJson(robot, report)) << '\n';
  else
    printReport(out, robot, report);
  return 0;
}

namespace {
/// `kinelab help jacobian`, kept beside the options it describes (a CLI test checks it names every one).
constexpr const char* kJacobianHelp = R"(kinelab jacobian ROBOT q1 ... qn [--deg] [--json]
  Geometric Jacobian in the base and the tool frame, analytical Jacobians for ZYZ and roll-pitch-yaw
  (or why they are undefined), singular values, rank, condition number, manipulability, and the
  velocity ellipsoid of the position part.
  --tip LINK  a URDF ROBOT's chain ends at LINK;  --package-path DIR[:DIR]  where to find its package:// meshes.
  Example: kinelab jacobian puma560 0 45 -90 0 30 0 --deg
)";
}  // namespace

int runJacobian(const CommandLine& line, std::ostream& out) {
  line.allowOnly(withUrdfOptions({"deg", "json"}));
  const Robot robot = robotArgument(line);
  const JacobianReport report(robot, readConfiguration(line, robot, 1));
  if (line.flag("json"))
    out << jsonText(toJson(robot, report)) << '\n';
  else
    printReport(out, robot, report);
  return 0;
}

namespace {
/// `kinelab help ik`, kept beside the options it describes (a CLI test checks it names every one).
constexpr const char* kIkHelp = R"(kinelab ik ROBOT x y z [orientation] [--deg] [--json] [--numerical] [--max-iter N]
  Joint values that put the tool at (x, y, z) m in the base frame.
  SCARA-shaped robots (R R P R, vertical axes): orientation is the tool angle phi about z; the
  closed form lists every solution (both elbows, each wrapping of the angles within the limits),
  each marked within or outside the joint limits. Other robots: orientation is roll pitch yaw
  (R = Rz(yaw) Ry(pitch) Rx(roll)); numerical damped least squares within the joint limits.
  Without an orientation only the position is solved.
  --numerical  use the numerical solver on a SCARA too.   --max-iter N  iteration cap (default 1000, 1 to 100000).
  Exits with status 1 and the reason when there is no solution within the joint limits.
  --tip LINK  a URDF ROBOT's chain ends at LINK;  --package-path DIR[:DIR]  where to find its package:// meshes.
  Example: kinelab ik seed-scara 0.6 0.5 0.5 --json
)";
}  // namespace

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
  for (std::size_t k = 0; k + 3 < values; ++k)
    r.orientation.push_back(line.number(4 + k, "orientation", ranges::kAngle, angle_unit));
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
  const std::string& reason() const {
    return closed_form ? closed_form->reason : wrist ? wrist->reason : numerical->reason;
  }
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
    target.linear() =
        Eigen::AngleAxisd(r.orientation[0] - toolHeading(home.linear()), Eigen::Vector3d::UnitZ()) * home.linear();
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
void addClosedFormJson(const IkRequest& r, const Result& result, const char* solver, const char* label_key,
                       Label&& label, Json& json) {
  json["solver"] = solver;
  json["status"] = ikStatusName(result.status);
  if (result.status != IkStatus::Solved) json["reason"] = result.reason;
  Json& solutions = json["solutions"] = Json::array();
  for (int k = 0; k < result.count; ++k) {
    const auto& s = result.solutions[k];
    Json violated = Json::array();
    for (int i = 0; i < r.robot.dof(); ++i)
      if (s.violated_joints & (1u << i)) violated.push_back(r.robot.joints()[i].name);
    solutions.push_back({{"q", jsonMatrix(Eigen::VectorXd(s.q))},
                         {"within_limits", s.within_limits},
                         {label_key, label(s)},
                         {"violated", std::move(violated)}});
  }
}

void addNumericalJson(const NumericalIkResult& result, Json& json) {
  const bool solved = result.status == IkStatus::Solved;
  json["solver"] = "numerical (damped least squares)";
  json["status"] = ikStatusName(result.status);
  if (!solved) json["reason"] = result.reason;
  json["iterations"] = result.iterations;
  json["attempts"] = result.attempts;
  json["residual"] = result.residual;
  Json& solutions = json["solutions"] = Json::array();
  if (solved) solutions.push_back({{"q", jsonMatrix(result.q)}, {"within_limits", true}});
}

std::string ikJson(const IkRequest& r, const IkAnswer& answer) {
  Json json = robotJson(r.robot);
  Json target{{"position", jsonMatrix(r.position)}};
  if (!r.orientation.empty()) target[r.scara ? "tool_angle" : "rpy"] = r.orientation;
  json["target"] = std::move(target);
  if (answer.closed_form)
    addClosedFormJson(
        r, *answer.closed_form, "closed-form SCARA", "elbow", [](const ScaraSolution& s) { return elbowName(s.elbow); },
        json);
  else if (answer.wrist)
    addClosedFormJson(
        r, *answer.wrist, "closed-form spherical wrist", "branch", [](const WristIkSolution& s) { return s.name(); },
        json);
  else
    addNumericalJson(*answer.numerical, json);
  return jsonText(json) + "\n";
}

void writeClosedFormText(const IkRequest& r, const ScaraIkResult& result, std::ostream& text) {
  text << "Closed-form SCARA IK: " << ikStatusName(result.status) << ", " << result.count << " solution(s)"
       << (r.orientation.empty() ? " (tool angle not given: q4 free, set to 0)" : "") << '\n';
  for (int k = 0; k < result.count; ++k) {
    const ScaraSolution& s = result.solutions[k];
    text << "  ["
         << (s.within_limits ? "within limits" : "OUTSIDE limits: " + violatedJoints(r.robot, s.violated_joints))
         << "] elbow " << (s.elbow == Elbow::Negative ? "q2 < 0" : "q2 >= 0") << ": "
         << describeConfiguration(r.robot, Eigen::VectorXd(s.q)) << '\n';
  }
  if (result.truncated) text << "  (more solutions exist: list truncated)\n";
}

void writeWristText(const IkRequest& r, const WristIkResult& result, std::ostream& text) {
  text << "Closed-form IK (spherical wrist, Pieper's case): " << ikStatusName(result.status) << ", " << result.count
       << " solution(s)\n";
  for (int k = 0; k < result.count; ++k) {
    const WristIkSolution& s = result.solutions[k];
    text << "  ["
         << (s.within_limits ? "within limits" : "OUTSIDE limits: " + violatedJoints(r.robot, s.violated_joints))
         << "] " << s.name() << ": " << describeConfiguration(r.robot, Eigen::VectorXd(s.q)) << '\n';
  }
  if (result.status != IkStatus::Solved) text << "  " << result.reason << '\n';
}

void writeNumericalText(const IkRequest& r, const NumericalIkResult& result, std::ostream& text) {
  text << "Numerical IK (" << (r.orientation.empty() ? "position only" : "position and orientation")
       << "): " << ikStatusName(result.status) << " after " << result.iterations << " iterations (" << result.attempts
       << " start(s)), residual " << result.residual << '\n';
  if (result.status == IkStatus::Solved)
    text << "  [within limits] " << describeConfiguration(r.robot, result.q) << '\n';
  if (r.wrist)
    text << "  (one solution; give roll pitch yaw for every closed-form branch)\n";
  else if (!r.scara)
    text << "  (one solution; " << r.not_scara << ")\n";
}

std::string ikText(const IkRequest& r, const IkAnswer& answer) {
  std::ostringstream text;
  text << describeRobot(r.robot) << '\n';
  if (answer.closed_form)
    writeClosedFormText(r, *answer.closed_form, text);
  else if (answer.wrist)
    writeWristText(r, *answer.wrist, text);
  else
    writeNumericalText(r, *answer.numerical, text);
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

namespace {
/// `kinelab help presets`, kept beside the options it describes (a CLI test checks it names every one).
constexpr const char* kPresetsHelp =
    "kinelab presets [--json]\n  The built-in robots (assets/robots/*.yaml) and where their numbers come from.\n";
}  // namespace

int runPresets(const CommandLine& line, std::ostream& out) {
  line.allowOnly({"json"});
  Json json = Json::array();
  for (const std::string& name : presetNames()) {
    const Robot robot = loadRobot(name);
    if (line.flag("json"))
      json.push_back({{"name", name}, {"source", robot.source()}});
    else
      out << describeRobot(robot) << "\n    source: " << robot.source() << '\n';
  }
  if (line.flag("json")) out << jsonText(json) << '\n';
  return 0;
}

namespace {
/// `kinelab help demo`, kept beside the options it describes (a CLI test checks it names every one).
constexpr const char* kDemoHelp =
    "kinelab demo\n  Pose, Jacobian and every IK solution of the seed SCARA at a default configuration.\n";
}  // namespace

int runDemo(const CommandLine& line, std::ostream& out) {
  line.allowOnly({});
  const Robot robot = loadRobot(kDefaultRobot);
  Eigen::VectorXd q(4);
  q << degToRad(30.0), degToRad(-60.0), 0.5, degToRad(10.0);
  out << "Kinelab - " << describeRobot(robot) << "\nsource: " << robot.source() << "\n\n";
  out << "Forward kinematics at q: " << describeConfiguration(robot, q) << '\n';
  const PoseReport pose(forwardKinematics(robot, q));
  printPose(out, pose);
  out << '\n';
  printJacobian(out, robot, JacobianReport(robot, q));
  out << "\nInverse kinematics of that pose (closed form, every solution):\n";
  const ScaraIkResult ik = solveScaraIk(robot, *ScaraGeometry::fromRobot(robot),
                                        ScaraTarget{pose.pose.translation(), toolHeading(pose.pose.linear())});
  for (int k = 0; k < ik.count; ++k) {
    const ScaraSolution& s = ik.solutions[k];
    out << "  [" << (s.within_limits ? "within limits" : "OUTSIDE limits: " + violatedJoints(robot, s.violated_joints))
        << "] " << describeConfiguration(robot, s.q) << '\n';
  }
  out << "\nTry: kinelab fk seed-scara 0 0 0.5 0, kinelab ik seed-scara 0.6 0.5 0.5, kinelab --help\n";
  return 0;
}

const char* kinematicsCommandHelp(const std::string& command) {
  if (command == "fk") return kFkHelp;
  if (command == "jacobian") return kJacobianHelp;
  if (command == "ik") return kIkHelp;
  if (command == "presets") return kPresetsHelp;
  if (command == "demo") return kDemoHelp;
  return nullptr;
}

}  // namespace kinelab
