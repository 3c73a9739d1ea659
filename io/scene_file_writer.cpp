// Writing scene files with yaml-cpp's emitter, section by section in the reader's order.
#include "scene_file_writer.hpp"

#include <filesystem>
#include <stdexcept>

#include "angles.hpp"
#include "atomic_file.hpp"
#include "text_file.hpp"
#include "orientation.hpp"
#include "yaml_emit.hpp"

namespace kinelab {
namespace {

using emit::number;

/// A joint value in the file's units: degrees for a revolute joint, m for a prismatic one.
std::string jointValue(const Robot& robot, int j, double value) {
  return robot.joints()[j].isRevolute() ? emit::degrees(value) : number(value);
}

void robotEntry(YAML::Emitter& out, const AuthoredScene& scene, const std::string& folder) {
  out << YAML::Key << "robot" << YAML::Value;
  const std::string& reference = scene.robot_reference;
  if (reference.empty()) {
    emit::robot(out, scene.robot, folder);
  } else if (!scene.robot_tip.empty()) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "urdf" << YAML::Value << YAML::DoubleQuoted
        << pathRelativeTo(folder, reference) << YAML::Key << "tip" << YAML::Value << YAML::DoubleQuoted
        << scene.robot_tip << YAML::EndMap;
  } else if (std::filesystem::path(reference).is_absolute()) {
    out << YAML::DoubleQuoted << pathRelativeTo(folder, reference);
  } else {
    out << YAML::DoubleQuoted << reference;
  }
}

void initial(YAML::Emitter& out, const Robot& robot, const SceneMotion& motion) {
  out << YAML::Key << "initial" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "q" << YAML::Value
      << YAML::BeginSeq;
  for (int j = 0; j < robot.dof(); ++j) out << jointValue(robot, j, motion.initial_q[j]);
  out << YAML::EndSeq << YAML::EndMap;
}

void orientations(YAML::Emitter& out, const PathPlan& plan) {
  if (!plan.tool_angles.empty()) {
    out << YAML::Key << "tool_angle" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const double angle : plan.tool_angles) out << emit::degrees(angle);
    out << YAML::EndSeq;
  } else if (!plan.rotations.empty()) {
    out << YAML::Key << "rpy" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const Eigen::Matrix3d& R : plan.rotations) {
      const EulerAngles rpy = rpyFromRotation(R);
      emit::angles(out, {rpy.first, rpy.second, rpy.third});
    }
    out << YAML::EndSeq;
  }
}

void segment(YAML::Emitter& out, const PathPlan& plan, std::size_t i) {
  const SegmentPlan& s = plan.segments[i];
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "type" << YAML::Value << segmentKindName(s.kind) << YAML::Key
      << "duration" << YAML::Value << number(s.duration) << YAML::Key << "timing" << YAML::Value
      << timingLawName(s.law);
  if (s.law == TimingLaw::Trapezoidal) out << YAML::Key << "accel_fraction" << YAML::Value << number(s.accel_fraction);
  if (s.kind != SegmentKind::Line && s.kind != SegmentKind::ThreePointArc) {
    out << YAML::Key << "axis" << YAML::Value;
    emit::point(out, s.axis);
  }
  switch (s.kind) {
    case SegmentKind::Line: break;
    case SegmentKind::Semicircle:
      out << YAML::Key << "direction" << YAML::Value << (s.counterclockwise ? "counterclockwise" : "clockwise");
      break;
    case SegmentKind::ThreePointArc:
      out << YAML::Key << "via" << YAML::Value;
      emit::point(out, s.via);
      break;
    case SegmentKind::CentreArc:
      out << YAML::Key << "centre" << YAML::Value;
      emit::point(out, centreArcCentre(plan.waypoints[i], plan.waypoints[i + 1], s.axis, s.angle));
      out << YAML::Key << "angle" << YAML::Value << emit::degrees(s.angle);
      break;
    case SegmentKind::Circle:
      out << YAML::Key << "centre" << YAML::Value;
      emit::point(out, s.centre);
      out << YAML::Key << "turns" << YAML::Value << number(s.turns);
      break;
  }
  out << YAML::EndMap;
}

