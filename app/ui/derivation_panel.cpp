// The Derivation pane: the robot's derivation typeset step by step beside the arm (A_1, T_0^1,
// A_2, ..., the Jacobian column by column, its determinant, the IK), the parameters kept as
// symbols a click away, the matrices at the shown q on request, and the joint under the mouse
// lit in the 3-D view.
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "app_state.hpp"
#include "atomic_file.hpp"
#include "math_painter.hpp"
#include "math_reader.hpp"
#include "math_svg.hpp"
#include "imgui_layer.hpp"
#include "offscreen_draw.hpp"
#include "panels.hpp"
#include "widgets.hpp"

namespace kinelab {
namespace {

/// Formulas longer than this are not typeset in the pane (a page of symbols nobody reads there);
/// it says so and points to `kinelab derive`, which writes them whole.
constexpr std::size_t kMaxPaneFormulaBytes = 20000;
constexpr float kExportMargin = 12.0f;  ///< px around an exported formula
constexpr int kMaxExportSide = 8192;    ///< px: wider formulas are exported as SVG only
constexpr float kMinFitScale = 0.6f;    ///< "fit": a formula shrinks to no less than this of its size, then scrolls

ImFont* formulaFont(const AppState& state) { return state.presentation ? largeFont() : ImGui::GetFont(); }

/// The choices start afresh for a newly loaded robot (its parameter names are others).
void followLoad(AppState& state) {
  DerivationPanelState& p = state.panels.derivation;
  const std::uint64_t loaded = state.open.document->stamps.loaded;
  if (p.loaded == loaded) return;
  p = DerivationPanelState{};
  p.loaded = loaded;
}

/// `formula` at `px`, or where it is wider than `fit_width` (when given) at the size that fits,
/// down to kMinFitScale.
typeset::MathPicture fitted(const typeset::Node& formula, const typeset::FontMetrics& metrics, float px,
                            float fit_width) {
  typeset::MathPicture picture = typeset::layoutMath(formula, metrics, px);
  if (fit_width <= 0.0f || picture.width <= fit_width) return picture;
  return typeset::layoutMath(formula, metrics, px * std::max(fit_width / picture.width, kMinFitScale));
}

/// Starts laying `sheet` out in the formula font, afresh for a new sheet, size or pane width:
/// with "fit", a formula wider than `width` again at the size that fits (down to kMinFitScale).
/// The steps are laid out as they are shown (picture()).
void layOut(AppState& state, const std::shared_ptr<const DerivationSheet>& sheet, float width) {
  DerivationPanelState::Laid& laid = state.panels.derivation.laid;
  ImFont* font = formulaFont(state);
  const float fit_width = state.panels.derivation.fit ? std::floor(width) : 0.0f;
  if (laid.sheet == sheet && laid.px == font->FontSize && laid.large == state.presentation &&
      laid.fit_width == fit_width)
    return;
  laid = {sheet, font->FontSize, state.presentation, fit_width, {}, {}};
  laid.pictures.resize(sheet->steps.size());
}

/// Step k's picture, laid out now if it has not been (empty where it is not typeset).
const typeset::MathPicture& picture(AppState& state, std::size_t k) {
  DerivationPanelState::Laid& laid = state.panels.derivation.laid;
  std::optional<typeset::MathPicture>& p = laid.pictures[k];
  if (p) return *p;
  const DerivationSheet& sheet = *laid.sheet;
  if (sheet.steps[k].latex.size() > kMaxPaneFormulaBytes || sheet.formulas[k].empty()) return p.emplace();
  ImFont* font = formulaFont(state);
  return p.emplace(fitted(sheet.formulas[k], imguiMathMetrics(font), font->FontSize, laid.fit_width));
}

/// The steps one "next" moves between: each but the definitions, which go with the step before.
bool isStop(const DerivationSheet& sheet, std::size_t k) { return sheet.steps[k].kind != StepKind::Definitions; }

/// The step of `sheet` titled `title` (an edit may add or drop the named sums before it), else
/// the stop at or before `index`.
std::size_t stepTitled(const DerivationSheet& sheet, const std::string& title, std::size_t index) {
  for (std::size_t k = 0; k < sheet.steps.size(); ++k)
    if (isStop(sheet, k) && sheet.steps[k].title == title) return k;
  index = std::min(index, sheet.steps.size() - 1);
  while (index > 0 && !isStop(sheet, index)) --index;
  return index;
}

/// Joint `joint` lit in the 3-D view, with the frames its transform joins where the sheet's
/// description is the robot's own (a derived table's frames are not the ones drawn).
void light(AppState& state, const DerivationSheet& sheet, int joint) {
  state.view.highlight = JointHighlight{joint, sheet.description == state.open.document->robot.primary()};
}

std::size_t stepOfJoint(const DerivationSheet& sheet, int joint) {
  for (std::size_t k = 0; k < sheet.steps.size(); ++k)
    if (sheet.steps[k].kind == StepKind::JointTransform && sheet.steps[k].joint == joint) return k;
  return 0;
}

void descriptionChoice(AppState& state, const DerivationSheet& sheet) {
  DerivationPanelState& p = state.panels.derivation;
  const std::string own = std::string("own (") + descriptionKindName(state.open.document->robot.primary()) + ")";
  const char* shown = p.description ? descriptionKindName(*p.description) : own.c_str();
  ImGui::SetNextItemWidth(ImGui::CalcTextSize("own (screws)").x + 2.0f * ImGui::GetFrameHeight());
  if (ImGui::BeginCombo("description", shown)) {
    if (ImGui::Selectable(own.c_str(), !p.description)) p.description.reset(), p.keep.clear();
    for (const auto& [kind, name] : kDescriptionKindNames.entries)
      if (ImGui::Selectable(name, p.description == kind)) p.description = kind, p.keep.clear();
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "what is multiplied out: the robot's own description, its D-H table (derived for a URDF), "
        "its elementary transforms or its screws; now %s",
        descriptionKindName(sheet.description));
  sameLineIfFits(checkboxWidth("c12 s12"));
  ImGui::Checkbox("c12 s12", &p.abbreviate);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("write cos(q1+q2) as c12 and sin(q1+q2) as s12");
  sameLineIfFits(checkboxWidth("substitute q"));
  ImGui::Checkbox("substitute q", &p.substitute);
  markItem(state, "derivation substitute");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("each matrix also at the q the arm shows, with four decimals");
  sameLineIfFits(checkboxWidth("all steps"));
  ImGui::Checkbox("all steps", &p.all_steps);
  markItem(state, "derivation all steps");
  sameLineIfFits(checkboxWidth("fit"));
  ImGui::Checkbox("fit", &p.fit);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("a formula wider than the pane in smaller type (down to %.0f %%), then scrolled",
                      100.0f * kMinFitScale);
}

/// The parameters as buttons: a click keeps one as a symbol, or makes it a number again.
void parameterChoice(AppState& state, const DerivationSheet& sheet) {
  DerivationPanelState& p = state.panels.derivation;
  if (sheet.parameters.empty()) return hint("no parameters to keep in this description (its axes stay numbers)");
  ImGui::TextUnformatted("keep as symbols:");
  for (const ParameterChoice& parameter : sheet.parameters) {
    sameLineIfFits(buttonWidth(parameter.name.c_str()));
    if (parameter.kept) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    const bool clicked = ImGui::SmallButton(parameter.name.c_str());
    if (parameter.kept) ImGui::PopStyleColor();
    if (!clicked) continue;
    const auto at = std::find(p.keep.begin(), p.keep.end(), parameter.name);
    if (at == p.keep.end())
      p.keep.push_back(parameter.name);
    else
      p.keep.erase(at);
  }
  sameLineIfFits(buttonWidth("all") + buttonWidth("none"));
  if (ImGui::SmallButton("all")) {
    p.keep.clear();
    for (const ParameterChoice& parameter : sheet.parameters) p.keep.push_back(parameter.name);
  }
  ImGui::SameLine();
  if (ImGui::SmallButton("none")) p.keep.clear();
}

/// Previous and next, the step's title to pick another from, and a button per joint for its A_i.
void stepChoice(AppState& state, const DerivationSheet& sheet) {
  DerivationPanelState& p = state.panels.derivation;
  std::size_t& step = p.step;
  if (ImGui::ArrowButton("##previous", ImGuiDir_Left))
    while (step > 0 && !isStop(sheet, --step)) {
    }
  markItem(state, "derivation previous");
  ImGui::SameLine();
  if (ImGui::ArrowButton("##next", ImGuiDir_Right))
    for (std::size_t k = step + 1; k < sheet.steps.size(); ++k)
      if (isStop(sheet, k)) {
        step = k;
        break;
      }
  markItem(state, "derivation next");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::BeginCombo("##step", sheet.steps[step].title.c_str())) {
    for (std::size_t k = 0; k < sheet.steps.size(); ++k)
      if (isStop(sheet, k) && ImGui::Selectable(sheet.steps[k].title.c_str(), k == step)) step = k;
    ImGui::EndCombo();
  }
  for (int j = 0; j < static_cast<int>(sheet.joint_names.size()); ++j) {
    const std::string label = "A" + std::to_string(j + 1);
    if (j > 0) sameLineIfFits(buttonWidth(label.c_str()));
    if (ImGui::SmallButton(label.c_str())) step = stepOfJoint(sheet, j);
    if (ImGui::IsItemHovered()) light(state, sheet, j);
  }
}

/// `picture` at the cursor, the symbol under the mouse marked; its joint lights up in the view,
/// and a click on it shows that joint's A_i. Nothing is painted out of sight.
void formula(AppState& state, const DerivationSheet& sheet, const typeset::MathPicture& picture, int joint) {
  ImDrawList& draw = *ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(picture.width, picture.height));
  if (!ImGui::IsItemVisible()) return;
  if (!ImGui::IsItemHovered())
    return paintMath(draw, picture, origin, formulaFont(state), ImGui::GetColorU32(ImGuiCol_Text));
  if (joint >= 0) light(state, sheet, joint);
  const int k = symbolAt(picture, origin, ImGui::GetIO().MousePos);
  if (k >= 0) {
    const typeset::IndexedSymbol& s = picture.symbols[static_cast<std::size_t>(k)];
    if (const std::optional<int> named = jointOfSymbol(sheet, s.symbol, s.subscript, s.superscript)) {
      light(state, sheet, *named);
      draw.AddRectFilled(ImVec2(origin.x + s.box.x0, origin.y + s.box.y0),
                         ImVec2(origin.x + s.box.x1, origin.y + s.box.y1), IM_COL32(204, 26, 191, 70), 3.0f);
      ImGui::SetTooltip("joint %d (%s): click for its transform A%d", *named + 1,
                        sheet.joint_names[static_cast<std::size_t>(*named)].c_str(), *named + 1);
      if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        state.panels.derivation.step = stepOfJoint(sheet, *named);
        state.panels.derivation.all_steps = false;
      }
    }
  }
  paintMath(draw, picture, origin, formulaFont(state), ImGui::GetColorU32(ImGuiCol_Text));
}

