// Writing robot files with yaml-cpp's emitter (which quotes and escapes whatever a name holds).
#include "robot_file_writer.hpp"

#include "decimal_text.hpp"

#include <cmath>
#include <algorithm>
#include <charconv>
#include <filesystem>
#include <stdexcept>

#include "angles.hpp"
#include "atomic_file.hpp"
#include "text_file.hpp"
#include "orientation.hpp"
#include "yaml_emit.hpp"

namespace kinelab {
namespace emit {

std::string number(double value) {
  char text[40];
  const auto result = formatDouble(text, text + sizeof text, value == 0.0 ? 0.0 : value);
  return std::string(text, result.ptr);
}

std::string degrees(double radians) {
  // The readers' x pi/180 is undone by / (pi/180) or by a neighbour of it; radToDeg's x 180/pi can
  // miss them all by an ulp (0.1 rad). The shortest text of any that reads back exactly wins.
  const double inverse = radians / (kPi / 180.0);
  std::string best;
  for (const double candidate :
       {radToDeg(radians), inverse, std::nextafter(inverse, -HUGE_VAL), std::nextafter(inverse, HUGE_VAL)}) {
    for (int digits = 1; digits <= 17; ++digits) {
      char text[40];
      const auto result = formatDouble(text, text + sizeof text, candidate, digits);
      double back = 0.0;
      parseDouble(text, result.ptr, back);
      if (back * (kPi / 180.0) != radians) continue;
      if (const std::string written = number(back); best.empty() || written.size() < best.size()) best = written;
      break;
    }
  }
  return best.empty() ? number(inverse) : best;
}

void angles(YAML::Emitter& out, std::initializer_list<double> radians) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const double r : radians) out << degrees(r);
  out << YAML::EndSeq;
}

void numbers(YAML::Emitter& out, std::initializer_list<double> values) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const double v : values) out << number(v);
  out << YAML::EndSeq;
}

void point(YAML::Emitter& out, const Eigen::Vector3d& p) { numbers(out, {p.x(), p.y(), p.z()}); }

void transform(YAML::Emitter& out, const Eigen::Isometry3d& T) {
  const EulerAngles rpy = rpyFromRotation(T.linear());
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "translation" << YAML::Value;
  point(out, T.translation());
  out << YAML::Key << "rpy" << YAML::Value;
  angles(out, {rpy.first, rpy.second, rpy.third});
  out << YAML::EndMap;
}

