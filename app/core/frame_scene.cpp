// Framing cameras on what a view shows, and building the Scene of one frame.
#include "frame_scene.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "angles.hpp"
#include "caption_layout.hpp"
#include "convention_comparison.hpp"
#include "description_conversion.hpp"
#include "forward_kinematics.hpp"
#include "number_range.hpp"

namespace kinelab {
namespace {

std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", withoutNegativeZero(value, 12));
  return text;
}

void addBoxCorners(const Eigen::AlignedBox3d& box, std::vector<Eigen::Vector3d>& points) {
  for (int corner = 0; corner < 8; ++corner)
    points.push_back(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
}

/// The arm's frame origins with room for the procedural bodies around them, the tool, the meshes.
void addArmPoints(const SceneResults& r, const Eigen::VectorXd& q, std::vector<Eigen::Vector3d>& points) {
  const Robot& robot = r.document->robot;
  const FrameSet frames = linkFrames(robot, q);
  const Eigen::Vector3d pad = Eigen::Vector3d::Constant(0.06 * armScale(robot));
  for (const Eigen::Isometry3d& frame : frames.link)
    addBoxCorners(Eigen::AlignedBox3d(frame.translation() - pad, frame.translation() + pad), points);
  points.push_back(frames.tool.translation());
  if (!r.link_meshes) return;
  for (const LinkMesh& mesh : *r.link_meshes) {
    const Eigen::Matrix4d world_T_mesh = frames.link[mesh.link].matrix() * mesh.link_T_mesh.cast<double>();
    for (const Eigen::Vector3f& v : mesh.mesh->positions)
      points.push_back((world_T_mesh * v.cast<double>().homogeneous()).head<3>());
  }
}

/// The construction's row shown at q; none when it is not shown, is a step of another robot's, or
/// no table derives (the Robot panel says why).
std::optional<DhConstructionStep> shownConstructionStep(const Robot& robot, const ViewState& view,
                                                        const Eigen::VectorXd& q) {
  const std::optional<ViewState::Construction>& shown = view.construction;
  if (!shown || shown->both || shown->step < 1 || shown->step > robot.dof()) return std::nullopt;
  try {
    return constructionSteps(robot, *shown, q)[static_cast<std::size_t>(shown->step - 1)];
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

/// The construction's row said under the caption's first line, in presentation mode as in the
/// panel; or what the two conventions' frames are.
std::optional<std::string> constructionLine(const std::optional<DhConstructionStep>& step, const ViewState& view,
                                            int rows) {
  if (view.construction && view.construction->both)
    return std::string(
        "D-H frames in both conventions: S0, S1, ... the standard table's, M0, M1, ... the modified table's (pale)");
  if (!step) return std::nullopt;
  return std::string("D-H construction (") + dhConventionName(view.construction->convention) + "), row " +
         std::to_string(step->row) + " of " + std::to_string(rows) + ": " + step->sentence;
}

/// The caption's construction line as the camera frames for it: the longest row's, so that stepping
/// through the rows never puts the sentence over the arm.
std::optional<std::string> framingConstructionLine(const Robot& robot, const ViewState& view,
                                                   const Eigen::VectorXd& q) {
  if (!view.construction || view.construction->both) return constructionLine(std::nullopt, view, robot.dof());
  std::optional<std::string> longest;
  ViewState each = view;
  for (int row = 1; row <= robot.dof(); ++row) {
    each.construction->step = row;
    const std::optional<std::string> line = constructionLine(shownConstructionStep(robot, each, q), each, robot.dof());
    if (line && (!longest || line->size() > longest->size())) longest = line;
  }
  return longest;
}

/// The caption: the title and the time, and the construction's row (compact), then the joint
/// values and the description (full).
std::vector<std::string> caption(const SceneDocument& d, const Eigen::VectorXd& q, double t, CaptionStyle style,
                                 const std::optional<std::string>& construction) {
  if (style == CaptionStyle::Off) return {};
  std::ostringstream first, joints;
  first << d.name;
  if (d.motion) first << "   t = " << formatNumber(t) << " s of " << formatNumber(d.motion->path.duration()) << " s";
  std::vector<std::string> lines{first.str()};
  if (construction) lines.push_back(*construction);
  if (style == CaptionStyle::Compact) return lines;
  for (int i = 0; i < d.robot.dof(); ++i) {
    const Joint& joint = d.robot.joints()[i];
    joints << (i ? "  " : "") << joint.name << " = " << formatNumber(joint.isRevolute() ? radToDeg(q[i]) : q[i])
           << (joint.isRevolute() ? " deg" : " m");
  }
  lines.push_back(joints.str());
  if (!d.description.empty()) lines.push_back(d.description);
  return lines;
}

// Glyph heights at UI scale 1: the panels' font size, which reads at 1280x720 on a projector.
constexpr float kLabelPixels = 18.0f, kCaptionPixels = 20.0f;

}  // namespace

std::vector<Eigen::Vector3d> contentPoints(const SceneResults& r, const ViewState& view) {
  const SceneDocument& d = *r.document;
  const ViewOptions shown = drawnOptions(d.display.options, view.picture);
  std::vector<Eigen::Vector3d> points;
  const Eigen::VectorXd q = shownConfiguration(r, view);
  addArmPoints(r, q, points);
  if (shown[ViewItem::Ellipsoid]) {
    const Eigen::Matrix4d ellipsoid = ellipsoidTransform(d.robot, q);
    for (int axis = 0; axis < 3; ++axis)
      for (double side : {-1.0, 1.0})
        points.push_back((ellipsoid * (side * Eigen::Vector3d::Unit(axis)).homogeneous()).head<3>());
  }
  if (d.motion && shown[ViewItem::Path])
    for (int k = 0; k <= 200; ++k)
      points.push_back(d.motion->path.sample(d.motion->path.duration() * k / 200).position);
  if (d.motion && shown[ViewItem::Obstacles])
    for (const SphereObstacle& o : d.motion->clik.obstacles)
      for (int axis = 0; axis < 3; ++axis)
        for (double side : {-1.0, 1.0}) points.push_back(o.centre + side * o.radius * Eigen::Vector3d::Unit(axis));
  if (r.workspace && shown[ViewItem::Workspace])
    addBoxCorners(Eigen::AlignedBox3d(r.workspace->box_min, r.workspace->box_max), points);
  return points;
}

Camera cameraFor(const SceneResults& results, const ViewState& view, const CameraChoice& choice, double aspect,
                 double view_height) {
  // The content fits in the height the caption's panel leaves free, above or below it.
  const SceneDocument& d = *results.document;
  const Eigen::Vector2f size(static_cast<float>(aspect * view_height), static_cast<float>(view_height));
  const Eigen::VectorXd q = shownConfiguration(results, view);
  const std::optional<std::string> construction = framingConstructionLine(d.robot, view, q);
  const double share =
      captionHeightShare(caption(d, q, view.time, view.caption, construction), kCaptionPixels * view.text_scale, size);
  const bool top = isTopCorner(view.caption_corner);
  const double bottom = std::max(top ? 0.0 : share, view.reserved_bottom);
  Camera camera = framingCamera(choice.view, choice.projection, contentPoints(results, view), aspect, top ? share : 0.0,
                                std::min(bottom, 0.6));  // the arm keeps some of the view whatever covers it
  if (choice.azimuth) camera.azimuth = *choice.azimuth;
  if (choice.elevation) camera.elevation = *choice.elevation;
  if (choice.distance) camera.distance = *choice.distance;
  if (choice.target) camera.target = *choice.target;
  return camera;
}

std::vector<DhConstructionStep> constructionSteps(const Robot& robot, const ViewState::Construction& shown,
                                                  const Eigen::VectorXd& q) {
  const Robot table =
      withPrimaryDescription(robot, DescriptionKind::DenavitHartenberg, shown.convention, shown.rule).robot;
  return dhConstruction(table, q);
}

namespace {

/// Both conventions' frames at the shown q: the standard ones labelled S0, S1, ..., the modified
/// ones pale, M0, M1, ...; the robot's own link frames give way to them. False where no table
/// derives (the Robot panel says why): nothing drawn.
bool addBothConventions(SceneContent& content, ViewOptions& shown, const Robot& robot, DhSignRule rule) {
  try {
    const ConventionComparison both = compareConventions(robot, rule);
    const FrameSet standard = linkFrames(both.standard, content.q), modified = linkFrames(both.modified, content.q);
    for (std::size_t k = 0; k < standard.link.size(); ++k) {
      content.labelled_frames.push_back({standard.link[k], "S" + std::to_string(k)});
      content.ghost_frames.push_back({modified.link[k], "M" + std::to_string(k)});
    }
    shown[ViewItem::LinkFrames] = false;
    return true;
  } catch (const std::exception&) {  // no table derives (the Robot panel says why): none drawn
    return false;
  }
}

/// The student's frames from the first that differs, at the shown q, labelled 0', 1', ...
void addGhost(SceneContent& content, const Robot& robot, const ViewState::Ghost& ghost) {
  if (!ghost.table || ghost.table->dof() != robot.dof()) return;  // a check of the last robot's
  const std::vector<DhConstructionStep> steps = dhConstruction(*ghost.table, content.q);
  if (ghost.from == 0) content.ghost_frames.push_back({steps.front().before, "0'"});
  for (const DhConstructionStep& s : steps)
    if (s.row >= ghost.from) content.ghost_frames.push_back({s.after, std::to_string(s.row) + "'"});
}

}  // namespace

Scene frameScene(const SceneResults& r, const ViewState& view, SceneDetail detail) {
  const SceneDocument& d = *r.document;
  SceneContent content;
  content.robot = &d.robot;
  content.q = shownConfiguration(r, view);
  content.link_meshes = r.link_meshes.get();
  content.time = view.time;
  content.log = r.run ? &r.run->log : nullptr;
  if (r.run && r.run->runaway_time >= 0.0) content.trace_gap = {r.run->runaway_time, r.run->runaway_end};
  content.feasibility = r.feasibility.get();
  if (d.motion) {
    content.path = &d.motion->path;
    content.waypoints = &d.motion->plan.waypoints;
    for (const SegmentPlan& segment : d.motion->plan.segments)
      if (segment.kind == SegmentKind::ThreePointArc) content.via_points.push_back(segment.via);
    content.obstacles = &d.motion->clik.obstacles;
  }
  content.workspace_points =
      detail == SceneDetail::Preview && r.workspace_preview ? r.workspace_preview : r.workspace_points;
  content.workspace_surface = r.workspace_surface;
  content.reach = r.reach;
  if (view.jogging) content.target = view.target;
  if (view.highlight && view.highlight->joint >= 0 && view.highlight->joint < d.robot.dof())
    content.highlight = view.highlight;  // one of the last robot's: an edit may have removed it
  content.construction = shownConstructionStep(d.robot, view, content.q);
  if (content.construction) content.construction_convention = view.construction->convention;
  if (view.ghost) addGhost(content, d.robot, *view.ghost);
  ViewOptions shown = drawnOptions(d.display.options, view.picture);
  if (view.answer_hidden && d.robot.primary() == DescriptionKind::DenavitHartenberg)
    shown[ViewItem::LinkFrames] = false;  // the exercise's answer, drawn
  const bool both = view.construction && view.construction->both;
  const bool both_drawn = both && addBothConventions(content, shown, d.robot, view.construction->rule);
  const std::optional<std::string> line =
      both && !both_drawn ? std::nullopt : constructionLine(content.construction, view, d.robot.dof());
  content.caption = caption(d, content.q, view.time, view.caption, line);
  content.palette = view.dark ? ScenePalette::dark() : ScenePalette::light();
  Scene scene = buildScene(content, shown, view.camera);
  scene.pixel_scale = view.pixel_scale;
  scene.label_px = kLabelPixels * view.text_scale;
  scene.caption_px = kCaptionPixels * view.text_scale;
  scene.caption_corner = view.caption_corner;
  return scene;
}

}  // namespace kinelab
