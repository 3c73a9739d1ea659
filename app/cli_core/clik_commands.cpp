// The command-line front end's path commands.
#include "clik_commands.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "atomic_file.hpp"
#include "clik_figures.hpp"
#include "cloud_export.hpp"
#include "csv_export.hpp"
#include "elapsed.hpp"
#include "json_values.hpp"
#include "path_feasibility.hpp"
#include "robot_argument.hpp"
#include "robot_library.hpp"
#include "scene_file.hpp"
#include "text_report.hpp"
#include "workspace.hpp"

namespace kinelab {
namespace {

ClikMethod parseMethod(const std::string& text) {
  if (const std::optional<ClikMethod> method = kClikMethodNames.parse(text)) return *method;
  throw UsageError("--method: '" + text + "' is not one of " + kClikMethodNames.list());
}

std::string taskText(const ClikOptions& o) {
  std::string text;
  for (int k = 0; k < 6; ++k) {
    if (!o.task[k]) continue;
    text += (text.empty() ? "" : ", ") + std::string(taskComponentName(k));
    if (o.relaxed[k]) text += " (relaxed)";
  }
  return text;
}

}  // namespace

namespace {
/// `kinelab help clik`, kept beside the options it describes (a CLI test checks it names every one).
constexpr const char* kClikHelp = R"(kinelab clik SCENE [-o log.csv] [--method M] [--gain K] [--dt S] [--k0 K0] [--json]
  Runs closed-loop inverse kinematics along the scene's path with Euler steps of dt and prints a
  summary: maximum and RMS position error after the initial transient, final error, joint-limit
  violations (time and joint), warnings (singular or far-off start, a runaway), and the time taken;
  for a path out of reach, the waypoint or segment at fault and why (JSON: path.explanation).
  -o FILE   the log as CSV, one row per step: t, joint values and rates, desired and actual pose,
            err_x.., err_norm, manipulability (and clearance with obstacles).
  --method  pseudo-inverse | damped-least-squares | transpose | seed     --gain K  every component
  --dt S    Euler step; the run takes at most 1,000,000 steps, and K dt must stay below 2
  Exits with status 1 when the run diverged or stopped.
  Example: kinelab clik seed-inverse-ik-start -o log.csv
)";
}  // namespace

ClikRequest parseClikRequest(const CommandLine& line) {
  line.allowOnly({"output", "method", "gain", "dt", "k0", "json"});
  if (line.positional.size() != 1) throw UsageError("'clik' takes one SCENE (a built-in scene name or a scene file)");
  ClikRequest request{loadScene(line.positional[0]), line.textOption("output"), line.flag("json")};
  ClikOptions& options = request.scene.motion->clik;
  if (line.flag("method")) options.method = parseMethod(line.textOption("method"));
  if (line.flag("gain")) options.gain.fill(line.numberOption("gain", 0.0, ranges::kGain));
  options.dt = line.numberOption("dt", options.dt, ranges::kDt);
  options.k0 = line.numberOption("k0", options.k0, ranges::kK0);
  // The checks a scene file gets, for the values the command line changed.
  if (const std::string problem = clikSizeProblem(request.scene.robot, request.scene.motion->path, options);
      !problem.empty())
    throw UsageError("--dt: " + problem);
  if (const std::string problem = clikStabilityProblem(options); !problem.empty())
    throw UsageError("--gain, --dt: " + problem);
  return request;
}

