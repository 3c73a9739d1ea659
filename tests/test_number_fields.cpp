// The app's number fields act as people expect: a click (pressed and released without moving)
// types into the field, a drag changes the value. Driven through a headless ImGui context.
#include <gtest/gtest.h>
#include <imgui.h>

#include "widgets.hpp"

namespace kinelab::test {
namespace {

/// A headless ImGui context with one window holding three number fields.
class Fields : public ::testing::Test {
 protected:
  void SetUp() override {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(800, 600);
    io.IniFilename = nullptr;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  }
  void TearDown() override { ImGui::DestroyContext(); }

  /// One frame with the mouse at `mouse`, the left button `down`; returns whether a field types.
  bool frame(ImVec2 mouse, bool down) {
    ImGuiIO& io = ImGui::GetIO();
    io.DeltaTime = 1.0f / 60.0f;
    io.MousePos = mouse;
    io.MouseDown[0] = down;
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(600, 200));
    ImGui::Begin("fields");
    ImGui::SetNextItemWidth(300);
    numberFields("x y z", values, 3, 0.01f, "%.3f");
    box_min = ImGui::GetItemRectMin();
    box_max = ImGui::GetItemRectMax();
    ImGui::End();
    const bool typing = io.WantTextInput;
    ImGui::Render();
    return typing;
  }
  double values[3] = {0.1, 0.2, 0.3};
  ImVec2 box_min, box_max;
};

TEST_F(Fields, AClickTypesIntoTheFieldAndADragChangesItsValue) {
  frame(ImVec2(700, 500), false);
  const ImVec2 first(box_min.x + 30, (box_min.y + box_max.y) / 2);  // inside the first field
  EXPECT_FALSE(frame(first, false));
  frame(first, true);   // pressed
  frame(first, false);  // released where it was pressed
  bool typing = false;
  for (int k = 0; k < 3 && !typing; ++k) typing = frame(first, false);
  EXPECT_TRUE(typing) << "a click did not put the field into typing";
  EXPECT_DOUBLE_EQ(values[0], 0.1) << "a click changes nothing by itself";

  // A click elsewhere ends the typing; a drag on the second field changes its value.
  frame(ImVec2(700, 500), true);
  frame(ImVec2(700, 500), false);
  EXPECT_FALSE(frame(ImVec2(700, 500), false));
  const ImVec2 second(box_min.x + 130, (box_min.y + box_max.y) / 2);
  frame(second, false);
  frame(second, true);
  for (float dx = 10; dx <= 50; dx += 10) frame(ImVec2(second.x + dx, second.y), true);
  frame(ImVec2(second.x + 50, second.y), false);
  EXPECT_GT(values[1], 0.2 + 0.3) << "50 px at 0.01 per px";
  EXPECT_FALSE(frame(ImVec2(second.x + 50, second.y), false)) << "a drag does not start typing";
}

/// A table cell (the D-H table's) typed into and left with Esc: the value is as it was, and the
/// cell asks for no commit (no recompute, no "edited:" caption); typed and left with Enter, it does.
TEST_F(Fields, EscOnATableCellCommitsNothingAndEnterCommitsTheValue) {
  ImGuiIO& io = ImGui::GetIO();
  io.KeyMap[ImGuiKey_Escape] = 300;
  io.KeyMap[ImGuiKey_Enter] = 301;
  double a = 0.5;
  ImVec2 at;
  const auto cellFrame = [&](ImVec2 mouse, bool down, int key = -1, const char* text = nullptr) {
    io.DeltaTime = 1.0f / 60.0f;
    io.MousePos = mouse;
    io.MouseDown[0] = down;
    for (int k : {300, 301}) io.KeysDown[k] = k == key;
    if (text) io.AddInputCharactersUTF8(text);
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(600, 200));
    ImGui::Begin("table");
    bool commit = false;
    if (ImGui::BeginTable("dh", 1)) {
      ImGui::TableNextRow();
      commit = cell("##a", a, 1.0);
      at = ImVec2((ImGui::GetItemRectMin().x + ImGui::GetItemRectMax().x) / 2, ImGui::GetItemRectMin().y + 4);
      ImGui::EndTable();
    }
    ImGui::End();
    ImGui::Render();
    return commit;
  };
  cellFrame(ImVec2(700, 500), false);
  bool committed = false;
  // Click, type a "7" into the number, Esc.
  cellFrame(at, true);
  cellFrame(at, false);
  committed |= cellFrame(at, false, -1, "7");
  EXPECT_NE(a, 0.5) << "the value follows the typing";
  committed |= cellFrame(at, false, 300);
  committed |= cellFrame(at, false);
  committed |= cellFrame(at, false);
  EXPECT_FALSE(committed) << "Esc left the cell as it was";
  EXPECT_DOUBLE_EQ(a, 0.5);
  // Click, type "7", Enter: committed.
  cellFrame(at, true);
  cellFrame(at, false);
  committed |= cellFrame(at, false, -1, "7");
  committed |= cellFrame(at, false, 301);
  committed |= cellFrame(at, false);
  EXPECT_TRUE(committed);
  EXPECT_NE(a, 0.5) << "the typed digit is in the value";
}

}  // namespace
}  // namespace kinelab::test