std::string finished(const YAML::Emitter& out, const char* writer) {
  if (!out.good()) throw std::logic_error(std::string(writer) + ": " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

}  // namespace emit

namespace {

using emit::number;
using emit::numbers;

void joints(YAML::Emitter& out, const Robot& robot) {
  out << YAML::Key << "joints" << YAML::Value << YAML::BeginSeq;
  for (const Joint& j : robot.joints()) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << j.name
        << YAML::Key << "type" << YAML::Value << (j.continuous ? "continuous" : jointTypeName(j.type));
    if (!j.continuous) {
      out << YAML::Key << "limits" << YAML::Value;
      if (j.isRevolute())
        emit::angles(out, {j.lower, j.upper});
      else
        numbers(out, {j.lower, j.upper});
    }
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
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "a" << YAML::Value << number(r.a) << YAML::Key << "alpha"
        << YAML::Value << emit::degrees(r.alpha);
    if (revolute)
      out << YAML::Key << "d" << YAML::Value << number(r.d) << YAML::Key << "offset" << YAML::Value
          << emit::degrees(r.theta);
    else
      out << YAML::Key << "theta" << YAML::Value << emit::degrees(r.theta) << YAML::Key << "offset" << YAML::Value
          << number(r.d);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
}

/// "Rz(q1 + 90)", "tx(0.5)": degrees for rotations, m for translations, every digit kept.
std::string etsFactorText(const ElementaryTransform& e, const Robot& robot) {
  const auto shown = [&](double value) { return e.rotation ? emit::degrees(value) : number(value); };
  std::string text = std::string(e.rotation ? "R" : "t") + "xyz"[static_cast<int>(e.axis)] + "(";
  if (!e.isJoint()) return text + shown(e.value) + ")";
  text += robot.joints()[e.joint].name;
  if (e.value != 0.0) text += (e.value < 0.0 ? " - " : " + ") + shown(std::abs(e.value));
  return text + ")";
}

void etsList(YAML::Emitter& out, const Robot& robot) {
  out << YAML::Key << "ets" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const ElementaryTransform& e : robot.ets()) out << YAML::DoubleQuoted << etsFactorText(e, robot);
  out << YAML::EndSeq;
}

void screwAxes(YAML::Emitter& out, const Robot& robot) {
  out << YAML::Key << "screws" << YAML::Value << YAML::BeginMap << YAML::Key << "axes" << YAML::Value << YAML::BeginSeq;
  for (const Vector6d& S : robot.screws().axes) numbers(out, {S[0], S[1], S[2], S[3], S[4], S[5]});
  out << YAML::EndSeq << YAML::Key << "home" << YAML::Value;
  emit::transform(out, robot.screws().home);
  out << YAML::EndMap;
}

void visuals(YAML::Emitter& out, const Robot& robot, const std::string& folder) {
  if (robot.visuals().empty()) return;
  out << YAML::Key << "visuals" << YAML::Value << YAML::BeginSeq;
  for (const LinkVisual& v : robot.visuals()) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "link" << YAML::Value << v.link << YAML::Key
        << visualShapeName(v.shape) << YAML::Value;
    if (v.shape == VisualShape::Mesh) {
      out << YAML::DoubleQuoted << pathRelativeTo(folder, v.mesh_file);
    } else {  // a sphere's one dimension as a number, the others as a list
      const std::vector<double> dimensions = primitiveDimensions(v.shape, v.scale);
      if (dimensions.size() > 1) out << YAML::Flow << YAML::BeginSeq;
      for (const double d : dimensions) out << number(d);
      if (dimensions.size() > 1) out << YAML::EndSeq;
    }
    out << YAML::Key << "origin" << YAML::Value;
    emit::transform(out, v.origin);
    if (v.shape == VisualShape::Mesh) {
      out << YAML::Key << "scale" << YAML::Value;
      emit::point(out, v.scale);
    }
    if (v.colour) {
      out << YAML::Key << "colour" << YAML::Value;
      emit::point(out, *v.colour);
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

}  // namespace

void emit::robot(YAML::Emitter& out, const Robot& robot, const std::string& folder) {
  out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << robot.name() << YAML::Key
      << "source" << YAML::Value << YAML::DoubleQuoted << robot.source() << YAML::Key << "units" << YAML::Value
      << YAML::Flow << YAML::BeginMap << YAML::Key << "angle" << YAML::Value << "deg" << YAML::Key << "length"
      << YAML::Value << "m" << YAML::EndMap;
  joints(out, robot);
  switch (robot.primary()) {
    case DescriptionKind::DenavitHartenberg: dhTable(out, robot); break;
    case DescriptionKind::ElementaryTransforms: etsList(out, robot); break;
    case DescriptionKind::Screws: screwAxes(out, robot); break;
  }
  out << YAML::Key << "base" << YAML::Value;
  emit::transform(out, robot.base());
  out << YAML::Key << "tool" << YAML::Value;
  emit::transform(out, robot.tool());
  visuals(out, robot, folder);
  out << YAML::EndMap;
}

std::string robotFileText(const Robot& robot, const std::string& folder, const std::vector<std::string>& comments) {
  std::string header;  // yaml-cpp's comments would join lines; a comment block is plain text before the map
  for (const std::string& comment : comments) {
    std::string line = comment;
    std::replace(line.begin(), line.end(), '\n', ' ');
    header += "# " + line + "\n";
  }
  YAML::Emitter out;
  emit::robot(out, robot, folder);
  return header + emit::finished(out, "robot file writer");
}

void saveRobotFile(const Robot& robot, const std::string& path, const std::vector<std::string>& comments) {
  const std::string folder = std::filesystem::absolute(path).parent_path().string();
  writeFileAtomically(path, robotFileText(robot, folder, comments));
}

}  // namespace kinelab