void path(YAML::Emitter& out, const PathPlan& plan) {
  out << YAML::Key << "path" << YAML::Value << YAML::BeginMap << YAML::Key << "waypoints" << YAML::Value << YAML::Flow
      << YAML::BeginSeq;
  for (const Eigen::Vector3d& p : plan.waypoints) emit::point(out, p);
  out << YAML::EndSeq;
  orientations(out, plan);
  out << YAML::Key << "segments" << YAML::Value << YAML::BeginSeq;
  for (std::size_t i = 0; i < plan.segments.size(); ++i) segment(out, plan, i);
  out << YAML::EndSeq << YAML::EndMap;
}

void components(YAML::Emitter& out, const char* key, const TaskSelection& selected) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int k = 0; k < 6; ++k)
    if (selected[k]) out << taskComponentName(k);
  out << YAML::EndSeq;
}

void gains(YAML::Emitter& out, const std::array<double, 6>& gain) {
  out << YAML::Key << "gain" << YAML::Value;
  if (std::all_of(gain.begin(), gain.end(), [&](double k) { return k == gain[0]; })) {
    out << number(gain[0]);
    return;
  }
  out << YAML::Flow << YAML::BeginMap;
  for (int k = 0; k < 6; ++k) out << YAML::Key << taskComponentName(k) << YAML::Value << number(gain[k]);
  out << YAML::EndMap;
}

/// Over `base` (see emit::motion), what it has and `o` does not is said, or refused.
void checkDroppable(const ClikOptions& o, const ClikOptions& base) {
  const auto refuse = [](const char* what) {
    throw std::invalid_argument(std::string("the run has no ") + what +
                                " where its scene has one, which a lesson step cannot take away: save it as a scene");
  };
  if (base.settle_time && !o.settle_time) refuse("settle time");
  if (base.joint_rate_limit && !o.joint_rate_limit) refuse("joint rate limit");
  if (base.joint_rate_override && !o.joint_rate_override) refuse("rate override");
}

void clik(YAML::Emitter& out, const ClikOptions& o, const Robot& robot, const ClikOptions* base) {
  if (base) checkDroppable(o, *base);
  out << YAML::Key << "clik" << YAML::Value << YAML::BeginMap << YAML::Key << "method" << YAML::Value
      << clikMethodName(o.method) << YAML::Key << "dt" << YAML::Value << number(o.dt);
  gains(out, o.gain);
  components(out, "task", o.task);
  if (std::find(o.relaxed.begin(), o.relaxed.end(), true) != o.relaxed.end()) components(out, "relax", o.relaxed);
  out << YAML::Key << "damping" << YAML::Value << number(o.damping);
  if (o.secondary != SecondaryObjective::None || (base && base->secondary != SecondaryObjective::None))
    out << YAML::Key << "secondary" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "objective"
        << YAML::Value << secondaryObjectiveName(o.secondary) << YAML::Key << "k0" << YAML::Value << number(o.k0)
        << YAML::EndMap;
  if (o.joint_rate_limit) {
    out << YAML::Key << "joint_rate_limit" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int j = 0; j < robot.dof(); ++j) out << jointValue(robot, j, (*o.joint_rate_limit)[j]);
    out << YAML::EndSeq;
  }
  if (o.joint_rate_override) {
    const auto [joint, rate] = *o.joint_rate_override;
    out << YAML::Key << "rate_override" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "joint"
        << YAML::Value << YAML::DoubleQuoted << robot.joints()[joint].name << YAML::Key << "rate" << YAML::Value
        << jointValue(robot, joint, rate) << YAML::EndMap;
  }
  out << YAML::Key << "divergence_bound" << YAML::Value << number(o.divergence_bound);
  if (o.settle_time) out << YAML::Key << "settle_time" << YAML::Value << number(*o.settle_time);
  out << YAML::EndMap;
}

/// The spheres; none is written as no key, or over a base with spheres as an empty list.
void obstacles(YAML::Emitter& out, const std::vector<SphereObstacle>& spheres, const ClikOptions* base) {
  if (spheres.empty() && (!base || base->obstacles.empty())) return;
  out << YAML::Key << "obstacles" << YAML::Value;
  if (spheres.empty()) out << YAML::Flow;
  out << YAML::BeginSeq;
  for (const SphereObstacle& o : spheres) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "centre" << YAML::Value;
    emit::point(out, o.centre);
    out << YAML::Key << "radius" << YAML::Value << number(o.radius) << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

/// The view items `options` shows (`shown` true) or hides, as a flow list under `key` (none: no key).
void viewItems(YAML::Emitter& out, const char* key, const ViewOptions& options, bool shown) {
  std::vector<const char*> names;
  for (const auto& [item, name] : kViewItemNames.entries)
    if (options[item] == shown) names.push_back(name);
  if (names.empty()) return;
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const char* name : names) out << name;
  out << YAML::EndSeq;
}

