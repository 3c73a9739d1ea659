// Workspace and view panel: the cloud's density, colouring and style, the seed's three views and
// the orbit camera, exports.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "frame_scene.hpp"
#include "number_range.hpp"
#include "panels.hpp"
#include "widgets.hpp"

namespace kinelab {
namespace {

/// Where exports go (a typed folder, shown in full, and a stem) and the buttons that write them.
/// The plots' PNG and SVG figure: its size (each side held to an image's range) and its time cursor.
void figureSize(PanelState::FigureExport& figure) {
  int size[2] = {figure.width, figure.height};
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.45f);
  if (ImGui::InputInt2("plot figure px", size)) {
    figure.width = clampedToRange(size[0], ranges::kImageSide);
    figure.height = clampedToRange(size[1], ranges::kImageSide);
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the size of the plot's PNG and SVG (kinelab plot's: 1280 x 480)");
  sameLineIfFits(checkboxWidth("time cursor"));
  ImGui::Checkbox("time cursor", &figure.cursor);
}

void exportsRow(AppState& state) {
  ImGui::InputTextWithHint("export folder", "the working directory", &state.panels.exports.folder);
  ImGui::InputText("file stem", &state.panels.exports.stem);
  if (const std::string problem = exportFolderProblem(state.panels.exports); !problem.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, severityColour(Severity::Error, state.settings.light_theme));
    ImGui::TextWrapped("%s", problem.c_str());
    ImGui::PopStyleColor();
    return;
  }
  hint(("to " + exportPath(state.panels.exports, "...", "")).c_str());
  if (ImGui::Button("screenshot PNG")) queueScreenshot(state, ActionKind::Screenshot);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the whole window, numbered (also the P key)");
  sameLineIfFits(buttonWidth("3-D view PNG"));
  if (ImGui::Button("3-D view PNG")) queueScreenshot(state, ActionKind::ViewScreenshot);
  sameLineIfFits(buttonWidth("CLIK log CSV"));
  if (ImGui::Button("CLIK log CSV"))
    state.queue(ActionKind::ExportLog, exportPath(state.panels.exports, "clik", ".csv"));
  sameLineIfFits(buttonWidth("workspace PLY"));
  if (ImGui::Button("workspace PLY"))
    state.queue(ActionKind::ExportCloud, exportPath(state.panels.exports, "workspace", ".ply"));
  figureSize(state.panels.figure);
}

}  // namespace

namespace {

/// The workspace cloud: shown or not, its density, colouring and style (the document's: each a
/// recompute and an undo step), and its point size and opacity (the view's).
void cloudSection(AppState& state) {
  DisplaySettings& view = state.open.draft.display;
  bool resample = false;
  if (ImGui::Checkbox("show workspace", &view.options[ViewItem::Workspace])) resample = true;
  int samples = static_cast<int>(view.workspace_samples);
  if (ImGui::SliderInt("samples", &samples, 1000, 200000, "%d",
                       ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp)) {
    view.workspace_samples = samples;
    resample = true;
  }
  resample |= enumCombo("colour by", view.cloud_colouring, kCloudColouringNames);
  resample |= enumCombo("style", view.options.cloud_style, kCloudStyleNames);
  // Picture-only settings and items are the view's: redrawn at once, no undo step, no recompute.
  ViewOptions& picture = state.view.picture;
  ImGui::SliderFloat("point size px", &picture.point_size, 1.0f, 8.0f, "%.0f", ImGuiSliderFlags_AlwaysClamp);
  ImGui::SliderFloat("opacity", &picture.cloud_opacity, static_cast<float>(ranges::kCloudOpacity.lowest), 1.0f, "%.2f",
                     ImGuiSliderFlags_AlwaysClamp);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("below 1 the arm shows through the workspace");
  if (resample) state.queueChange(kWorkspacePart, "workspace", dragContinues());
  const WorkspaceCloud* cloud = state.open.results->workspace.get();
  if (cloud && cloud->radial_range)
    ImGui::Text("radial range %.3f .. %.3f m", cloud->radial_range->first, cloud->radial_range->second);
}

/// The seed's views, the projection, and framing everything in the view.
void cameraSection(AppState& state) {
  Camera& camera = state.view.camera;
  // Labelled with the plane each fixed view shows, for a class that has just met them in the seed.
  const struct {
    ViewKind kind;
    const char* label;
  } views[] = {
      {ViewKind::Orbit, "3-D"}, {ViewKind::Top, "top XY"}, {ViewKind::Side, "side XZ"}, {ViewKind::Front, "front YZ"}};
  for (const auto& [kind, label] : views) {
    if (kind != ViewKind::Orbit) sameLineIfFits(checkboxWidth(label));
    if (ImGui::RadioButton(label, camera.view == kind)) {
      camera.view = kind;
      camera.projection = defaultProjection(kind);
    }
  }
  bool ortho = camera.projection == Projection::Orthographic;
  if (ImGui::Checkbox("orthographic", &ortho))
    camera.projection = ortho ? Projection::Orthographic : Projection::Perspective;
  sameLineIfFits(buttonWidth("frame all"));
  if (ImGui::Button("frame all")) frameAll(state);
}

}  // namespace

void workspacePanel(AppState& state) {
  cloudSection(state);
  ImGui::Separator();
  cameraSection(state);
  ViewOptions& picture = state.view.picture;
  ImGui::Checkbox("grid", &picture[ViewItem::Grid]);
  sameLineIfFits(checkboxWidth("path"));
  ImGui::Checkbox("path", &picture[ViewItem::Path]);
  sameLineIfFits(checkboxWidth("trace"));
  ImGui::Checkbox("trace", &picture[ViewItem::Trace]);
  sameLineIfFits(checkboxWidth("meshes"));
  // The meshes are read by the worker when shown: the document's, an undo step.
  if (ImGui::Checkbox("meshes", &state.open.draft.display.options[ViewItem::Meshes]))
    state.queueChange(kDisplayPart, "meshes");
  ImGui::Separator();
  // For a projector: larger text and widgets, a light theme.
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.4f);
  ImGui::SliderFloat("UI scale", &state.settings.ui_scale, 0.75f, 2.5f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
  sameLineIfFits(checkboxWidth("light theme"));
  ImGui::Checkbox("light theme", &state.settings.light_theme);
  // The caption's style and corner, each on a line of its own: the corner names are long.
  enumCombo("caption", state.settings.caption, kCaptionStyleNames);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("compact: the scene and the time; full: the joints and the description too (C)");
  enumCombo("caption corner", state.settings.caption_corner, kCaptionCornerNames);
  if (ImGui::SmallButton("reset layout")) resetLayout(state.settings);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the panels where they start, each shown (F2, F3, F4 hide them)");
  sameLineIfFits(buttonWidth("keys (F1)"));
  if (ImGui::SmallButton("keys (F1)")) state.panels.keys_shown = !state.panels.keys_shown;
  exportsRow(state);
}

}  // namespace kinelab