/// Step k's matrix at the shown q, laid out again only when q moves.
const std::optional<typeset::MathPicture>& substituted(AppState& state, const DerivationSheet& sheet, std::size_t k) {
  DerivationPanelState::Laid& laid = state.panels.derivation.laid;
  const Eigen::VectorXd q = shownConfiguration(*state.open.results, state.view);
  DerivationPanelState::Laid::Substituted& s = laid.substituted[k];
  if (s.q.size() == q.size() && s.q == q) return s.picture;
  s = {q, std::nullopt};
  if (const std::optional<std::string> latex = substitutedLatex(sheet, k, q)) {
    ImFont* font = formulaFont(state);
    s.picture = fitted(typeset::readMath(*latex), imguiMathMetrics(font), font->FontSize, laid.fit_width);
  }
  return s.picture;
}

/// Step k: its title, its formula, its note, and with "substitute q" its matrix at the shown q.
void showStep(AppState& state, const DerivationSheet& sheet, std::size_t k, bool current) {
  const DerivationStep& step = sheet.steps[k];
  if (step.kind != StepKind::Definitions && state.panels.derivation.all_steps) {  // else the step's combo says it
    if (current)
      ImGui::TextColored(severityColour(Severity::Warning, state.settings.light_theme), "%s", step.title.c_str());
    else
      ImGui::TextDisabled("%s", step.title.c_str());
  }
  const typeset::MathPicture& laid_out = picture(state, k);
  if (step.latex.size() > kMaxPaneFormulaBytes)
    hint(("too long to typeset here (" + std::to_string(step.latex.size()) +
          " characters of LaTeX): kinelab derive writes it whole")
             .c_str());
  else if (!sheet.formulas[k].empty())
    formula(state, sheet, laid_out, step.joint);
  if (current) markItem(state, "derivation formula");
  if (!step.note.empty()) {  // wrapped to the visible width, not to the widest formula's
    ImGui::PushTextWrapPos(ImGui::GetScrollX() + ImGui::GetWindowWidth() - ImGui::GetStyle().WindowPadding.x);
    ImGui::TextDisabled("%s", step.note.c_str());
    ImGui::PopTextWrapPos();
  }
  if (!state.panels.derivation.substitute) return;
  try {
    if (const std::optional<typeset::MathPicture>& at_q = substituted(state, sheet, k))
      formula(state, sheet, *at_q, step.joint);
  } catch (const std::exception& e) {  // the shown q belongs to a robot the sheet is not of yet
    hint(e.what());
  }
}

