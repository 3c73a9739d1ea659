// Pose & Jacobian panel: the tool pose as a matrix and as angles (with the representation
// singularity explained), the geometric and analytical Jacobians, singular values and
// manipulability, and the view toggles that go with them.
#include <imgui.h>

#include "angles.hpp"
#include "forward_kinematics.hpp"
#include "jacobian.hpp"
#include "orientation.hpp"
#include "panels.hpp"
#include "widgets.hpp"

namespace kinelab {
namespace {

void angles(const char* name, const EulerAngles& a, const char* labels) {
  ImGui::Text("%s: %s = %.2f, %.2f, %.2f deg", name, labels, a.first * kDegreesPerRadian, a.second * kDegreesPerRadian,
              a.third * kDegreesPerRadian);
  if (a.singular) {
    ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(190, 90, 0, 255));
    ImGui::TextWrapped("%s", a.note.c_str());
    ImGui::PopStyleColor();
  }
}

}  // namespace

void posePanel(AppState& state) {
  const Robot& robot = state.open.results->document->robot;
  const Eigen::VectorXd q = shownConfiguration(state);
  const Eigen::Isometry3d pose = forwardKinematics(robot, q);
  ImGui::TextDisabled("base_T_tool");
  matrixTable("pose", pose.matrix(), 4);
  angles("ZYZ", zyzFromRotation(pose.linear()), "phi theta psi");
  angles("RPY", rpyFromRotation(pose.linear()), "roll pitch yaw");
  const Matrix6Xd J = geometricJacobian(robot, q);
  const JacobianAnalysis analysis = analyzeJacobian(J);
  ImGui::Text("manipulability %.4g, condition %.4g, rank %d of %d", analysis.manipulability, analysis.condition_number,
              analysis.rank, static_cast<int>(std::min(J.rows(), J.cols())));
  std::string values;
  char text[32];
  for (int k = 0; k < analysis.singular_values.size(); ++k) {
    std::snprintf(text, sizeof text, "%s%.4g", k ? ", " : "", analysis.singular_values[k]);
    values += text;
  }
  ImGui::TextWrapped("singular values: %s", values.c_str());
  const JacobianAnalysis position = analyzeJacobian(J.topRows(3));
  if (position.rank < std::min(3, robot.dof())) {
    ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(200, 0, 0, 255));
    ImGui::TextWrapped("singular: the tool cannot move in every direction here (position Jacobian rank %d)",
                       position.rank);
    ImGui::PopStyleColor();
  }
  if (ImGui::TreeNode("geometric Jacobian J_base (rows vx vy vz wx wy wz)")) {
    matrixTable("J", J, 3);
    ImGui::TreePop();
  }
  if (ImGui::TreeNode("analytical Jacobian (ZYZ)")) {
    const AnalyticalJacobian A = analyticalJacobian(robot, q, EulerConvention::Zyz);
    if (A.defined)
      matrixTable("JA", A.J, 3);
    else
      ImGui::TextWrapped("undefined: %s", A.reason.c_str());
    ImGui::TreePop();
  }
  // Picture-only items: the view's, redrawn at once, no undo step (display_settings.hpp).
  ViewOptions& shown = state.view.picture;
  ImGui::Checkbox("velocity ellipsoid", &shown[ViewItem::Ellipsoid]);
  ImGui::SameLine();
  ImGui::BeginDisabled(state.view.answer_hidden);  // a D-H robot's frames are the exercise's answer
  ImGui::Checkbox("link frames", &shown[ViewItem::LinkFrames]);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::Checkbox("labels", &shown[ViewItem::Labels]);
}

}  // namespace kinelab
