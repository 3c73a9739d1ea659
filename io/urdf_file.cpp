// URDF into a Robot: links and joints read, the tree checked, the chain to the tip walked.
#include "urdf_file.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "angles.hpp"
#include "forward_kinematics.hpp"
#include "kinematic_chain.hpp"
#include "number_range.hpp"
#include "orientation.hpp"
#include "package_path.hpp"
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

  bool movable() const { return type != "fixed"; }
};

/// A link: where it is written and its visuals, placed in its own frame (`link` is set later).
struct UrdfLink {
  int line = 0;
  std::vector<LinkVisual> visuals;
};

class UrdfReader {
 public:
  UrdfReader(std::string file, UrdfOptions options)
      : file_(std::move(file)), options_(std::move(options)), search_(packageSearchPath(options_.package_paths)) {}

  Robot read(const std::string& text);

 private:
  [[noreturn]] void fail(int line, const std::string& where, const std::string& message) const {
    throw FileError(file_, line, where, message);
  }
  std::string attribute(const XMLElement& e, const char* name, const std::string& where) const;
  std::vector<double> numbers(const XMLElement& e, const char* name, std::size_t count, const NumberRange& range,
                              const std::string& where) const;
  Eigen::Vector3d triple(const XMLElement& e, const char* name, const Eigen::Vector3d& fallback,
                         const NumberRange& range, const std::string& where) const;
  Eigen::Isometry3d origin(const XMLElement& parent, const std::string& where) const;
  void readMaterials(const XMLElement& robot);
  void readLinks(const XMLElement& robot);
  LinkVisual readVisual(const XMLElement& e, const std::string& where) const;
  void readGeometry(const XMLElement& geometry, const std::string& where, LinkVisual& visual) const;
  std::optional<Eigen::Vector3d> colour(const XMLElement& material, const std::string& where) const;
  UrdfJoint readJoint(const XMLElement& e) const;
  std::string leaf() const;
  void orderTree();
  std::vector<const UrdfJoint*> chain() const;
  Robot build(const std::string& name, const std::vector<const UrdfJoint*>& joints) const;
  std::vector<LinkVisual> placeVisuals(const Robot& robot, const std::vector<const UrdfJoint*>& path) const;

  std::string file_;
  UrdfOptions options_;
  std::vector<std::string> search_;
  std::map<std::string, UrdfLink> links_;
  std::vector<std::string> link_order_;               ///< as the file lists them: visuals keep that order
  std::map<std::string, Eigen::Vector3d> materials_;  ///< the robot's named colours
  std::vector<UrdfJoint> joints_;
  std::map<std::string, const UrdfJoint*> parent_joint_;       ///< link -> the joint it is the child of
  std::multimap<std::string, const UrdfJoint*> child_joints_;  ///< link -> the joints it is the parent of
  std::vector<std::string> top_down_;                          ///< every link, parents before children, from the root
};

std::string list(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + quote(n);
  return text;
}

std::string UrdfReader::attribute(const XMLElement& e, const char* name, const std::string& where) const {
  const char* value = e.Attribute(name);
  if (!value) fail(e.GetLineNum(), where, std::string("<") + e.Name() + "> needs the attribute '" + name + "'");
  return value;
}

/// The attribute as `count` finite numbers within `range` (the attribute must be there).
std::vector<double> UrdfReader::numbers(const XMLElement& e, const char* name, std::size_t count,
                                        const NumberRange& range, const std::string& where) const {
  const std::string value = attribute(e, name, where);
  std::istringstream words(value);
  std::vector<std::string> parts;
  for (std::string word; words >> word && parts.size() <= count;) parts.push_back(word);
  const std::string at = where + " " + e.Name() + " " + name;
  if (parts.size() != count)
    fail(e.GetLineNum(), at, quote(value) + " is not " + std::to_string(count) + (count == 1 ? " number" : " numbers"));
  std::vector<double> v;
  for (const std::string& part : parts) {
    const std::optional<double> number = parseNumber(part);
    if (!number || !std::isfinite(*number)) fail(e.GetLineNum(), at, quote(part) + " is not a finite number");
    if (const std::string problem = rangeProblem(range, *number); !problem.empty()) fail(e.GetLineNum(), at, problem);
    v.push_back(*number);
  }
  return v;
}