void steps(AppState& state, const DerivationSheet& sheet) {
  DerivationPanelState& p = state.panels.derivation;
  ImGui::BeginChild("formulas", ImVec2(0.0f, 0.0f), false, ImGuiWindowFlags_HorizontalScrollbar);
  if (p.all_steps) {
    for (std::size_t k = 0; k < sheet.steps.size(); ++k) {
      ImGui::PushID(static_cast<int>(k));
      showStep(state, sheet, k, k == p.step);
      ImGui::PopID();
    }
  } else {
    showStep(state, sheet, p.step, true);
    if (p.step + 1 < sheet.steps.size() && !isStop(sheet, p.step + 1)) showStep(state, sheet, p.step + 1, false);
  }
  ImGui::EndChild();
}

void exportButtons(AppState& state) {
  const std::string what = "derivation-" + std::to_string(state.panels.derivation.step + 1);
  sameLineIfFits(buttonWidth("PNG") + buttonWidth("SVG"));
  if (ImGui::SmallButton("PNG")) state.queue(ActionKind::FormulaPng, exportPath(state.panels.exports, what, ".png"));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("save the step shown as %s", exportPath(state.panels.exports, what, ".png").c_str());
  ImGui::SameLine();
  if (ImGui::SmallButton("SVG")) state.queue(ActionKind::FormulaSvg, exportPath(state.panels.exports, what, ".svg"));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("save the step shown as %s", exportPath(state.panels.exports, what, ".svg").c_str());
}

}  // namespace

