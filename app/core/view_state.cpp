// The view a document opens with, and the configuration it shows.
#include "view_state.hpp"

namespace kinelab {

ViewState initialView(const SceneDocument& document) {
  ViewState view;
  view.time = document.display.time;
  view.pose = restConfiguration(document);
  view.jogging = !document.motion;
  view.camera.view = document.display.camera.view;
  view.camera.projection = document.display.camera.projection;
  view.picture = document.display.options;
  return view;
}

Eigen::VectorXd shownConfiguration(const SceneResults& results, const ViewState& view) {
  const Robot& robot = results.document->robot;
  // A pose from before an edit that changed the joint count is no pose of this robot.
  const Eigen::VectorXd pose = view.pose.size() == robot.dof() ? view.pose : restConfiguration(*results.document);
  if (view.jogging || !results.run) return pose;
  return configurationAt(&results.run->log, robot.dof(), view.time, pose);
}

}  // namespace kinelab
