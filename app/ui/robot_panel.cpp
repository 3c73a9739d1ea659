// Robot panel: preset and scene picker, the D-H table as an editable grid (or, for a robot described
// by them, the elementary transforms with the joint limits), the elementary transforms of the
// same robot, base and tool; saving the robot and the scene.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "angles.hpp"
#include "dh_conversion.hpp"
#include "number_range.hpp"
#include "robot_library.hpp"
#include "panels.hpp"
#include "widgets.hpp"

namespace kinelab {
namespace {

/// The default scene and the seed's own start, one click apart: a class starts on the path (IK at
/// P0) and can see the report's singular start, with its warnings, when the lecture gets there.
struct CompanionScene {
  const char* from;
  const char* to;
  const char* button;
  const char* why;
};
constexpr CompanionScene kCompanionScenes[] = {
    {"seed-inverse-ik-start", "seed-inverse", "the seed's start as written",
     "q0 = (0, 0, 0.5 m, 0): the arm stretched out, a singular start far from P0 (warnings, large joint rates)"},
    {"seed-inverse", "seed-inverse-ik-start", "start on the path instead",
     "q0 from IK at P0 (elbow q2 < 0): the textbook CLIK start"},
};

void subjectPicker(AppState& state) {
  if (ImGui::BeginCombo("scene or robot", state.open.subject.c_str())) {
    ImGui::TextDisabled("scenes");
    for (const std::string& name : sceneNames())
      if (ImGui::Selectable(name.c_str(), name == state.open.subject)) state.queue(ActionKind::Load, name);
    ImGui::Separator();
    ImGui::TextDisabled("robots");
    for (const std::string& name : presetNames())
      if (ImGui::Selectable(name.c_str(), name == state.open.subject)) state.queue(ActionKind::Load, name);
    ImGui::EndCombo();
  }
  if (state.panels.open_file_dialog) {
    if (ImGui::SmallButton("open a file...")) state.panels.open_file_dialog();
    markItem(state, "open a file");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("a robot file, a scene file or a URDF (or drop them, or their folder, on the page)");
  }
  ImGui::SetNextItemWidth(-1);
  if (ImGui::InputTextWithHint("##file", "robot or scene file path, Enter to load", &state.panels.file_box,
                               ImGuiInputTextFlags_EnterReturnsTrue))
    state.queue(ActionKind::Load, state.panels.file_box);
  for (const CompanionScene& companion : kCompanionScenes) {
    if (state.open.subject != companion.from) continue;
    if (ImGui::SmallButton(companion.button)) state.queue(ActionKind::Load, companion.to);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("load %s: %s", companion.to, companion.why);
  }
}

/// The D-H table's type column: 0 revolute, 1 prismatic, 2 continuous. A joint that becomes
/// continuous gets its one turn as range; one that stops being continuous keeps it as limits.
void setJointKind(Joint& joint, int kind) {
  const std::string name = joint.name;
  if (kind == 2) {
    joint = Joint::unlimited(name);
    return;
  }
  joint.continuous = false;
  joint.type = kind == 0 ? JointType::Revolute : JointType::Prismatic;
}

/// The lower and upper cells of a joint's row ("no limits" for a continuous joint). True when edited.
bool limitCells(Joint& joint, double scale) {
  if (!joint.continuous) {
    const bool lower = cell("##lower", joint.lower, scale);
    return cell("##upper", joint.upper, scale) || lower;
  }
  for (int k = 0; k < 2; ++k) {
    ImGui::TableNextColumn();
    ImGui::TextDisabled("none");
  }
  return false;
}

/// The convention radio buttons. Picking the other one asks what is meant: the same arm in the
/// other convention (a new table, the same FK), or the same numbers read the other way (another
/// arm). True when the draft changed.
bool conventionChoice(AppState& state) {
  DhTable& table = *state.open.draft.robot.table;
  for (const DhConvention c : {DhConvention::Standard, DhConvention::Modified}) {
    if (c == DhConvention::Modified) sameLineIfFits(checkboxWidth("modified (Craig)"));
    if (ImGui::RadioButton(c == DhConvention::Standard ? "standard" : "modified (Craig)", table.convention == c) &&
        c != table.convention)
      state.open.convention_offer = c;
  }
  if (!state.open.convention_offer) return false;
  const DhConvention chosen = *state.open.convention_offer;
  bool changed = false;
  ImGui::TextWrapped("To the %s convention:", dhConventionName(chosen));
  if (ImGui::Button("convert the arm")) {
    try {
      state.open.draft.robot =
          draftOf(withOtherDhConvention(robotFromDraft(state.open.draft.robot, state.open.document->robot)));
      changed = true;
    } catch (const std::exception& e) {
      state.say(std::string("convert: ") + e.what(), Severity::Error);
    }
    state.open.convention_offer.reset();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the same arm and tool pose, a new table (a and alpha move one row)");
  ImGui::SameLine();
  if (ImGui::Button("read the numbers anew")) {
    table.convention = chosen;
    changed = true;
    state.open.convention_offer.reset();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the same numbers in the other convention: another arm");
  ImGui::SameLine();
  if (ImGui::Button("cancel")) state.open.convention_offer.reset();
  return changed;
}

/// The row the D-H construction shows, where it shows this table's convention; 0 otherwise.
int constructionRow(const AppState& state, DhConvention convention) {
  const auto& shown = state.view.construction;
  return shown && !shown->both && shown->convention == convention ? shown->step : 0;
}

bool dhTable(AppState& state) {
  DhTable& table = *state.open.draft.robot.table;
  bool changed = conventionChoice(state);
  // Columns as wide as their heading or a number like -0.0203 needs; a narrow panel scrolls the
  // table sideways rather than cutting a heading or a value short.
  const ImGuiTableFlags flags =
      ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_ScrollX;
  const ImGuiStyle& style = ImGui::GetStyle();
  const float row_height = ImGui::GetFrameHeight() + 2.0f * style.CellPadding.y;
  const float height = row_height * static_cast<float>(table.rows.size() + 1) + style.ScrollbarSize + 2.0f;
  if (!ImGui::BeginTable("dh", 8, flags, ImVec2(0.0f, height))) return changed;
  const float number = ImGui::CalcTextSize("-0.0203").x + 2.0f * style.FramePadding.x;
  float name = ImGui::CalcTextSize("joint").x;
  for (const Joint& joint : state.open.draft.robot.joints)
    name = std::max(name, ImGui::CalcTextSize(joint.name.c_str()).x);
  ImGui::TableSetupColumn("joint", ImGuiTableColumnFlags_WidthFixed, name);
  ImGui::TableSetupColumn("type", ImGuiTableColumnFlags_WidthFixed,
                          std::max(ImGui::CalcTextSize("type").x,
                                   ImGui::CalcTextSize("P").x + ImGui::GetFrameHeight() + 2.0f * style.FramePadding.x));
  for (const char* heading : {"a m", "α deg", "d m", "θ deg", "lower", "upper"})
    ImGui::TableSetupColumn(heading, ImGuiTableColumnFlags_WidthFixed,
                            std::max(number, ImGui::CalcTextSize(heading).x));
  ImGui::TableSetupScrollFreeze(1, 0);  // the joint's name stays in sight
  ImGui::TableHeadersRow();
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    DhRow& row = table.rows[i];
    Joint& joint = state.open.draft.robot.joints[i];
    const bool at_fault =
        state.open.draft_fault.at(RobotError::Part::Joint, i) || state.open.draft_fault.at(RobotError::Part::DhRow, i);
    ImGui::TableNextRow();
    if (at_fault)
      ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, IM_COL32(255, 170, 170, 255));
    else if (constructionRow(state, table.convention) == static_cast<int>(i) + 1)
      ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, kConstructionRowColour);
    ImGui::PushID(static_cast<int>(i));
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(joint.name.c_str());
    ImGui::TableNextColumn();
    int type = joint.continuous ? 2 : joint.isRevolute() ? 0 : 1;
    ImGui::SetNextItemWidth(-1);
    if (ImGui::Combo("##type", &type, "R\0P\0C\0")) {
      setJointKind(joint, type);
      changed = true;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("R revolute, P prismatic, C continuous (revolute without limits)");
    const double scale = joint.isRevolute() ? kDegreesPerRadian : 1.0;
    changed |= cell("##a", row.a, 1.0);
    markItem(state, "dh " + joint.name + " a");
    changed |= cell("##alpha", row.alpha, kDegreesPerRadian);
    changed |= cell("##d", row.d, 1.0);
    changed |= cell("##theta", row.theta, kDegreesPerRadian);
    changed |= limitCells(joint, scale);
    ImGui::PopID();
  }
  ImGui::EndTable();
  hint("the joint variable is theta for R, d for P; its table value is the offset");
  return changed;
}

/// The six kinds of elementary transform, as the ETS text writes them.
struct FactorKind {
  bool rotation;
  Axis axis;
  const char* name;
};
constexpr FactorKind kFactorKinds[] = {{true, Axis::X, "Rx"},  {true, Axis::Y, "Ry"},  {true, Axis::Z, "Rz"},
                                       {false, Axis::X, "tx"}, {false, Axis::Y, "ty"}, {false, Axis::Z, "tz"}};

/// A drop-down of the factor's kind; true when another was picked.
bool factorCombo(ElementaryTransform& factor) {
  bool picked = false;
  const char* shown = "?";
  for (const FactorKind& kind : kFactorKinds)
    if (kind.rotation == factor.rotation && kind.axis == factor.axis) shown = kind.name;
  if (ImGui::BeginCombo("##kind", shown)) {
    for (const FactorKind& kind : kFactorKinds) {
      if (ImGui::Selectable(kind.name, kind.name == shown) && kind.name != shown) {
        factor.rotation = kind.rotation;
        factor.axis = kind.axis;
        picked = true;
      }
    }
    ImGui::EndCombo();
  }
  return picked;
}

/// The elementary transforms as an editable list (factor and value; a joint factor's value is its
/// offset) with the joints' limits, for robots described by them.
bool etsTable(AppState& state) {
  ElementaryTransformSequence& ets = *state.open.draft.robot.ets;
  std::vector<Joint>& joints = state.open.draft.robot.joints;
  bool changed = false;
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchSame;
  if (ImGui::BeginTable("ets", 3, flags)) {
    for (const char* heading : {"factor", "value (deg, m)", "joint"}) ImGui::TableSetupColumn(heading);
    ImGui::TableHeadersRow();
    for (std::size_t k = 0; k < ets.size(); ++k) {
      ElementaryTransform& factor = ets[k];
      const bool at_fault = state.open.draft_fault.at(RobotError::Part::Transform, k);
      ImGui::TableNextRow();
      if (at_fault) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, IM_COL32(255, 170, 170, 255));
      ImGui::PushID(static_cast<int>(k));
      ImGui::TableNextColumn();
      ImGui::SetNextItemWidth(-1);
      if (factorCombo(factor)) {
        // A joint's type follows its factor: a rotation is a revolute joint, a translation prismatic.
        if (factor.isJoint()) joints[factor.joint].type = factor.rotation ? JointType::Revolute : JointType::Prismatic;
        changed = true;
      }
      changed |= cell("##value", factor.value, factor.rotation ? kDegreesPerRadian : 1.0);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(factor.isJoint() ? joints[factor.joint].name.c_str() : "-");
      ImGui::PopID();
    }
    ImGui::EndTable();
    hint("a joint's factor value is its offset, e.g. Rz(q + offset)");
  }
  if (ImGui::BeginTable("limits", 3, flags)) {
    for (const char* heading : {"joint", "lower", "upper"}) ImGui::TableSetupColumn(heading);
    ImGui::TableHeadersRow();
    for (std::size_t i = 0; i < joints.size(); ++i) {
      Joint& joint = joints[i];
      ImGui::TableNextRow();
      if (state.open.draft_fault.at(RobotError::Part::Joint, i))
        ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, IM_COL32(255, 170, 170, 255));
      ImGui::PushID(static_cast<int>(100 + i));
      ImGui::TableNextColumn();
      ImGui::Text("%s (%s)", joint.name.c_str(), joint.isRevolute() ? "deg" : "m");
      changed |= limitCells(joint, joint.isRevolute() ? kDegreesPerRadian : 1.0);
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  return changed;
}

/// A robot without a table of its own (a URDF, ETS or screws) gets one derived beside its
/// elementary transforms, with how far its FK is from the robot's; "use this table" makes it the
/// robot's description, to edit (one undo step back).
void derivedTableView(AppState& state) {
  // Derived with the results, off the frame: shown once they are for this robot (a table of an
  // older robot would make "use this table" undo the edit since).
  if (!state.open.results || !state.open.results->derived_table) return;
  if (state.open.results->document->stamps.robot != state.open.document->stamps.robot)
    return ImGui::TextDisabled("deriving the D-H table...");
  if (!ImGui::TreeNodeEx("D-H table (derived)", ImGuiTreeNodeFlags_DefaultOpen)) return;
  // The sign rule: the textbook's a >= 0, or the datasheets' zero offsets (UR's published table).
  DhSignRule& rule = state.panels.dh_sign_rule;
  if (ImGui::RadioButton("a >= 0", rule == DhSignRule::PositiveA)) rule = DhSignRule::PositiveA;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("each x from axis i to axis i+1: no a is negative, a turned x is a 180 deg offset");
  ImGui::SameLine();
  if (ImGui::RadioButton("zero offsets (datasheets)", rule == DhSignRule::ZeroOffsets)) rule = DhSignRule::ZeroOffsets;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("each x the way that keeps theta's offset at 0; a may be negative (UR's tables)");
  const DerivedTable::ByRule& table = (*state.open.results->derived_table)[rule];
  if (!table.derived) {
    ImGui::TextWrapped("no D-H table: %s", table.error.c_str());
    ImGui::TreePop();
    return;
  }
  ImGui::TextWrapped(
      "%s by common normals (standard, %s); largest FK difference from the robot: %.2g m, %.2g rad over %d "
      "configurations",
      state.open.results->derived_table->origin.c_str(),
      rule == DhSignRule::PositiveA ? "every a >= 0" : "theta offsets 0 where the zero pose allows",
      table.difference.position, table.difference.rotation, table.difference.samples);
  markItem(state, "derived table");
  dhRowsTable("derived", table.derived->robot, constructionRow(state, table.derived->robot.dh()->convention));
  if (ImGui::TreeNode("choices", "free choices (%zu)", table.derived->choices.size())) {
    for (const std::string& choice : table.derived->choices) {  // wrapped at the panel's edge
      ImGui::Bullet();
      ImGui::TextWrapped("%s", choice.c_str());
    }
    ImGui::TreePop();
  }
  if (ImGui::Button("use this table")) {
    state.open.draft.robot = draftOf(table.derived->robot);
    state.queueChange(kRobotPart, "D-H table derived");
  }
  markItem(state, "use derived table");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("describe the robot by this table, to edit it (base, tool and meshes follow; undo goes back)");
  ImGui::TreePop();
}

/// The robot's own description, to edit: its D-H table (or one derived, for a URDF) with the
/// construction, or its elementary transforms; and why the last edit did not take.
void robotDescription(AppState& state) {
  const Robot& robot = state.open.document->robot;
  RobotDraft& draft = state.open.draft.robot;
  derivedTableView(state);                       // first: for a URDF the table is what a class looks for
  if (!draft.table) constructionSection(state);  // beside the derived table, which it builds
  if (draft.table) {
    if (dhTable(state)) state.queueChange(kRobotPart, "D-H table");
    constructionSection(state);
  } else if (draft.ets) {
    if (etsTable(state)) state.queueChange(kRobotPart, "elementary transforms");
  } else {
    ImGui::TextWrapped(
        "This robot is described by %s: shown as elementary transforms below; edit its file to change it.",
        descriptionKindName(robot.primary()));
  }
  if (!state.open.draft_fault.message.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(200, 0, 0, 255));
    ImGui::TextWrapped("%s (the arm shows the last valid table)", state.open.draft_fault.message.c_str());
    ImGui::PopStyleColor();
  }
  if (!draft.ets && ImGui::TreeNode("elementary transforms")) {
    const std::vector<std::string> names = robot.jointNames();
    std::string text;
    for (const ElementaryTransform& factor : robot.ets()) text += factor.text(names) + " ";
    ImGui::TextWrapped("%s", text.c_str());
    ImGui::TreePop();
  }
}

}  // namespace

