// Robot files (YAML) into validated Robot models.
#include "robot_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "angles.hpp"
#include "ets_text.hpp"
#include "rigid_transform.hpp"
#include "yaml_fields.hpp"

namespace kinelab {
namespace {

/// More factors than this are refused: a 64-joint arm with six constants per joint needs ~450.
constexpr std::size_t kMaxEtsFactors = 1000;
/// More meshes than this are refused: a few per link are plenty.
constexpr std::size_t kMaxVisuals = 256;

/// A transform: `matrix` (4 x 4 homogeneous), or `translation` with `rotation` (3 x 3) or `rpy`.
Eigen::Isometry3d readTransform(const Field& field, const Units& units) {
  field.expectMap({"matrix", "translation", "rotation", "rpy"});
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  Field rotation_field = field;
  if (field.has("matrix")) {
    if (field.has("translation") || field.has("rotation") || field.has("rpy"))
      field.fail("give either 'matrix' or 'translation' with 'rotation'/'rpy', not both");
    const Field matrix = field.child("matrix");
    if (matrix.sequenceSize() != 4) matrix.fail("expected 4 rows of 4 numbers");
    for (int r = 0; r < 4; ++r) {
      const std::vector<double> row = matrix.element(r).numbers(4);
      for (int c = 0; c < 4; ++c) M(r, c) = row[c];
      if (r < 3) M(r, 3) = matrix.element(r).element(3).number(ranges::kLength, units.length);
    }
    if ((M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-12)
      matrix.element(3).fail("last row of a homogeneous transform must be [0, 0, 0, 1]");
    rotation_field = matrix;
  } else {
    if (field.has("rotation") && field.has("rpy")) field.fail("give 'rotation' or 'rpy', not both");
    if (field.has("translation")) {
      const std::vector<double> t = field.child("translation").numbers(3, ranges::kLength, units.length);
      M.block<3, 1>(0, 3) = Eigen::Vector3d(t[0], t[1], t[2]);
    }
    if (field.has("rotation")) {
      rotation_field = field.child("rotation");
      if (rotation_field.sequenceSize() != 3) rotation_field.fail("expected 3 rows of 3 numbers");
      for (int r = 0; r < 3; ++r) {
        const std::vector<double> row = rotation_field.element(r).numbers(3);
        for (int c = 0; c < 3; ++c) M(r, c) = row[c];
      }
    } else if (field.has("rpy")) {
      const std::vector<double> rpy = field.child("rpy").numbers(3, ranges::kAngle, units.angle);
      M.topLeftCorner<3, 3>() = rotationFromRpy(rpy[0], rpy[1], rpy[2]);
    }
  }
  const std::string defect = rotationDefect(M.topLeftCorner<3, 3>());
  if (!defect.empty()) rotation_field.fail(defect);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = M.topLeftCorner<3, 3>();
  T.translation() = M.block<3, 1>(0, 3);
  return T;
}

std::vector<Joint> readJoints(const Field& field, const Units& units) {
  const std::size_t count = field.sequenceSize(kMaxJoints);
  if (count == 0) field.fail("a robot needs at least one joint (zero joints given)");
  std::vector<Joint> joints;
  for (std::size_t i = 0; i < count; ++i) {
    const Field j = field.element(i);
    j.expectMap({"name", "type", "limits"});
    Joint joint;
    joint.name = j.child("name").text();
    for (const Joint& other : joints)
      if (other.name == joint.name) j.child("name").fail("joint name " + quote(joint.name) + " is used twice");
    const std::string type = j.child("type").choice({"revolute", "prismatic", "continuous"});
    if (type == "continuous") {  // a revolute joint without limits
      if (j.has("limits")) j.child("limits").fail("a continuous joint has no limits (make it revolute to give some)");
      joints.push_back(Joint::unlimited(joint.name));
      continue;
    }
    joint.type = *kJointTypeNames.parse(type);
    const Field limits = j.child("limits");
    const double scale = joint.isRevolute() ? units.angle : units.length;
    const std::vector<double> lu = limits.numbers(2, joint.isRevolute() ? ranges::kAngle : ranges::kLength, scale);
    joint.lower = lu[0];
    joint.upper = lu[1];
    if (lu[0] > lu[1])
      limits.fail("lower " + numberText(lu[0] / scale) + " > upper " + numberText(lu[1] / scale) +
                  " (limits are [lower, upper])");
    joints.push_back(joint);
  }
  return joints;
}

DhTable readDh(const Field& field, const std::vector<Joint>& joints, const Units& units) {
  field.expectMap({"convention", "rows"});
  DhTable table;
  table.convention = field.child("convention").choice(kDhConventionNames);
  const Field rows = field.child("rows");
  if (rows.sequenceSize() != joints.size())
    rows.fail("has " + std::to_string(rows.sequenceSize()) + " rows for " + std::to_string(joints.size()) +
              " joints (one row per joint, in order)");
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const Field row = rows.element(i);
    DhRow r;
    if (joints[i].isRevolute()) {
      row.expectMap({"a", "alpha", "d", "offset"});
      r.d = row.child("d").number(ranges::kLength, units.length);
      r.theta = row.has("offset") ? row.child("offset").number(ranges::kAngle, units.angle) : 0.0;
    } else {
      row.expectMap({"a", "alpha", "theta", "offset"});
      r.theta = row.child("theta").number(ranges::kAngle, units.angle);
      r.d = row.has("offset") ? row.child("offset").number(ranges::kLength, units.length) : 0.0;
    }
    r.a = row.child("a").number(ranges::kLength, units.length);
    r.alpha = row.child("alpha").number(ranges::kAngle, units.angle);
    table.rows.push_back(r);
  }
  return table;
}

/// "Rz(q1)", "tx(0.5)", "Rx(180)", "Rz(q1 + 90)": rotation/translation, axis, constant or joint (+ offset).
ElementaryTransformSequence readEts(const Field& field, const std::vector<Joint>& joints, const Units& units) {
  ElementaryTransformSequence ets;
  const std::size_t count = field.sequenceSize(kMaxEtsFactors);
  for (std::size_t k = 0; k < count; ++k) {
    const Field f = field.element(k);
    const std::string text = f.text();
    const EtsParse parsed = parseEtsFactor(text);
    if (!parsed.factor)
      f.fail(quote(text) +
             " is not an elementary transform like Rz(q1), tx(0.5), Rx(180) or Rz(q1 + 90): " + parsed.problem);
    ElementaryTransform e;
    e.rotation = parsed.factor->rotation;
    e.axis = parsed.factor->axis;
    e.value = parsed.factor->value * (e.rotation ? units.angle : units.length);
    if (const std::string problem = rangeProblem(e.rotation ? ranges::kAngle : ranges::kLength, e.value);
        !problem.empty())
      f.fail(problem);
    if (!parsed.factor->joint.empty()) {
      const auto joint =
          std::find_if(joints.begin(), joints.end(), [&](const Joint& j) { return j.name == parsed.factor->joint; });
      if (joint == joints.end()) f.fail(quote(text) + ": no joint named " + quote(parsed.factor->joint));
      e.joint = static_cast<int>(joint - joints.begin());
    }
    ets.push_back(e);
  }
  return ets;
}

ScrewModel readScrews(const Field& field, const std::vector<Joint>& joints, const Units& units) {
  field.expectMap({"axes", "home"});
  ScrewModel model;
  const Field axes = field.child("axes");
  if (axes.sequenceSize() != joints.size())
    axes.fail("has " + std::to_string(axes.sequenceSize()) + " screw axes for " + std::to_string(joints.size()) +
              " joints");
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const Field axis = axes.element(i);
    axis.expectNumberCount(6);
    Vector6d S;
    for (int k = 0; k < 3; ++k)
      S[k] = axis.element(k).number();  // omega: checked as a unit vector (or zero) by the model
    for (int k = 3; k < 6; ++k) S[k] = axis.element(k).number(ranges::kLength, units.length);
    model.axes.push_back(S);
  }
  model.home = readTransform(field.child("home"), units);
  return model;
}

/// A visual's shape: `mesh: file` (relative to the robot file's folder; it must exist) with an
/// optional `scale: s | [sx, sy, sz]`, or one primitive, centred on its origin: `box: [x, y, z]`,
/// `cylinder: [radius, length]` (along z) or `sphere: radius`, in the file's length unit.
void readVisualShape(const Field& entry, const Units& units, LinkVisual& visual) {
  std::vector<VisualShape> given;
  for (const auto& [shape, name] : kVisualShapeNames.entries)
    if (entry.has(name)) given.push_back(shape);
  if (given.size() != 1) entry.fail("a visual needs exactly one of mesh, box, cylinder or sphere");
  visual.shape = given[0];
  const Field shape = entry.child(visualShapeName(visual.shape));
  if (visual.shape != VisualShape::Mesh && entry.has("scale"))
    entry.child("scale").fail("scale is for meshes; a primitive's size is its own");
  if (visual.shape != VisualShape::Mesh) {  // a sphere's one dimension is a number, the others a list
    const std::size_t count = primitiveDimensionCount(visual.shape);
    const std::vector<double> dimensions = count == 1 ? std::vector<double>{shape.number(ranges::kLength, units.length)}
                                                      : shape.numbers(count, ranges::kLength, units.length);
    for (const double x : dimensions)
      if (!(x > 0.0)) shape.fail("a " + std::string(visualShapeName(visual.shape)) + "'s dimensions must be positive");
    visual.scale = primitiveScale(visual.shape, dimensions);
    return;
  }
  const std::filesystem::path folder = std::filesystem::path(entry.file()).parent_path();
  const std::filesystem::path mesh = shape.text();
  visual.mesh_file = (mesh.is_relative() ? folder / mesh : mesh).lexically_normal().string();
  std::error_code error;  // a name too long for the system is "no such file" too, not an exception
  if (!std::filesystem::is_regular_file(visual.mesh_file, error))
    shape.fail("no such mesh file " + quote(visual.mesh_file));
  if (!entry.has("scale")) return;
  const Field scale = entry.child("scale");
  if (scale.isSequence()) {
    const std::vector<double> s = scale.numbers(3, ranges::kMeshScale);
    visual.scale = Eigen::Vector3d(s[0], s[1], s[2]);
  } else {
    visual.scale = Eigen::Vector3d::Constant(scale.number(ranges::kMeshScale));
  }
}

/// Shapes per link: `{link: i, SHAPE, origin: {translation, rpy}, colour: [r, g, b]}`.
std::vector<LinkVisual> readVisuals(const Field& field, std::size_t joint_count, const Units& units) {
  std::vector<LinkVisual> visuals;
  const std::size_t count = field.sequenceSize(kMaxVisuals);
  for (std::size_t i = 0; i < count; ++i) {
    const Field entry = field.element(i);
    entry.expectMap({"link", "mesh", "box", "cylinder", "sphere", "origin", "scale", "colour"});
    LinkVisual visual;
    const double link = entry.child("link").number();
    if (link != std::floor(link) || link < 0 || link > static_cast<double>(joint_count))
      entry.child("link").fail("expected a link number from 0 (the base) to " + std::to_string(joint_count));
    visual.link = static_cast<int>(link);
    readVisualShape(entry, units, visual);
    if (entry.has("origin")) visual.origin = readTransform(entry.child("origin"), units);
    if (entry.has("colour")) {
      const Field colour = entry.child("colour");
      const std::vector<double> c = colour.numbers(3, ranges::kColourComponent);
      visual.colour = Eigen::Vector3d(c[0], c[1], c[2]);
    }
    visuals.push_back(visual);
  }
  return visuals;
}

}  // namespace

