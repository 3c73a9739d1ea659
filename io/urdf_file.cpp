// URDF into a Robot: links and joints read, the tree checked, the chain to the tip walked.
#include "urdf_file.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <vector>

#include "angles.hpp"
#include "kinematic_chain.hpp"
#include "number_range.hpp"
#include "orientation.hpp"
#include "text_file.hpp"

namespace kinelab {
namespace {

using tinyxml2::XMLElement;

/// A joint as the file gives it.
struct UrdfJoint {
  std::string name, type, parent, child;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< URDF's default
  double lower = 0.0, upper = 0.0;
  int line = 0;
};

class UrdfReader {
 public:
  explicit UrdfReader(std::string file) : file_(std::move(file)) {}

  Robot read(const std::string& text);

 private:
  [[noreturn]] void fail(int line, const std::string& where, const std::string& message) const { throw FileError(file_, line, where, message); }
  std::string attribute(const XMLElement& e, const char* name, const std::string& where) const;
  Eigen::Vector3d triple(const XMLElement& e, const char* name, const Eigen::Vector3d& fallback, const NumberRange& range,
                         const std::string& where) const;
  void readLinks(const XMLElement& robot);
  UrdfJoint readJoint(const XMLElement& e) const;
  std::vector<const UrdfJoint*> chain() const;
  Robot build(const std::string& name, const std::vector<const UrdfJoint*>& joints) const;

