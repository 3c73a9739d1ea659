// Applying a render request over a loaded document and view.
#include "render_request.hpp"

#include <sstream>

#include "angles.hpp"
#include "usage_error.hpp"

namespace kinelab {

void applyRequest(const RenderRequest& r, SceneDocument& document, ViewState& view) {
  DisplaySettings& display = document.display;
  CameraChoice& camera = display.camera;
  if (r.camera) {
    camera.view = *r.camera;
    if (!r.projection) camera.projection = defaultProjection(*r.camera);
  }
  if (r.projection) camera.projection = *r.projection;
  if (r.azimuth_deg) camera.azimuth = degToRad(*r.azimuth_deg);
  if (r.elevation_deg) camera.elevation = degToRad(*r.elevation_deg);
  if (r.distance) camera.distance = r.distance;
  if (r.target) camera.target = r.target;
  view.camera.view = camera.view;
  view.camera.projection = camera.projection;
  view.text_scale = r.ui_scale;
  view.dark = r.dark;
  if (r.caption) view.caption = *r.caption;
  if (r.caption_corner) view.caption_corner = *r.caption_corner;
  for (const ViewItem item : r.show) display.options[item] = true;
  for (const ViewItem item : r.hide) display.options[item] = false;
  if (r.cloud_colour) display.cloud_colouring = *r.cloud_colour;
  if (r.cloud_style) display.options.cloud_style = *r.cloud_style;
  if (r.workspace_samples) display.workspace_samples = *r.workspace_samples;
  if (r.point_size) display.options.point_size = *r.point_size;
  if (r.cloud_opacity) display.options.cloud_opacity = *r.cloud_opacity;
  view.picture = display.options;  // the picture items asked for are the view's to draw
  if (r.time) {
    const double duration = documentDuration(document);
    if (*r.time < 0.0 || *r.time > duration) {
      std::ostringstream message;
      message << "--time " << *r.time << " s is outside the run [0, " << duration << "] s";
      throw UsageError(message.str());
    }
    display.time = view.time = *r.time;
  }
  if (r.q) {
    const Robot& robot = document.robot;
    if (static_cast<int>(r.q->size()) != robot.dof())
      throw UsageError("--q: " + robot.name() + " has " + std::to_string(robot.dof()) + " joints, " +
                       std::to_string(r.q->size()) + " values given");
    Eigen::VectorXd q(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) {
      const bool revolute = robot.joints()[i].isRevolute();
      q[i] = (*r.q)[i] * (r.degrees && revolute ? degToRad(1.0) : 1.0);
      requireInRange("--q: joint " + robot.joints()[i].name, revolute ? ranges::kAngle : ranges::kLength, q[i]);
    }
    view.pose = q;
    view.jogging = true;
  }
}

}  // namespace kinelab
