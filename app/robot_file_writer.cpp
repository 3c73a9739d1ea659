#include "robot_file_writer.hpp"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "atomic_file.hpp"
#include "orientation.hpp"

namespace kinelab {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

/// The shortest text that reads back as exactly this double (and 0 for -0).
std::string number(double value) {
  char text[40];
  const auto result = std::to_chars(text, text + sizeof text, value == 0.0 ? 0.0 : value);
  return std::string(text, result.ptr);
}

std::string yamlQuoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

std::string transform(const Eigen::Isometry3d& T) {
  const EulerAngles rpy = rpyFromRotation(T.linear());
  return "{translation: [" + number(T.translation().x()) + ", " + number(T.translation().y()) + ", " +
         number(T.translation().z()) + "], rpy: [" + number(rpy.first * kDeg) + ", " + number(rpy.second * kDeg) + ", " +
         number(rpy.third * kDeg) + "]}";
}

}  // namespace

std::string robotFileText(const Robot& robot, const std::string& folder) {
  if (!robot.dh()) throw std::invalid_argument(robot.name() + " is not described by a D-H table: only D-H robots are saved");
  std::ostringstream out;
  out << "# Written by Kinelab from the robot as edited.\n"
      << "name: " << yamlQuoted(robot.name()) << "\nsource: " << yamlQuoted(robot.source()) << "\nunits: {angle: deg, length: m}\njoints:\n";
  for (const Joint& j : robot.joints()) {
    const double scale = j.isRevolute() ? kDeg : 1.0;
    out << "  - {name: " << yamlQuoted(j.name) << ", type: " << (j.isRevolute() ? "revolute" : "prismatic") << ", limits: ["
        << number(j.lower * scale) << ", " << number(j.upper * scale) << "]}\n";
  }
  out << "dh:\n  convention: " << dhConventionName(robot.dh()->convention) << "\n  rows:\n";
  // The joint's own variable is left out of its row; the row's constant for it is the offset.
  for (int i = 0; i < robot.dof(); ++i) {
    const DhRow& r = robot.dh()->rows[i];
    out << "    - {a: " << number(r.a) << ", alpha: " << number(r.alpha * kDeg);
    if (robot.joints()[i].isRevolute()) out << ", d: " << number(r.d) << ", offset: " << number(r.theta * kDeg) << "}\n";
    else out << ", theta: " << number(r.theta * kDeg) << ", offset: " << number(r.d) << "}\n";
  }
  out << "base: " << transform(robot.base()) << "\ntool: " << transform(robot.tool()) << "\n";
  if (!robot.visuals().empty()) {
    out << "visuals:\n";
    for (const LinkVisual& v : robot.visuals()) {
      const std::string mesh = std::filesystem::path(v.mesh_file).lexically_relative(std::filesystem::absolute(folder)).string();
      out << "  - {link: " << v.link << ", mesh: " << yamlQuoted(mesh.empty() ? v.mesh_file : mesh) << ", origin: " << transform(v.origin)
          << ", scale: [" << number(v.scale.x()) << ", " << number(v.scale.y()) << ", " << number(v.scale.z()) << "]";
      if (v.colour) out << ", colour: [" << number(v.colour->x()) << ", " << number(v.colour->y()) << ", " << number(v.colour->z()) << "]";
      out << "}\n";
    }
  }
  return out.str();
}

void saveRobotFile(const Robot& robot, const std::string& path) {
  const std::string folder = std::filesystem::absolute(path).parent_path().string();
  const std::string text = robotFileText(robot, folder);
  writeFileAtomically(path, text);
}

}  // namespace kinelab
