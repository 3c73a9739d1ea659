// Workspace and view panel: the cloud's density, colouring and style, the seed's three views and
// the orbit camera, exports.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "ui/panels.hpp"

namespace kinelab {

void workspacePanel(AppState& state) {
  ViewChoice& view = state.view;
  bool resample = false;
  if (ImGui::Checkbox("show workspace", &view.options.workspace)) resample = !state.prepared->workspace;
  int samples = static_cast<int>(view.workspace_samples);
  if (ImGui::SliderInt("samples", &samples, 1000, 200000, "%d", ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp)) {
    view.workspace_samples = samples;
    resample = true;
  }
  int colouring = static_cast<int>(view.cloud_colouring);
  if (ImGui::Combo("colour by", &colouring, "height\0manipulability\0nearest-limit joint\0")) {
    view.cloud_colouring = static_cast<CloudColouring>(colouring);
    resample = true;
  }
  int style = static_cast<int>(view.options.cloud_style);
  if (ImGui::Combo("style", &style, "points\0boundary points\0occupancy surface\0")) {
    view.options.cloud_style = static_cast<CloudStyle>(style);
    resample = true;
  }
  ImGui::SliderFloat("point size px", &view.options.point_size, 1.0f, 8.0f, "%.0f", ImGuiSliderFlags_AlwaysClamp);
  if (resample) state.queue(ActionKind::Resample);
  if (state.prepared->workspace && state.prepared->workspace->radial_range)
    ImGui::Text("radial range %.3f .. %.3f m", state.prepared->workspace->radial_range->first,
                state.prepared->workspace->radial_range->second);

  ImGui::Separator();
  const char* names[] = {"3-D", "top XY", "side XZ", "front YZ"};
  for (int v = 0; v < 4; ++v) {
    if (v) ImGui::SameLine();
    if (ImGui::RadioButton(names[v], state.camera.view == static_cast<ViewKind>(v))) {
      state.camera.view = static_cast<ViewKind>(v);
      state.camera.projection = v == 0 ? Projection::Perspective : Projection::Orthographic;
    }
  }
  bool ortho = state.camera.projection == Projection::Orthographic;
  if (ImGui::Checkbox("orthographic", &ortho)) state.camera.projection = ortho ? Projection::Orthographic : Projection::Perspective;
  ImGui::SameLine();
  if (ImGui::Button("frame all")) {
    ViewChoice framing = view;
    framing.view = state.camera.view;
    framing.projection = state.camera.projection;
    framing.azimuth = state.camera.azimuth;
    framing.elevation = state.camera.elevation;
    framing.distance.reset();
    framing.target.reset();
    state.camera = cameraFor(*state.prepared, framing, 16.0 / 9.0);
  }
  ImGui::Checkbox("grid", &view.options.grid);
  ImGui::SameLine();
  ImGui::Checkbox("path", &view.options.path);
  ImGui::SameLine();
  ImGui::Checkbox("trace", &view.options.trace);
  ImGui::SameLine();
  ImGui::Checkbox("meshes", &view.options.meshes);
  ImGui::Separator();
  // For a projector: larger text and widgets, a light theme.
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.4f);
  ImGui::SliderFloat("UI scale", &state.settings.ui_scale, 0.75f, 2.5f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
  ImGui::SameLine();
  ImGui::Checkbox("light theme", &state.settings.light_theme);
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.4f);
  ImGui::InputText("file stem", &state.export_box);
  if (ImGui::Button("screenshot PNG")) state.queue(ActionKind::Screenshot, state.export_box + "-screenshot.png");
  ImGui::SameLine();
  if (ImGui::Button("CLIK log CSV")) state.queue(ActionKind::ExportLog, state.export_box + "-clik.csv");
  ImGui::SameLine();
  if (ImGui::Button("workspace PLY")) state.queue(ActionKind::ExportCloud, state.export_box + "-workspace.ply");
}

}  // namespace kinelab
