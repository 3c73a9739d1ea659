// A lesson's steps applied to the app: the document, the view and the panels each step asks for.
#include "lesson_player.hpp"

#include <algorithm>

namespace kinelab {
namespace {

/// The step's subject as a document with the step's run and display, read once per lesson and copied
/// with fresh stamps (its results computed anew, as for a newly loaded file).
std::shared_ptr<const SceneDocument> stepDocument(AppState& state, const LessonStep& step) {
  std::shared_ptr<const SceneDocument>& read = state.lesson->documents[step.subject];
  if (!read) read = std::make_shared<const SceneDocument>(loadDocument(step.subject, state.open.urdf));
  SceneDocument document = *read;
  if (step.motion) {
    document.motion = step.motion;
    document.description = "this step's run: " + clikSummary(step.motion->clik);
  }
  document.display = step.display;
  document.stamps = freshStamps();
  return std::make_shared<const SceneDocument>(std::move(document));
}

/// What the step shows beside the arm: its configuration, construction, derivation step, plot tab.
void applyStep(AppState& state, const LessonStep& step) {
  if (step.q) {
    state.view.jogging = true;
    state.view.playing = false;
    state.view.pose = Eigen::Map<const Eigen::VectorXd>(step.q->data(), static_cast<Eigen::Index>(step.q->size()));
  }
  const std::optional<LessonConstruction>& c = step.construction;
  if (c && !state.panels.answerHidden())  // an exercise's answer stays hidden in a lesson too
    state.view.construction = ViewState::Construction{c->row, c->convention, state.panels.dh_sign_rule, c->both};
  state.lesson->derivation_shown = !step.derivation.empty();
  DerivationPanelState& derivation = state.panels.derivation;
  derivation = DerivationPanelState{};
  derivation.loaded = state.open.document->stamps.loaded;  // the choices below are this document's
  derivation.step_title = step.derivation;
  derivation.description = step.derivation_as;
  if (step.plot) state.panels.plot_tab = *step.plot;
}

}  // namespace

void openLesson(AppState& state, const std::string& name_or_path, std::size_t step) {
  try {
    LessonRun run;
    run.name = name_or_path;
    run.lesson = std::make_shared<const Lesson>(loadLesson(name_or_path));
    state.lesson = std::move(run);
  } catch (const std::exception& e) {
    return state.say(e.what(), Severity::Error);
  }
  goToStep(state, step);
}

void goToStep(AppState& state, std::size_t k) {
  LessonRun& run = *state.lesson;
  run.step = std::min(k, run.lesson->steps.size() - 1);
  run.blank = false;
  run.task = {};
  const LessonStep& step = run.lesson->steps[run.step];
  try {
    showDocument(state, step.subject, stepDocument(state, step), state.view_aspect);
  } catch (const std::exception& e) {
    return state.say("lesson step " + std::to_string(run.step + 1) + ": " + e.what(), Severity::Error);
  }
  state.open.as_filed.is_scene = step.is_scene;
  if (step.motion) state.open.as_filed.stamps.path = state.open.as_filed.stamps.clik = 0;  // not its file's run
  applyStep(state, step);
}

std::optional<std::size_t> stepOn(const LessonRun& run, int by) {
  const auto last = static_cast<long>(run.lesson->steps.size()) - 1;
  const long k = std::clamp(static_cast<long>(run.step) + by, 0L, last);
  if (k == static_cast<long>(run.step)) return std::nullopt;
  return static_cast<std::size_t>(k);
}

void stepLesson(AppState& state, int by) {
  if (!state.lesson) return;
  if (const auto k = stepOn(*state.lesson, by)) goToStep(state, *k);
}

}  // namespace kinelab