namespace {

/// Save the robot (in its own description) and the scene (robot by name or inline, start, path,
/// CLIK, display) into the export folder.
void saveButtons(AppState& state) {
  const std::string robot_path = exportPath(state.panels.exports, "robot", ".yaml");
  const std::string urdf_path = exportPath(state.panels.exports, "robot", ".urdf");
  const std::string scene_path = exportPath(state.panels.exports, "scene", ".yaml");
  if (ImGui::Button("save robot as")) state.queue(ActionKind::SaveRobot, robot_path);
  markItem(state, "save robot");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", robot_path.c_str());
  sameLineIfFits(buttonWidth("as URDF"));
  if (ImGui::Button("as URDF")) state.queue(ActionKind::SaveRobot, urdf_path);
  markItem(state, "save robot urdf");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (check_urdf accepts it)", urdf_path.c_str());
  sameLineIfFits(buttonWidth("save scene as"));
  ImGui::BeginDisabled(!state.open.document->motion);
  if (ImGui::Button("save scene as")) state.queue(ActionKind::SaveScene, scene_path);
  ImGui::EndDisabled();
  markItem(state, "save scene");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(
        "%s", state.open.document->motion ? scene_path.c_str() : "a bare robot has no path: start a new path first");
  const std::filesystem::path robot_file(robot_path), scene_file(scene_path);
  hint(("to " + robot_file.parent_path().string() + ": " + robot_file.filename().string() + " or .urdf, " +
        scene_file.filename().string() + " (the folder and stem are in Workspace & view)")
           .c_str());
}

}  // namespace