namespace {

/// What the command found: the run, its time, and whether the path is reachable (sampled each
/// 0.1 s), printed as text or as JSON from the same result.
struct ClikReport {
  ClikResult result;
  double elapsed_ms = 0.0;
  PathFeasibility feasibility;
  /// Why the first point out of reach is (empty when every sample is reachable).
  std::string firstInfeasibleReason() const {
    if (feasibility.feasible()) return {};
    return feasibility
        .samples[static_cast<std::size_t>(std::lround(feasibility.first_infeasible_time / kCommandFeasibilityStep))]
        .reason;
  }
};

ClikReport runReport(const AuthoredScene& scene) {
  const SceneMotion& motion = *scene.motion;
  ClikReport report;
  const auto start = std::chrono::steady_clock::now();
  report.result = runClik(scene.robot, motion.path, motion.initial_q, motion.clik);
  report.elapsed_ms = millisecondsSince(start);
  report.feasibility = checkPathFeasibility(scene.robot, motion.path, kCommandFeasibilityStep);
  return report;
}

/// The run as one JSON object: the settings, the errors, the final joints in full precision.
Json clikJson(const AuthoredScene& scene, const ClikReport& report) {
  const ClikOptions& options = scene.motion->clik;
  const ClikResult& result = report.result;
  Json json{{"scene", scene.name},
            {"robot", scene.robot.name()},
            {"method", clikMethodName(options.method)},
            {"dt", options.dt},
            {"rows", result.log.rows},
            {"elapsed_ms", report.elapsed_ms},
            {"settle_time", result.settle_time},
            {"max_error", result.max_error_after_settling},
            {"rms_error", result.rms_error_after_settling},
            {"final_error", result.final_error},
            {"diverged", result.diverged}};
  // The last step's joints, in full precision: what comparing two builds of the run needs.
  Json& final_q = json["final_q"] = Json::array();
  for (int j = 0; result.log.rows > 0 && j < scene.robot.dof(); ++j)
    final_q.push_back(result.log.joint(result.log.rows - 1, j));
  if (!options.obstacles.empty()) json["min_clearance"] = result.min_clearance;
  json["violations"] = result.violations.size();
  json["warnings"] = result.warnings;
  if (!result.stop_reason.empty()) json["stop_reason"] = result.stop_reason;
  Json feasibility{{"feasible", report.feasibility.feasible()},
                   {"sample_step", kCommandFeasibilityStep},
                   {"stretches", report.feasibility.infeasible_stretches.size()}};
  if (const std::optional<ReachProblem>& problem = report.feasibility.problem) {
    feasibility["first_infeasible_time"] = report.feasibility.first_infeasible_time;
    feasibility["reason"] = report.firstInfeasibleReason();
    feasibility["explanation"] = problem->message;
    feasibility["segment"] = problem->segment;
    if (problem->waypoint >= 0) feasibility["waypoint"] = problem->waypoint;
  }
  json["path"] = std::move(feasibility);
  return json;
}

/// The path's first point out of reach, if any.
void printFeasibility(std::ostream& out, const ClikReport& report) {
  const PathFeasibility& feasibility = report.feasibility;
  if (feasibility.feasible()) {
    out << "Path: every point (sampled each 0.1 s) is reachable within the joint limits\n";
    return;
  }
  out << "Path: first infeasible point at t = " << feasibility.first_infeasible_time << " s ("
      << feasibility.infeasible_stretches.size() << " stretch(es)): " << report.firstInfeasibleReason() << '\n';
  if (feasibility.problem) out << "  why: " << feasibility.problem->message << '\n';
}

/// The run as text: the scene and start, the settings, feasibility, the errors, warnings, the log.
void printClikSummary(std::ostream& out, const AuthoredScene& scene, const ClikReport& report,
                      const std::string& output) {
  const SceneMotion& motion = *scene.motion;
  const ClikOptions& options = motion.clik;
  const ClikResult& result = report.result;
  out << "Scene " << scene.name << ": " << scene.robot.name() << ", " << motion.path.segments().size() << " segments, "
      << motion.path.duration() << " s; start (" << motion.initial_note
      << "): " << describeConfiguration(scene.robot, motion.initial_q) << '\n';
  out << "CLIK " << clikMethodName(options.method) << ", task " << taskText(options) << ", dt = " << options.dt * 1e3
      << " ms; " << result.log.rows << " steps in " << report.elapsed_ms << " ms\n";
  printFeasibility(out, report);
  if (options.secondary != SecondaryObjective::None)
    out << "Secondary objective " << secondaryObjectiveName(options.secondary) << ", k0 = " << options.k0 << '\n';
  out << "Position error after the first " << result.settle_time << " s: max " << result.max_error_after_settling
      << " m, RMS " << result.rms_error_after_settling << " m; final " << result.final_error << " m\n";
  if (!options.obstacles.empty()) out << "Minimum clearance to the obstacles: " << result.min_clearance << " m\n";
  for (const std::string& w : result.warnings) out << "warning: " << w << '\n';
  if (!result.stop_reason.empty()) out << "stopped: " << result.stop_reason << '\n';
  if (!output.empty())
    out << "Log: " << output << " (" << result.log.rows << " rows, " << result.log.columns.size() << " columns)\n";
}

}  // namespace

int runClikCommand(const CommandLine& line, std::ostream& out) {
  const ClikRequest request = parseClikRequest(line);
  const ClikReport report = runReport(request.scene);
  if (!request.output.empty()) {
    writeFileAtomically(request.output, [&](std::ostream& file) { writeClikCsv(report.result.log, file); });
  }
  if (request.json)
    out << jsonText(clikJson(request.scene, report)) << '\n';
  else
    printClikSummary(out, request.scene, report, request.output);
  return report.result.stop_reason.empty() ? 0 : 1;
}

