// Writing robot files with yaml-cpp's emitter (which quotes and escapes whatever a name holds).
#include "robot_file_writer.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <filesystem>
#include <stdexcept>

#include "angles.hpp"
#include "atomic_file.hpp"
#include "orientation.hpp"

namespace kinelab {
namespace {

/// The shortest text that reads back as exactly this double (and 0 for -0), emitted as a plain
/// scalar (the emitter's own doubles carry 17 digits: 0.1 would read 0.10000000000000001).
std::string number(double value) {
  char text[40];
  const auto result = std::to_chars(text, text + sizeof text, value == 0.0 ? 0.0 : value);
  return std::string(text, result.ptr);
}

void numbers(YAML::Emitter& out, std::initializer_list<double> values) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const double v : values) out << number(v);
  out << YAML::EndSeq;
}

/// {translation: [x, y, z], rpy: [roll, pitch, yaw]} in m and degrees.
void transform(YAML::Emitter& out, const Eigen::Isometry3d& T) {
  const EulerAngles rpy = rpyFromRotation(T.linear());
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "translation" << YAML::Value;
  numbers(out, {T.translation().x(), T.translation().y(), T.translation().z()});
  out << YAML::Key << "rpy" << YAML::Value;
  numbers(out, {radToDeg(rpy.first), radToDeg(rpy.second), radToDeg(rpy.third)});
  out << YAML::EndMap;
}

void joints(YAML::Emitter& out, const Robot& robot) {
  out << YAML::Key << "joints" << YAML::Value << YAML::BeginSeq;
  for (const Joint& j : robot.joints()) {
    const double scale = j.isRevolute() ? kDegreesPerRadian : 1.0;
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << j.name << YAML::Key << "type"
        << YAML::Value << (j.isRevolute() ? "revolute" : "prismatic") << YAML::Key << "limits" << YAML::Value;
    numbers(out, {j.lower * scale, j.upper * scale});
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

/// The joint's own variable is left out of its row; the row's constant for it is the offset.
void dhTable(YAML::Emitter& out, const Robot& robot) {
  out << YAML::Key << "dh" << YAML::Value << YAML::BeginMap << YAML::Key << "convention" << YAML::Value
      << dhConventionName(robot.dh()->convention) << YAML::Key << "rows" << YAML::Value << YAML::BeginSeq;
  for (int i = 0; i < robot.dof(); ++i) {
    const DhRow& r = robot.dh()->rows[i];
    const bool revolute = robot.joints()[i].isRevolute();
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "a" << YAML::Value << number(r.a) << YAML::Key << "alpha" << YAML::Value
        << number(radToDeg(r.alpha));
    if (revolute) out << YAML::Key << "d" << YAML::Value << number(r.d) << YAML::Key << "offset" << YAML::Value << number(radToDeg(r.theta));
    else out << YAML::Key << "theta" << YAML::Value << number(radToDeg(r.theta)) << YAML::Key << "offset" << YAML::Value << number(r.d);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
}

void visuals(YAML::Emitter& out, const Robot& robot, const std::string& folder) {
  if (robot.visuals().empty()) return;
  out << YAML::Key << "visuals" << YAML::Value << YAML::BeginSeq;
  for (const LinkVisual& v : robot.visuals()) {
    const std::string mesh = std::filesystem::path(v.mesh_file).lexically_relative(std::filesystem::absolute(folder)).string();
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "link" << YAML::Value << v.link << YAML::Key << "mesh" << YAML::Value
        << YAML::DoubleQuoted << (mesh.empty() ? v.mesh_file : mesh) << YAML::Key << "origin" << YAML::Value;
    transform(out, v.origin);
    out << YAML::Key << "scale" << YAML::Value;
    numbers(out, {v.scale.x(), v.scale.y(), v.scale.z()});
    if (v.colour) {
      out << YAML::Key << "colour" << YAML::Value;
      numbers(out, {v.colour->x(), v.colour->y(), v.colour->z()});
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

}  // namespace

std::string robotFileText(const Robot& robot, const std::string& folder) {
  if (!robot.dh()) throw std::invalid_argument(robot.name() + " is not described by a D-H table: only D-H robots are saved");
  YAML::Emitter out;
  out << YAML::Comment("Written by Kinelab from the robot as edited.") << YAML::Newline;
  out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << robot.name() << YAML::Key << "source"
      << YAML::Value << YAML::DoubleQuoted << robot.source() << YAML::Key << "units" << YAML::Value << YAML::Flow << YAML::BeginMap
      << YAML::Key << "angle" << YAML::Value << "deg" << YAML::Key << "length" << YAML::Value << "m" << YAML::EndMap;
  joints(out, robot);
  dhTable(out, robot);
  out << YAML::Key << "base" << YAML::Value;
  transform(out, robot.base());
  out << YAML::Key << "tool" << YAML::Value;
  transform(out, robot.tool());
  visuals(out, robot, folder);
  out << YAML::EndMap;
  if (!out.good()) throw std::logic_error("robot file writer: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

void saveRobotFile(const Robot& robot, const std::string& path) {
  const std::string folder = std::filesystem::absolute(path).parent_path().string();
  writeFileAtomically(path, robotFileText(robot, folder));
}

}  // namespace kinelab