void robotPanel(AppState& state) {
  subjectPicker(state);
  const Robot& robot = state.open.document->robot;
  RobotDraft& draft = state.open.draft.robot;
  ImGui::Text("%s: %d joints, %s", robot.name().c_str(), robot.dof(), descriptionKindName(robot.primary()));
  // The Derivation pane's switch, where a key cannot be (a browser reloads the page on F5).
  sameLineIfFits(checkboxWidth("derivation"));
  ImGui::BeginDisabled(state.panels.answerHidden());  // the derivation is the table's answer
  ImGui::Checkbox("derivation", &state.derivationShown());
  ImGui::EndDisabled();
  markItem(state, "derivation shown");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the robot's derivation typeset beside the 3-D view, step by step (F5)");
  if (!state.panels.answerHidden()) robotDescription(state);  // an exercise's student writes it
  studentSection(state);
  if (!state.panels.answerHidden()) saveButtons(state);  // a saved robot file is the answer too
  if (draft.editable() && !state.panels.answerHidden() && ImGui::TreeNode("base and tool")) {
    bool changed = poseEditor("base", draft.info.base);
    changed |= poseEditor("tool", draft.info.tool);
    if (changed) state.queueChange(kRobotPart, "base and tool");
    ImGui::TreePop();
  }
}

}  // namespace kinelab