void derivationPanel(AppState& state) {
  if (state.panels.answerHidden()) return hint("hidden in the exercise until its answer is shown (Robot panel)");
  followLoad(state);
  DerivationPanelState& p = state.panels.derivation;
  state.open.derivations.request({state.open.document, p.keep, p.description, p.abbreviate});
  const std::shared_ptr<const DerivationSheet> sheet = state.open.derivations.latest();
  // Until the newly loaded robot's sheet is in, none: the last robot's is another arm's.
  if (!sheet || !sheet->query.document || sheet->query.document->stamps.loaded != p.loaded) return hint("deriving...");
  descriptionChoice(state, *sheet);
  parameterChoice(state, *sheet);
  if (!sheet->joint_legend.empty()) hint(sheet->joint_legend.c_str());
  if (state.open.derivations.busy()) ImGui::TextDisabled("deriving... (the last derivation is shown)");
  if (!sheet->problem.empty())
    ImGui::TextColored(severityColour(Severity::Warning, state.settings.light_theme), "%s", sheet->problem.c_str());
  if (sheet->steps.empty()) return;
  if (p.laid.sheet != sheet) {
    p.step = stepTitled(*sheet, p.step_title, p.step);
    if (state.lesson && !p.step_title.empty() && sheet->steps[p.step].title != p.step_title)
      state.say("this lesson's step names a derivation step '" + p.step_title + "' the derivation has not",
                Severity::Warning);
  }
  if (p.show_joint) {  // clicked in the 3-D view
    p.step = stepOfJoint(*sheet, *p.show_joint);
    p.all_steps = false;
    p.show_joint.reset();
  }
  stepChoice(state, *sheet);
  p.step_title = sheet->steps[p.step].title;
  exportButtons(state);
  ImGui::Separator();
  layOut(state, sheet, ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ScrollbarSize);
  steps(state, *sheet);
}

bool writeFormulaExport(AppState& state, ActionKind kind, const std::string& path) {
  const DerivationPanelState::Laid& laid = state.panels.derivation.laid;
  const std::size_t k = state.panels.derivation.step;
  if (!laid.sheet || k >= laid.pictures.size() || !laid.pictures[k] || laid.pictures[k]->glyphs.empty())
    return state.refuse("no typeset step to export: nothing written to " + path);
  const typeset::MathPicture& picture = *laid.pictures[k];
  const int width = static_cast<int>(std::ceil(picture.width + 2 * kExportMargin));
  const int height = static_cast<int>(std::ceil(picture.height + 2 * kExportMargin));
  try {
    if (kind == ActionKind::FormulaSvg) {
      typeset::SvgStyle style;
      style.margin_px = kExportMargin;
      writeFileAtomically(path, typeset::toSvg(picture, style));
    } else {
      if (width > kMaxExportSide || height > kMaxExportSide)
        throw std::runtime_error("a " + std::to_string(width) + "x" + std::to_string(height) +
                                 " px formula is too large for a PNG (at most " + std::to_string(kMaxExportSide) +
                                 " px a side): export it as SVG");
      ImFont* font = laid.large ? largeFont() : ImGui::GetIO().Fonts->Fonts[0];
      writePng(drawOffscreen(width, height,
                             [&](ImDrawList& list) {
                               paintMath(list, picture, ImVec2(kExportMargin, kExportMargin), font,
                                         IM_COL32(20, 20, 20, 255));
                             }),
               path);
    }
    state.say("wrote " + path + " (" + std::to_string(width) + "x" + std::to_string(height) + ")");
    return true;
  } catch (const std::exception& e) {
    return state.refuse(e.what());
  }
}

}  // namespace kinelab