/// "x y z" as three finite numbers within `range`, or `fallback` when the attribute is absent.
Eigen::Vector3d UrdfReader::triple(const XMLElement& e, const char* name, const Eigen::Vector3d& fallback,
                                   const NumberRange& range, const std::string& where) const {
  if (!e.Attribute(name)) return fallback;
  const std::vector<double> v = numbers(e, name, 3, range, where);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

/// The <origin xyz rpy> child of `parent`, the identity without one.
Eigen::Isometry3d UrdfReader::origin(const XMLElement& parent, const std::string& where) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (const XMLElement* origin = parent.FirstChildElement("origin")) {
    const Eigen::Vector3d rpy = triple(*origin, "rpy", Eigen::Vector3d::Zero(), ranges::kAngle, where);
    T.linear() = rotationFromRpy(rpy.x(), rpy.y(), rpy.z());
    T.translation() = triple(*origin, "xyz", Eigen::Vector3d::Zero(), ranges::kLength, where);
  }
  return T;
}

/// A material's RGB (its alpha is not drawn): its own <color>, or the robot's material of its name.
std::optional<Eigen::Vector3d> UrdfReader::colour(const XMLElement& material, const std::string& where) const {
  if (const XMLElement* color = material.FirstChildElement("color")) {
    const std::vector<double> rgba = numbers(*color, "rgba", 4, ranges::kColourComponent, where + " material");
    return Eigen::Vector3d(rgba[0], rgba[1], rgba[2]);
  }
  const char* name = material.Attribute("name");
  const auto named = name ? materials_.find(name) : materials_.end();
  if (named == materials_.end()) return std::nullopt;  // a texture only, or a name the file never defines
  return named->second;
}

