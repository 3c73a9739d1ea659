// The keys overlay: what every key and mouse gesture does, over the 3-D view, and "reset layout".
#include <imgui.h>

#include "keys_overlay.hpp"
#include "panels.hpp"
#include "settings.hpp"
#include "widgets.hpp"

namespace kinelab {

void keysOverlay(AppState& state, const PaneBox& view) {
  ImGui::SetNextWindowPos(ImVec2(view.x + view.width / 2.0f, view.y + view.height / 2.0f), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(view.width, view.height));
  bool open = true;
  ImGui::Begin("Keys and mouse (F1 or ? to close)", &open,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoCollapse);
  if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
    for (const KeyHelp& key : kKeyHelp) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(key.keys);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(key.what);
    }
    ImGui::EndTable();
  }
  if (ImGui::Button("reset layout")) resetLayout(state.settings);
  markItem(state, "reset layout");
  ImGui::SameLine();
  hint("the panels where they start, each shown");
  ImGui::End();
  if (!open) state.panels.keys_shown = false;
}

}  // namespace kinelab