namespace {
/// `kinelab help workspace`, kept beside the options it describes (a CLI test checks it names every one).
constexpr const char* kWorkspaceHelp =
    R"(kinelab workspace ROBOT|SCENE [-n N | --grid a,b,..] -o FILE.ply|FILE.csv [--manipulability] [--nearest-limit] [--seed S]
  Samples the reachable workspace within the joint limits: N (-n or --samples) seeded random configurations (default
  100000, at most 50,000,000 and 350,000,000 joint evaluations: N x joints, x 8 with
  --manipulability) or a regular grid with one count per joint, and writes the tool points as
  binary PLY or CSV (at most 10,000,000 points). Joints that only turn the tool (their axis
  passes through the tool point) are held at the centre of their ranges: orientation does not
  change reach. Prints the bounding box and, for a SCARA, the radial range in the base plane.
  --tip LINK  a URDF ROBOT's chain ends at LINK;  --package-path DIR[:DIR]  where to find its package:// meshes.
  Example: kinelab workspace seed-scara --grid 100,100,20 -o scara.ply
)";
}  // namespace

WorkspaceRequest parseWorkspaceRequest(const CommandLine& line) {
  line.allowOnly(withUrdfOptions({"output", "samples", "grid", "seed", "manipulability", "nearest-limit"}));
  if (line.positional.size() != 1) throw UsageError("'workspace' takes one ROBOT or SCENE");
  const std::string output = line.textOption("output");
  if (output.empty()) throw UsageError("'workspace' needs -o FILE.ply or -o FILE.csv");
  checkCloudFileName(output);
  // A scene name or file gives its robot; otherwise a robot preset or file.
  const std::string& name = line.positional[0];
  WorkspaceRequest request{namesScene(name) ? loadScene(name).robot : loadRobot(name, urdfOptions(line)), {}, output};
  WorkspaceOptions& options = request.options;
  options.samples = line.countOption("samples", options.samples, ranges::kWorkspaceSamples);
  options.seed = static_cast<std::uint64_t>(line.countOption("seed", 1, ranges::kSeed));
  options.manipulability = line.flag("manipulability");
  options.nearest_limit = line.flag("nearest-limit");
  if (line.flag("grid")) {
    std::stringstream list(line.textOption("grid"));
    std::string item;
    while (std::getline(list, item, ',')) {
      if (options.grid.size() == kMaxJoints) throw UsageError("--grid: more counts than a robot has joints");
      options.grid.push_back(static_cast<int>(checkedNumber(item, "--grid", ranges::kWorkspaceSamples)));
    }
  }
  if (options.grid.empty())  // a grid's point count is known once its orientation-only joints are
    if (const std::string problem = cloudSizeProblem(output, static_cast<double>(options.samples)); !problem.empty())
      throw UsageError("-n " + countText(static_cast<double>(options.samples)) + ": " + problem);
  if (options.grid.empty())
    if (const std::string problem = workspaceWorkProblem(request.robot, options.samples, options.manipulability);
        !problem.empty())
      throw UsageError("-n: " + problem);
  return request;
}

int runWorkspace(const CommandLine& line, std::ostream& out) {
  const WorkspaceRequest request = parseWorkspaceRequest(line);
  const Robot& robot = request.robot;
  const WorkspaceOptions& options = request.options;
  const std::string& output = request.output;
  const auto start = std::chrono::steady_clock::now();
  const WorkspaceCloud cloud = sampleWorkspace(robot, options);
  const double elapsed_ms = millisecondsSince(start);
  writeCloud(cloud, output);
  out << robot.name() << ": " << cloud.points.size() << " workspace points ("
      << (options.grid.empty() ? "random" : "grid") << ") in " << elapsed_ms << " ms, written to " << output << '\n';
  out << "Bounding box [m]: x [" << cloud.box_min.x() << ", " << cloud.box_max.x() << "], y [" << cloud.box_min.y()
      << ", " << cloud.box_max.y() << "], z [" << cloud.box_min.z() << ", " << cloud.box_max.z() << "]\n";
  if (cloud.radial_range)
    out << "Radial range in the base plane (distance from joint 1's axis): r in [" << cloud.radial_range->first << ", "
        << cloud.radial_range->second << "] m\n";
  if (!cloud.orientation_only_joints.empty()) {
    out << "Tool orientation does not matter for reach: held at the centre of their ranges (they only turn the tool):";
    for (const int i : cloud.orientation_only_joints) out << ' ' << robot.joints()[i].name;
    out << '\n';
  }
  return 0;
}

namespace {
/// `kinelab help scenes`, kept beside the options it describes (a CLI test checks it names every one).
constexpr const char* kScenesHelp = "kinelab scenes\n  The built-in scenes (assets/scenes/*.yaml).\n";
}  // namespace

int runScenes(const CommandLine& line, std::ostream& out) {
  line.allowOnly({});
  for (const std::string& name : sceneNames()) {
    const AuthoredScene scene = loadScene(name);
    out << name << ": " << scene.description << '\n';
  }
  return 0;
}

const char* clikCommandHelp(const std::string& command) {
  if (command == "clik") return kClikHelp;
  if (command == "workspace") return kWorkspaceHelp;
  if (command == "scenes") return kScenesHelp;
  return nullptr;
}

}  // namespace kinelab