  std::string file_;
  std::map<std::string, int> links_;  ///< name -> line
  std::vector<UrdfJoint> joints_;
};

std::string UrdfReader::attribute(const XMLElement& e, const char* name, const std::string& where) const {
  const char* value = e.Attribute(name);
  if (!value) fail(e.GetLineNum(), where, std::string("<") + e.Name() + "> needs the attribute '" + name + "'");
  return value;
}

/// "x y z" as three finite numbers within `range`, or `fallback` when the attribute is absent.
Eigen::Vector3d UrdfReader::triple(const XMLElement& e, const char* name, const Eigen::Vector3d& fallback, const NumberRange& range,
                                   const std::string& where) const {
  const char* value = e.Attribute(name);
  if (!value) return fallback;
  std::istringstream words(value);
  std::vector<std::string> parts;
  for (std::string word; words >> word && parts.size() <= 3;) parts.push_back(word);
  const std::string at = where + " " + e.Name() + " " + name;
  if (parts.size() != 3) fail(e.GetLineNum(), at, quote(value) + " is not three numbers");
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) {
    const std::optional<double> number = parseNumber(parts[k]);
    if (!number || !std::isfinite(*number)) fail(e.GetLineNum(), at, quote(parts[k]) + " is not a finite number");
    if (const std::string problem = rangeProblem(range, *number); !problem.empty()) fail(e.GetLineNum(), at, problem);
    v[k] = *number;
  }
  return v;
}

void UrdfReader::readLinks(const XMLElement& robot) {
  for (const XMLElement* link = robot.FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
    const std::string name = attribute(*link, "name", "link");
    if (!links_.emplace(name, link->GetLineNum()).second)
      fail(link->GetLineNum(), "link " + quote(name), "given twice (first at line " + std::to_string(links_[name]) + ")");
  }
  if (links_.empty()) fail(robot.GetLineNum(), "robot", "has no <link>");
}

UrdfJoint UrdfReader::readJoint(const XMLElement& e) const {
  UrdfJoint j;
  j.line = e.GetLineNum();
  j.name = attribute(e, "name", "joint");
  const std::string where = "joint " + quote(j.name);
  j.type = attribute(e, "type", where);
  if (j.type == "floating" || j.type == "planar" || j.type == "continuous")
    fail(j.line, where, "a " + j.type + " joint is not supported: Kinelab reads serial chains of revolute, prismatic and fixed joints");
  if (j.type != "revolute" && j.type != "prismatic" && j.type != "fixed")
    fail(j.line, where, "unknown joint type " + quote(j.type) + " (revolute, continuous, prismatic, fixed, floating or planar)");
  if (const XMLElement* mimic = e.FirstChildElement("mimic"))
    fail(mimic->GetLineNum(), where, "a mimic joint is not supported: its motion would not be a joint of its own");
  for (const char* end : {"parent", "child"}) {
    const XMLElement* link = e.FirstChildElement(end);
    if (!link) fail(j.line, where, std::string("needs a <") + end + " link=\"...\"/>");
    const std::string name = attribute(*link, "link", where);
    if (!links_.count(name)) fail(link->GetLineNum(), where + " " + end, "no link named " + quote(name));
    (std::string(end) == "parent" ? j.parent : j.child) = name;
  }
  if (const XMLElement* origin = e.FirstChildElement("origin")) {
    const Eigen::Vector3d xyz = triple(*origin, "xyz", Eigen::Vector3d::Zero(), ranges::kLength, where);
    const Eigen::Vector3d rpy = triple(*origin, "rpy", Eigen::Vector3d::Zero(), ranges::kAngle, where);
    j.origin.translation() = xyz;
    j.origin.linear() = rotationFromRpy(rpy.x(), rpy.y(), rpy.z());
  }
  if (j.type == "fixed") return j;
  if (const XMLElement* axis = e.FirstChildElement("axis")) {
    j.axis = triple(*axis, "xyz", Eigen::Vector3d::UnitX(), ranges::kLength, where);
    if (j.axis.norm() < 1e-9) fail(axis->GetLineNum(), where + " axis", "the axis is the zero vector");
    j.axis.normalize();
  }
  const XMLElement* limit = e.FirstChildElement("limit");
  if (!limit) fail(j.line, where, "a " + j.type + " joint needs <limit lower=\"...\" upper=\"...\"/>");
  const NumberRange& range = j.type == "revolute" ? ranges::kAngle : ranges::kLength;
  for (const char* bound : {"lower", "upper"}) {
    const std::optional<double> value = parseNumber(limit->Attribute(bound) ? limit->Attribute(bound) : "0");
    const std::string at = where + " limit " + bound;
    if (!value || !std::isfinite(*value)) fail(limit->GetLineNum(), at, quote(limit->Attribute(bound)) + " is not a finite number");
    if (const std::string problem = rangeProblem(range, *value); !problem.empty()) fail(limit->GetLineNum(), at, problem);
    (std::string(bound) == "lower" ? j.lower : j.upper) = *value;
  }
  if (j.lower > j.upper)
    fail(limit->GetLineNum(), where + " limit", "lower " + numberText(j.lower) + " > upper " + numberText(j.upper));
  return j;
}

/// The joints from the root link to the only leaf, in order, after checking the tree.
std::vector<const UrdfJoint*> UrdfReader::chain() const {
  std::map<std::string, const UrdfJoint*> parent_joint;
  std::map<std::string, int> children;
  for (const UrdfJoint& j : joints_) {
    if (const auto [at, fresh] = parent_joint.emplace(j.child, &j); !fresh)
      fail(j.line, "joint " + quote(j.name), "link " + quote(j.child) + " already has a parent joint, " + quote(at->second->name) + ": not a tree");
    ++children[j.parent];
  }
  std::vector<std::string> roots, leaves;
  for (const auto& [name, line] : links_) {
    if (!parent_joint.count(name)) roots.push_back(name);
    if (!children.count(name)) leaves.push_back(name);
  }
  const auto list = [](const std::vector<std::string>& names) {
    std::string text;
    for (const std::string& n : names) text += (text.empty() ? "" : ", ") + quote(n);
    return text;
  };
  if (roots.empty()) fail(links_.begin()->second, "robot", "every link has a parent joint: the joints make a loop");
  if (roots.size() > 1) fail(links_.at(roots[1]), "robot", "two or more root links (" + list(roots) + "): a robot has one");
  if (leaves.size() != 1)
    fail(links_.at(leaves.empty() ? roots[0] : leaves[1]), "robot",
         "several leaf links (" + list(leaves) + "): Kinelab reads one serial chain, from the root to the only leaf");
  std::vector<const UrdfJoint*> path;
  for (std::string link = leaves[0]; link != roots[0];) {
    const UrdfJoint* joint = parent_joint.at(link);
    if (path.size() > joints_.size()) fail(joint->line, "joint " + quote(joint->name), "the joints make a loop");
    path.push_back(joint);
    link = joint->parent;
  }
  if (path.size() != joints_.size()) {  // joints the walk did not meet lie on a loop apart from the chain
    for (const UrdfJoint& j : joints_)
      if (std::find(path.begin(), path.end(), &j) == path.end()) fail(j.line, "joint " + quote(j.name), "lies on a loop of links");
  }
  std::reverse(path.begin(), path.end());
  return path;
}

/// The chain as elementary transforms: each joint's origin, then its motion about (along) its
/// axis; an axis other than x, y or z is turned onto z and back around the joint's factor.
Robot UrdfReader::build(const std::string& name, const std::vector<const UrdfJoint*>& path) const {
  ElementaryTransformSequence ets;
  std::vector<Joint> joints;
  for (const UrdfJoint* j : path) {
    appendConstant(ets, j->origin);
    if (j->type == "fixed") continue;
    if (joints.size() == static_cast<std::size_t>(kMaxJoints))
      fail(j->line, "joint " + quote(j->name), "more than " + std::to_string(kMaxJoints) + " movable joints in the chain");
    const bool revolute = j->type == "revolute";
    const int index = static_cast<int>(joints.size());
    joints.push_back({j->name, revolute ? JointType::Revolute : JointType::Prismatic, j->lower, j->upper});
    int along = -1;
    for (int k = 0; k < 3; ++k)
      if (j->axis[k] == 1.0) along = k;
    if (along >= 0) {
      ets.push_back({revolute, static_cast<Axis>(along), 0.0, index});
      continue;
    }
    Eigen::Isometry3d onto_z = Eigen::Isometry3d::Identity();
    onto_z.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), j->axis).toRotationMatrix();
    appendConstant(ets, onto_z);
    ets.push_back({revolute, Axis::Z, 0.0, index});
    appendConstant(ets, onto_z.inverse());
  }
  if (joints.empty()) fail(path.empty() ? 0 : path.front()->line, "robot", "the chain from the root to the leaf has no revolute or prismatic joint");
  Robot::Info info;
  info.name = name;
  info.source = "URDF " + file_;
  try {
    return Robot::fromEts(info, joints, ets);
  } catch (const std::invalid_argument& e) {
    fail(path.front()->line, "robot", e.what());
  }
}

Robot UrdfReader::read(const std::string& text) {
  tinyxml2::XMLDocument document;
  if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    fail(document.ErrorLineNum(), "", std::string("not well-formed XML: ") + document.ErrorName());
  const XMLElement* robot = document.RootElement();
  if (!robot || std::string(robot->Name()) != "robot") fail(robot ? robot->GetLineNum() : 0, "", "a URDF file's root element is <robot>");
  const std::string name = robot->Attribute("name") ? robot->Attribute("name") : "urdf robot";
  readLinks(*robot);
  for (const XMLElement* joint = robot->FirstChildElement("joint"); joint; joint = joint->NextSiblingElement("joint"))
    joints_.push_back(readJoint(*joint));
  return build(name, chain());
}

}  // namespace

Robot parseUrdf(const std::string& text, const std::string& file) { return UrdfReader(file).read(text); }

Robot loadUrdfFile(const std::string& path) { return parseUrdf(readTextFile(path), path); }

bool isUrdfPath(const std::string& path) { return path.size() > 5 && path.ends_with(".urdf"); }

}  // namespace kinelab