Robot parseRobotFile(const std::string& text, const std::string& file) { return readRobot(parseYaml(text, file)); }

Robot readRobot(const Field& root) {
  if (!root.isMap()) root.fail("a robot file is a map with keys name, source, units, joints and dh/ets/screws");
  root.expectMap({"name", "source", "units", "joints", "dh", "ets", "screws", "base", "tool", "visuals"});
  const Units units = readUnits(root.child("units"));
  Robot::Info info;
  info.name = root.child("name").text();
  info.source = root.has("source") ? root.child("source").text() : "";
  if (root.has("base")) info.base = readTransform(root.child("base"), units);
  if (root.has("tool")) info.tool = readTransform(root.child("tool"), units);
  std::vector<Joint> joints = readJoints(root.child("joints"), units);
  if (root.has("visuals")) info.visuals = readVisuals(root.child("visuals"), joints.size(), units);

  const int descriptions = int(root.has("dh")) + int(root.has("ets")) + int(root.has("screws"));
  if (descriptions != 1)
    root.fail("give exactly one kinematic description: dh, ets or screws (" + std::to_string(descriptions) + " given)");
  if (root.has("dh")) {
    const Field dh = root.child("dh");
    DhTable table = readDh(dh, joints, units);
    return buildAt(dh, [&] { return Robot::fromDh(info, joints, table); });
  }
  if (root.has("ets")) {
    const Field ets_field = root.child("ets");
    ElementaryTransformSequence ets = readEts(ets_field, joints, units);
    return buildAt(ets_field, [&] { return Robot::fromEts(info, joints, ets); });
  }
  const Field screws = root.child("screws");
  ScrewModel model = readScrews(screws, joints, units);
  return buildAt(screws, [&] { return Robot::fromScrews(info, joints, model); });
}

Robot loadRobotFile(const std::string& path) { return parseRobotFile(readTextFile(path), path); }

StudentTable loadStudentTable(const std::string& path) {
  const Field root = parseYaml(readTextFile(path), path);
  Robot robot = readRobot(root);  // first: it names a file that is no robot file
  if (!robot.dh()) throw std::invalid_argument(path + ": the student's file has no D-H table (dh:)");
  return {std::move(robot), root.has("base"), root.has("tool")};
}

}  // namespace kinelab
