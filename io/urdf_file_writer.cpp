// Writing URDF with tinyxml2's printer (which escapes names) and numbers that read back exactly.
#include "urdf_file_writer.hpp"

#include <tinyxml2.h>

#include <filesystem>

#include "atomic_file.hpp"
#include "orientation.hpp"
#include "text_file.hpp"
#include "yaml_emit.hpp"

namespace kinelab {
namespace {

std::string triple(const Eigen::Vector3d& v) {
  return emit::number(v.x()) + " " + emit::number(v.y()) + " " + emit::number(v.z());
}

class UrdfWriter {
 public:
  UrdfWriter(const Robot& robot, std::string folder) : robot_(robot), folder_(std::move(folder)) {}

  std::string text();

 private:
  void origin(const Eigen::Isometry3d& T);
  void link(const std::string& name, int body, const Eigen::Isometry3d& urdf_T_body);
  void geometry(const LinkVisual& visual);
  void joint(int index, const Eigen::Isometry3d& origin);
  static std::string linkName(int body) { return body == 0 ? "base_link" : "link" + std::to_string(body); }

  const Robot& robot_;
  std::string folder_;
  tinyxml2::XMLPrinter out_;
  int materials_ = 0;
};

void UrdfWriter::origin(const Eigen::Isometry3d& T) {
  const EulerAngles rpy = rpyFromRotation(T.linear());
  out_.OpenElement("origin");
  out_.PushAttribute("xyz", triple(T.translation()).c_str());
  out_.PushAttribute("rpy", triple(Eigen::Vector3d(rpy.first, rpy.second, rpy.third)).c_str());
  out_.CloseElement();
}

void UrdfWriter::geometry(const LinkVisual& visual) {
  out_.OpenElement("geometry");
  out_.OpenElement(visualShapeName(visual.shape));
  if (visual.shape == VisualShape::Mesh) {
    out_.PushAttribute("filename", pathRelativeTo(folder_, visual.mesh_file).c_str());
    out_.PushAttribute("scale", triple(visual.scale).c_str());
  } else if (visual.shape == VisualShape::Box) {
    out_.PushAttribute("size", triple(visual.scale).c_str());
  } else {  // URDF's radius, and a cylinder's length
    const std::vector<double> dimensions = primitiveDimensions(visual.shape, visual.scale);
    out_.PushAttribute("radius", emit::number(dimensions[0]).c_str());
    if (dimensions.size() > 1) out_.PushAttribute("length", emit::number(dimensions[1]).c_str());
  }
  out_.CloseElement();
  out_.CloseElement();
}

/// The URDF link of body `body`, its visuals placed by `urdf_T_body` (the model's link frame in
/// the URDF link's frame).
void UrdfWriter::link(const std::string& name, int body, const Eigen::Isometry3d& urdf_T_body) {
  out_.OpenElement("link");
  out_.PushAttribute("name", name.c_str());
  for (const LinkVisual& visual : robot_.visuals()) {
    if (visual.link != body) continue;
    out_.OpenElement("visual");
    origin(urdf_T_body * visual.origin);
    geometry(visual);
    if (visual.colour) {
      out_.OpenElement("material");
      out_.PushAttribute("name", ("colour" + std::to_string(++materials_)).c_str());
      out_.OpenElement("color");
      out_.PushAttribute("rgba", (triple(*visual.colour) + " 1").c_str());
      out_.CloseElement();
      out_.CloseElement();
    }
    out_.CloseElement();
  }
  out_.CloseElement();
}

void UrdfWriter::joint(int index, const Eigen::Isometry3d& joint_origin) {
  const Joint& j = robot_.joints()[static_cast<std::size_t>(index)];
  out_.OpenElement("joint");
  out_.PushAttribute("name", j.name.c_str());
  out_.PushAttribute("type", j.continuous ? "continuous" : jointTypeName(j.type));
  out_.OpenElement("parent");
  out_.PushAttribute("link", linkName(index).c_str());
  out_.CloseElement();
  out_.OpenElement("child");
  out_.PushAttribute("link", linkName(index + 1).c_str());
  out_.CloseElement();
  origin(joint_origin);
  out_.OpenElement("axis");
  out_.PushAttribute(
      "xyz",
      triple(Eigen::Vector3d::Unit(static_cast<int>(robot_.links()[static_cast<std::size_t>(index)].axis))).c_str());
  out_.CloseElement();
  if (!j.continuous) {  // URDF wants effort and velocity too; Kinelab does not model them (0: unknown)
    out_.OpenElement("limit");
    out_.PushAttribute("lower", emit::number(j.lower).c_str());
    out_.PushAttribute("upper", emit::number(j.upper).c_str());
    out_.PushAttribute("effort", "0");
    out_.PushAttribute("velocity", "0");
    out_.CloseElement();
  }
  out_.CloseElement();
}

/// URDF link i is the model's joint frame i after its motion; the model's link frame i lies at
/// `after` in it. Joint i's origin runs from the previous URDF link to joint frame i, with the
/// offset's motion folded in (URDF has no offsets): origin_i = after_{i-1} before_i motion(offset_i).
std::string UrdfWriter::text() {
  out_.PushDeclaration("xml version=\"1.0\"");
  out_.PushComment((" Written by Kinelab from " + robot_.name() + " (" + robot_.source() + "). ").c_str());
  out_.OpenElement("robot");
  out_.PushAttribute("name", robot_.name().c_str());
  link(linkName(0), 0, robot_.base());
  Eigen::Isometry3d previous_after = robot_.base();
  for (int i = 0; i < robot_.dof(); ++i) {
    const ChainLink& chain_link = robot_.links()[static_cast<std::size_t>(i)];
    link(linkName(i + 1), i + 1, chain_link.after);
    joint(i, previous_after * chain_link.before * jointMotion(chain_link, chain_link.offset));
    previous_after = chain_link.after;
  }
  out_.OpenElement("link");
  out_.PushAttribute("name", "tool");
  out_.CloseElement();
  std::string tool_joint = "tool_joint";  // a name no joint of the robot has
  for (const Joint& j : robot_.joints())
    if (j.name == tool_joint) tool_joint += "_fixed";
  out_.OpenElement("joint");
  out_.PushAttribute("name", tool_joint.c_str());
  out_.PushAttribute("type", "fixed");
  out_.OpenElement("parent");
  out_.PushAttribute("link", linkName(robot_.dof()).c_str());
  out_.CloseElement();
  out_.OpenElement("child");
  out_.PushAttribute("link", "tool");
  out_.CloseElement();
  origin(previous_after * robot_.tool());
  out_.CloseElement();
  out_.CloseElement();
  return out_.CStr();
}

}  // namespace

std::string urdfText(const Robot& robot, const std::string& folder) { return UrdfWriter(robot, folder).text(); }

void saveUrdfFile(const Robot& robot, const std::string& path) {
  writeFileAtomically(path, urdfText(robot, std::filesystem::absolute(path).parent_path().string()));
}

}  // namespace kinelab
