// Scene files (YAML) into a robot, its run (scene_motion_reader.cpp) and how it is shown.
#include "scene_file.hpp"

#include <filesystem>
#include <stdexcept>

#include "robot_file.hpp"
#include "robot_library.hpp"
#include "urdf_file.hpp"
#include "yaml_fields.hpp"

namespace kinelab {
namespace {

std::vector<ViewItem> readViewItems(const Field& field) {
  std::vector<ViewItem> items;
  for (std::size_t i = 0; i < field.sequenceSize(kViewItemNames.size()); ++i) {
    const Field item = field.element(i);
    const std::string name = item.text();
    if (const std::string problem = viewItemProblem(name); !problem.empty()) item.fail(problem);
    items.push_back(*kViewItemNames.parse(name));
  }
  return items;
}

/// What a scene without a `display:` section shows: the views' items and density, the orbit
/// camera framed on the content, at the end of the path.
DisplaySettings defaultDisplay(const Path& path) {
  DisplaySettings display;
  display.time = path.duration();
  return display;
}

}  // namespace

DisplaySettings readDisplay(const Field& field, DisplaySettings display, const Path* path, const Units& units) {
  field.expectMap({"time", "camera", "projection", "azimuth", "elevation", "distance", "show", "hide", "cloud_colour",
                   "cloud_style", "workspace_samples"});
  if (field.has("time")) {
    if (!path) field.child("time").fail("a bare robot has no run to show a time of (a scene has)");
    display.time = field.child("time").number();
    if (const std::string problem = path->momentProblem(display.time); !problem.empty())
      field.child("time").fail(problem);
  }
  CameraChoice& camera = display.camera;
  if (field.has("camera")) camera.view = field.child("camera").choice(kViewKindNames);
  camera.projection =
      field.has("projection") ? field.child("projection").choice(kProjectionNames) : defaultProjection(camera.view);
  if (field.has("azimuth")) camera.azimuth = field.child("azimuth").number(ranges::kAngle, units.angle);
  if (field.has("elevation")) camera.elevation = field.child("elevation").number(ranges::kAngle, units.angle);
  if (field.has("distance")) camera.distance = field.child("distance").number(ranges::kViewDistance, units.length);
  if (field.has("show"))
    for (const ViewItem item : readViewItems(field.child("show"))) display.options[item] = true;
  if (field.has("hide"))
    for (const ViewItem item : readViewItems(field.child("hide"))) display.options[item] = false;
  if (field.has("cloud_colour")) display.cloud_colouring = field.child("cloud_colour").choice(kCloudColouringNames);
  if (field.has("cloud_style")) display.options.cloud_style = field.child("cloud_style").choice(kCloudStyleNames);
  if (field.has("workspace_samples"))
    display.workspace_samples = static_cast<long>(field.child("workspace_samples").number(ranges::kViewSamples));
  return display;
}

namespace {

/// The scene's robot: inline (a robot file's map), by preset name or robot file path (relative to
/// the scene file's folder), or a URDF to a tip (`{urdf: arm.urdf, tip: tool0}`); `reference` (a
/// path made absolute) and `tip` keep how, for writing back.
Robot readSceneRobot(const Field& field, const std::string& file, std::string& reference, std::string& tip) {
  std::string robot_name;
  if (field.isMap() && field.has("urdf")) {
    field.expectMap({"urdf", "tip"});
    robot_name = field.child("urdf").text();
    if (!isUrdfPath(robot_name)) field.child("urdf").fail(quote(robot_name) + " is not a URDF file (*.urdf)");
    if (field.has("tip")) tip = field.child("tip").text();
  } else if (field.isMap()) {
    return readRobot(field);
  } else {
    robot_name = field.text();
  }
  reference = robot_name;
  if (robot_name.find('/') != std::string::npos || robot_name.ends_with(".yaml") || isUrdfPath(robot_name)) {
    if (std::filesystem::path(robot_name).is_relative())
      robot_name = (std::filesystem::path(file).parent_path() / robot_name).string();
    reference = std::filesystem::absolute(robot_name).lexically_normal().string();
  }
  try {
    return loadRobot(robot_name, {tip, {}});  // as the file names it, for messages
  } catch (const FileError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    field.fail(e.what());
  }
}

}  // namespace

AuthoredScene parseSceneFile(const std::string& text, const std::string& file) {
  const Field root = parseYaml(text, file);
  if (!root.isMap()) root.fail("a scene file is a map with keys name, robot, units, initial, path and clik");
  root.expectMap({"name", "description", "robot", "units", "initial", "path", "clik", "obstacles", "display"});
  const Units units = readUnits(root.child("units"));

  const Field robot_field = root.child("robot");
  std::string robot_reference, robot_tip;
  Robot robot = readSceneRobot(robot_field, file, robot_reference, robot_tip);
  SceneMotion motion = readMotion(root, robot, nullptr, units);
  const Path& path = motion.path;
  DisplaySettings display = root.has("display") ? readDisplay(root.child("display"), defaultDisplay(path), &path, units)
                                                : defaultDisplay(path);
  return AuthoredScene{root.child("name").text(), root.has("description") ? root.child("description").text() : "",
                       std::move(robot),          std::move(robot_reference),
                       std::move(robot_tip),      std::move(motion),
                       std::move(display)};
}

AuthoredScene loadSceneFile(const std::string& path) { return parseSceneFile(readTextFile(path), path); }

std::vector<std::string> sceneNames() { return assetNames("scenes"); }

AuthoredScene loadScene(const std::string& name_or_path) {
  return loadSceneFile(resolveAsset("scenes", name_or_path, "scene file or built-in scene", "scenes"));
}

bool namesScene(const std::string& name_or_path) { return namesAssetOfKind("scenes", name_or_path, "path"); }

}  // namespace kinelab