/// What `write` puts in a map, as text.
template <typename Write>
std::string sectionText(const Write& write) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  write(out);
  out << YAML::EndMap;
  return out.c_str();
}

}  // namespace

namespace emit {

void motion(YAML::Emitter& out, const Robot& robot, const SceneMotion& motion, const SceneMotion* base) {
  const ClikOptions* base_clik = base ? &base->clik : nullptr;
  // Over a base, a section is written only where it differs: what is left out stays the base's to
  // every digit (a start from IK need not have a degree value that reads back as it).
  const auto section = [&](const auto& write) {
    if (base && sectionText([&](YAML::Emitter& e) { write(e, motion); }) ==
                    sectionText([&](YAML::Emitter& e) { write(e, *base); }))
      return;
    write(out, motion);
  };
  section([&](YAML::Emitter& e, const SceneMotion& m) { initial(e, robot, m); });
  section([&](YAML::Emitter& e, const SceneMotion& m) { path(e, m.plan); });
  section([&](YAML::Emitter& e, const SceneMotion& m) { clik(e, m.clik, robot, base_clik); });
  section([&](YAML::Emitter& e, const SceneMotion& m) { obstacles(e, m.clik.obstacles, base_clik); });
}

// Every view item named, shown or hidden, so that the file reads back the same whatever the
// defaults become.
void display(YAML::Emitter& out, const DisplaySettings& d, bool with_time) {
  const CameraChoice& camera = d.camera;
  out << YAML::Key << "display" << YAML::Value << YAML::BeginMap;
  if (with_time) out << YAML::Key << "time" << YAML::Value << number(d.time);
  out << YAML::Key << "camera" << YAML::Value << kViewKindNames.name(camera.view) << YAML::Key << "projection"
      << YAML::Value << kProjectionNames.name(camera.projection);
  if (camera.azimuth) out << YAML::Key << "azimuth" << YAML::Value << emit::degrees(*camera.azimuth);
  if (camera.elevation) out << YAML::Key << "elevation" << YAML::Value << emit::degrees(*camera.elevation);
  if (camera.distance) out << YAML::Key << "distance" << YAML::Value << number(*camera.distance);
  viewItems(out, "show", d.options, true);
  viewItems(out, "hide", d.options, false);
  out << YAML::Key << "cloud_colour" << YAML::Value << kCloudColouringNames.name(d.cloud_colouring) << YAML::Key
      << "cloud_style" << YAML::Value << kCloudStyleNames.name(d.options.cloud_style) << YAML::Key
      << "workspace_samples" << YAML::Value << d.workspace_samples;
  out << YAML::EndMap;
}

}  // namespace emit

std::string sceneFileText(const AuthoredScene& scene, const std::string& folder) {
  if (!scene.motion) throw std::invalid_argument("a bare robot has no path to save as a scene: start a new path first");
  const SceneMotion& motion = *scene.motion;
  YAML::Emitter out;
  out << YAML::Comment("Written by Kinelab. Angles in degrees, lengths in m; the start is written as its q.")
      << YAML::Newline;
  out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << scene.name << YAML::Key
      << "description" << YAML::Value << YAML::DoubleQuoted << scene.description;
  robotEntry(out, scene, folder);
  out << YAML::Key << "units" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "angle" << YAML::Value
      << "deg" << YAML::Key << "length" << YAML::Value << "m" << YAML::EndMap;
  emit::motion(out, scene.robot, motion, nullptr);
  emit::display(out, scene.display, true);
  out << YAML::EndMap;
  return emit::finished(out, "scene file writer");
}

void saveSceneFile(const AuthoredScene& scene, const std::string& path) {
  const std::string folder = std::filesystem::absolute(path).parent_path().string();
  writeFileAtomically(path, sceneFileText(scene, folder));
}

}  // namespace kinelab