/// The robot's named colours: its own <material> elements, and those a visual defines with a
/// <color> (which, as in ROS, other visuals may then name).
void UrdfReader::readMaterials(const XMLElement& robot) {
  const auto define = [&](const XMLElement& m, const std::string& where) {
    const char* name = m.Attribute("name");
    if (!name || !m.FirstChildElement("color")) return;
    if (const std::optional<Eigen::Vector3d> rgb = colour(m, where)) materials_.emplace(name, *rgb);
  };
  for (const XMLElement* m = robot.FirstChildElement("material"); m; m = m->NextSiblingElement("material"))
    define(*m, "material " + quote(attribute(*m, "name", "material")));
  for (const XMLElement* link = robot.FirstChildElement("link"); link; link = link->NextSiblingElement("link"))
    for (const XMLElement* v = link->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual"))
      if (const XMLElement* m = v->FirstChildElement("material"))
        define(*m, "link " + quote(link->Attribute("name") ? link->Attribute("name") : "") + " visual");
}

void UrdfReader::readGeometry(const XMLElement& geometry, const std::string& where, LinkVisual& visual) const {
  const XMLElement* shape = geometry.FirstChildElement();
  if (!shape) fail(geometry.GetLineNum(), where, "<geometry> needs a mesh, box, cylinder or sphere");
  const std::string kind = shape->Name();
  const std::optional<VisualShape> parsed = kVisualShapeNames.parse(kind);
  if (!parsed) fail(shape->GetLineNum(), where, "unknown geometry <" + kind + "> (mesh, box, cylinder or sphere)");
  visual.shape = *parsed;
  const auto positive = [&](const char* name, std::size_t count) {
    std::vector<double> v = numbers(*shape, name, count, ranges::kLength, where);
    for (const double x : v)
      if (!(x > 0.0)) fail(shape->GetLineNum(), where + " " + kind + " " + name, "must be positive");
    return v;
  };
  if (visual.shape != VisualShape::Mesh) {  // URDF's own attributes: size, radius and length, radius
    std::vector<double> dimensions = visual.shape == VisualShape::Box ? positive("size", 3) : positive("radius", 1);
    if (visual.shape == VisualShape::Cylinder) dimensions.push_back(positive("length", 1)[0]);
    visual.scale = primitiveScale(visual.shape, dimensions);
    return;
  }
  const std::string uri = attribute(*shape, "filename", where);
  const std::optional<std::string> file = resolveMeshUri(uri, file_, search_);
  if (!file) {
    const std::string looked = !uri.starts_with("package://") ? "paths are relative to the URDF's folder"
                               : search_.empty() ? "no --package-path or ROS_PACKAGE_PATH given; looked beside the URDF"
                                                 : "looked in " + list(search_) + ", then beside the URDF";
    fail(shape->GetLineNum(), where + " mesh", "no such mesh file " + quote(uri) + " (" + looked + ")");
  }
  visual.mesh_file = *file;
  if (shape->Attribute("scale")) {
    const std::vector<double> scale = numbers(*shape, "scale", 3, ranges::kMeshScale, where);
    visual.scale = Eigen::Vector3d(scale[0], scale[1], scale[2]);
  }
}

LinkVisual UrdfReader::readVisual(const XMLElement& e, const std::string& where) const {
  LinkVisual visual;
  visual.origin = origin(e, where);
  const XMLElement* geometry = e.FirstChildElement("geometry");
  if (!geometry) fail(e.GetLineNum(), where, "<visual> needs a <geometry>");
  readGeometry(*geometry, where, visual);
  if (const XMLElement* material = e.FirstChildElement("material")) visual.colour = colour(*material, where);
  return visual;
}

void UrdfReader::readLinks(const XMLElement& robot) {
  for (const XMLElement* link = robot.FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
    const std::string name = attribute(*link, "name", "link");
    const std::string where = "link " + quote(name);
    const auto [at, fresh] = links_.emplace(name, UrdfLink{link->GetLineNum(), {}});
    if (!fresh) fail(link->GetLineNum(), where, "given twice (first at line " + std::to_string(at->second.line) + ")");
    link_order_.push_back(name);
    for (const XMLElement* v = link->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual"))
      at->second.visuals.push_back(readVisual(*v, where + " visual"));
  }
  if (links_.empty()) fail(robot.GetLineNum(), "robot", "has no <link>");
}

UrdfJoint UrdfReader::readJoint(const XMLElement& e) const {
  UrdfJoint j;
  j.line = e.GetLineNum();
  j.name = attribute(e, "name", "joint");
  const std::string where = "joint " + quote(j.name);
  j.type = attribute(e, "type", where);
  if (j.type == "floating" || j.type == "planar")
    fail(
        j.line, where,
        "a " + j.type +
            " joint is not supported: Kinelab reads serial chains of revolute, continuous, prismatic and fixed joints");
  if (j.type != "revolute" && j.type != "continuous" && j.type != "prismatic" && j.type != "fixed")
    fail(j.line, where,
         "unknown joint type " + quote(j.type) + " (revolute, continuous, prismatic, fixed, floating or planar)");
  if (const XMLElement* mimic = e.FirstChildElement("mimic"))
    fail(mimic->GetLineNum(), where, "a mimic joint is not supported: its motion would not be a joint of its own");
  for (const char* end : {"parent", "child"}) {
    const XMLElement* link = e.FirstChildElement(end);
    if (!link) fail(j.line, where, std::string("needs a <") + end + " link=\"...\"/>");
    const std::string name = attribute(*link, "link", where);
    if (!links_.count(name)) fail(link->GetLineNum(), where + " " + end, "no link named " + quote(name));
    (std::string(end) == "parent" ? j.parent : j.child) = name;
  }
  j.origin = origin(e, where);
  if (!j.movable()) return j;
  if (const XMLElement* axis = e.FirstChildElement("axis")) {
    j.axis = triple(*axis, "xyz", Eigen::Vector3d::UnitX(), ranges::kLength, where);
    if (j.axis.norm() < 1e-9) fail(axis->GetLineNum(), where + " axis", "the axis is the zero vector");
    j.axis.normalize();
  }
  if (j.type == "continuous") return j;  // any <limit> gives only effort and velocity
  const XMLElement* limit = e.FirstChildElement("limit");
  if (!limit) fail(j.line, where, "a " + j.type + " joint needs <limit lower=\"...\" upper=\"...\"/>");
  const NumberRange& range = j.type == "revolute" ? ranges::kAngle : ranges::kLength;
  for (const char* bound : {"lower", "upper"}) {
    const std::optional<double> value = parseNumber(limit->Attribute(bound) ? limit->Attribute(bound) : "0");
    const std::string at = where + " limit " + bound;
    if (!value || !std::isfinite(*value))
      fail(limit->GetLineNum(), at, quote(limit->Attribute(bound)) + " is not a finite number");
    if (const std::string problem = rangeProblem(range, *value); !problem.empty())
      fail(limit->GetLineNum(), at, problem);
    (std::string(bound) == "lower" ? j.lower : j.upper) = *value;
  }
  if (j.lower > j.upper)
    fail(limit->GetLineNum(), where + " limit", "lower " + numberText(j.lower) + " > upper " + numberText(j.upper));
  return j;
}

/// The chain's last link: the tip asked for, or the only leaf.
std::string UrdfReader::leaf() const {
  std::vector<std::string> leaves, names;
  for (const auto& [name, link] : links_) {
    names.push_back(name);
    if (!child_joints_.count(name)) leaves.push_back(name);
  }
  if (!options_.tip.empty()) {
    if (!links_.count(options_.tip))
      fail(0, "--tip", "no link named " + quote(options_.tip) + " (links: " + list(names) + ")");
    return options_.tip;
  }
  if (leaves.size() != 1)
    fail(links_.at(leaves.empty() ? names[0] : leaves[1]).line, "robot",
         "several leaf links (" + list(leaves) + "): Kinelab reads one serial chain; pick its end with --tip LINK");
  return leaves[0];
}

/// Checks the tree (one root, every link reached from it: a link on a loop of its own is not) and
/// lists its links top down, in time linear in the links (a 16 MB file may hold 100,000).
void UrdfReader::orderTree() {
  std::vector<std::string> roots;
  for (const auto& [name, link] : links_)
    if (!parent_joint_.count(name)) roots.push_back(name);
  if (roots.empty())
    fail(links_.begin()->second.line, "robot", "every link has a parent joint: the joints make a loop");
  if (roots.size() > 1)
    fail(links_.at(roots[1]).line, "robot", "two or more root links (" + list(roots) + "): a robot has one");
  top_down_ = {roots[0]};
  for (std::size_t next = 0; next < top_down_.size(); ++next) {
    const auto [first, last] = child_joints_.equal_range(top_down_[next]);
    for (auto it = first; it != last; ++it) top_down_.push_back(it->second->child);
  }
  if (top_down_.size() == links_.size()) return;
  const std::set<std::string> reached(top_down_.begin(), top_down_.end());
  for (const UrdfJoint& j : joints_)
    if (!reached.count(j.child)) fail(j.line, "joint " + quote(j.name), "lies on a loop of links");
}

/// The joints from the root link to the tip, in order.
std::vector<const UrdfJoint*> UrdfReader::chain() const {
  std::vector<const UrdfJoint*> path;
  for (std::string link = leaf(); link != top_down_.front(); link = path.back()->parent)
    path.push_back(parent_joint_.at(link));
  std::reverse(path.begin(), path.end());
  return path;
}

/// Each link's visuals on the body that carries it. Every frame is compared at q = 0, where the
/// URDF's link frames are products of joint origins and the model's come from linkFrames().
std::vector<LinkVisual> UrdfReader::placeVisuals(const Robot& robot, const std::vector<const UrdfJoint*>& path) const {
  std::map<std::string, int> chain_body;  // a chain link -> the body (0 = base) it belongs to
  chain_body[top_down_.front()] = 0;
  int body = 0;
  for (const UrdfJoint* j : path) chain_body[j->child] = j->movable() ? ++body : body;
  // Top down: each link's frame at q = 0 in the root's, and its carrier (off the chain: its parent's).
  struct Placement {
    int carrier = 0;
    Eigen::Isometry3d root_T_link = Eigen::Isometry3d::Identity();
  };
  std::map<std::string, Placement> placed{{top_down_.front(), {}}};
  for (std::size_t k = 1; k < top_down_.size(); ++k) {
    const UrdfJoint& j = *parent_joint_.at(top_down_[k]);
    const Placement& parent = placed.at(j.parent);
    const auto on_chain = chain_body.find(j.child);
    placed[j.child] = {on_chain != chain_body.end() ? on_chain->second : parent.carrier, parent.root_T_link * j.origin};
  }
  const FrameSet home = linkFrames(robot, Eigen::VectorXd::Zero(robot.dof()));
  std::vector<LinkVisual> visuals;
  for (const std::string& name : link_order_) {
    const Placement& at = placed.at(name);
    const Eigen::Isometry3d body_T_link = home.link[static_cast<std::size_t>(at.carrier)].inverse() * at.root_T_link;
    for (LinkVisual visual : links_.at(name).visuals) {
      visual.link = at.carrier;
      visual.origin = body_T_link * visual.origin;
      visuals.push_back(visual);
    }
  }
  return visuals;
}

/// The chain as elementary transforms: each joint's origin, then its motion about (along) its
/// axis; an axis other than x, y or z is turned onto z and back around the joint's factor.
Robot UrdfReader::build(const std::string& name, const std::vector<const UrdfJoint*>& path) const {
  ElementaryTransformSequence ets;
  std::vector<Joint> joints;
  for (const UrdfJoint* j : path) {
    appendConstant(ets, j->origin);
    if (!j->movable()) continue;
    if (joints.size() == static_cast<std::size_t>(kMaxJoints))
      fail(j->line, "joint " + quote(j->name),
           "more than " + std::to_string(kMaxJoints) + " movable joints in the chain");
    const bool revolute = j->type != "prismatic";
    const int index = static_cast<int>(joints.size());
    joints.push_back(j->type == "continuous"
                         ? Joint::unlimited(j->name)
                         : Joint{j->name, revolute ? JointType::Revolute : JointType::Prismatic, j->lower, j->upper});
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
  if (joints.empty())
    fail(path.empty() ? 0 : path.front()->line, "robot",
         "the chain from the root to the tip has no revolute, continuous or prismatic joint");
  Robot::Info info;
  info.name = name;
  info.source = "URDF " + file_;
  try {
    const Robot bare = Robot::fromEts(info, joints, ets);
    info.visuals = placeVisuals(bare, path);
    return Robot::fromEts(std::move(info), std::move(joints), std::move(ets));
  } catch (const std::invalid_argument& e) {
    fail(path.front()->line, "robot", e.what());
  }
}

Robot UrdfReader::read(const std::string& text) {
  tinyxml2::XMLDocument document;
  if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    fail(document.ErrorLineNum(), "", std::string("not well-formed XML: ") + document.ErrorName());
  const XMLElement* robot = document.RootElement();
  if (!robot || std::string(robot->Name()) != "robot")
    fail(robot ? robot->GetLineNum() : 0, "", "a URDF file's root element is <robot>");
  const std::string name = robot->Attribute("name") ? robot->Attribute("name") : "urdf robot";
  readMaterials(*robot);
  readLinks(*robot);
  for (const XMLElement* joint = robot->FirstChildElement("joint"); joint; joint = joint->NextSiblingElement("joint"))
    joints_.push_back(readJoint(*joint));
  for (const UrdfJoint& j : joints_) {
    if (const auto [at, fresh] = parent_joint_.emplace(j.child, &j); !fresh)
      fail(j.line, "joint " + quote(j.name),
           "link " + quote(j.child) + " already has a parent joint, " + quote(at->second->name) + ": not a tree");
    child_joints_.emplace(j.parent, &j);
  }
  orderTree();
  return build(name, chain());
}

}  // namespace

Robot parseUrdf(const std::string& text, const std::string& file, const UrdfOptions& options) {
  return UrdfReader(file, options).read(text);
}

Robot loadUrdfFile(const std::string& path, const UrdfOptions& options) {
  return parseUrdf(readTextFile(path), path, options);
}

bool isUrdfPath(const std::string& path) { return path.size() > 5 && path.ends_with(".urdf"); }

}  // namespace kinelab
