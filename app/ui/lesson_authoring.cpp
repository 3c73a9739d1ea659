// The lesson being made is a Lesson of the panels' own; the lesson presented is opened from the
// file it is saved to, as any lesson is.
#include "lesson_authoring.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "angles.hpp"
#include "lesson_file_writer.hpp"

namespace kinelab {
namespace {

void checkLine(const std::string& text, const char* what) {
  if (text.empty()) throw std::invalid_argument(std::string(what) + " is empty");
  if (text.find('\n') != std::string::npos) throw std::invalid_argument(std::string(what) + " fits on one line");
}

void checkCaption(const std::string& caption) {
  if (const std::string problem = captionMathsProblem(caption); !problem.empty())
    throw std::invalid_argument("the caption's maths does not read: " + problem);
}

/// What a lesson file cannot say about the subject shown, or its configuration.
void checkShowable(const AppState& state, const Eigen::VectorXd& q) {
  if (state.open.document->stamps.robot != state.open.as_filed.stamps.robot)
    throw std::invalid_argument("the robot shows edits that " + state.open.subject +
                                "'s file does not have: a step may change a scene's run, not its robot "
                                "(save the robot to a file and show that)");
  const bool urdf_options = !state.open.urdf.tip.empty() || !state.open.urdf.package_paths.empty();
  if (urdf_options && isUrdfPath(state.open.subject))
    throw std::invalid_argument("a lesson names a URDF file alone, without --tip or package folders");
  const Robot& robot = state.open.document->robot;
  for (int j = 0; j < robot.dof(); ++j)
    if (!robot.joints()[j].withinLimits(q[j]))
      throw std::invalid_argument("joint " + robot.joints()[j].name +
                                  " is outside its limits: a lesson's q keeps to them");
}

}  // namespace

LessonStep stepOfView(const AppState& state, const std::string& title, const std::string& caption) {
  checkLine(title, "the step's title");
  checkCaption(caption);
  const SceneDocument& document = *state.open.document;
  const Eigen::VectorXd q = shownConfiguration(state);
  checkShowable(state, q);
  LessonStep step;
  step.title = title;
  step.subject = state.open.subject;
  step.is_scene = state.open.as_filed.is_scene;
  const DocumentStamps& filed = state.open.as_filed.stamps;
  if (document.motion && (!step.is_scene || document.stamps.path != filed.path || document.stamps.clik != filed.clik))
    step.motion = document.motion;  // the run as edited: the step's own
  if (state.view.jogging || !document.motion) step.q = std::vector<double>(q.data(), q.data() + q.size());
  step.display = document.display;
  step.display.options = drawnOptions(document.display.options, state.view.picture);
  step.display.time = document.motion ? state.view.time : 0.0;
  const Camera& camera = state.view.camera;
  const double azimuth = std::remainder(camera.azimuth, 2.0 * kPi);  // an orbit turned round and round
  step.display.camera = {camera.view, camera.projection, azimuth, camera.elevation, std::nullopt, std::nullopt};
  step.caption = caption;
  if (state.derivationShown() && !state.panels.answerHidden() && !state.panels.derivation.step_title.empty()) {
    step.derivation = state.panels.derivation.step_title;
    step.derivation_as = state.panels.derivation.description;
  }
  if (const auto& c = state.view.construction) step.construction = LessonConstruction{c->step, c->convention, c->both};
  if (document.motion) step.plot = state.panels.plot_tab;
  return step;
}

void addStepHere(AppState& state) {
  PanelState::LessonDraft& draft = state.panels.lesson_draft;
  if (!state.ready()) return state.say("no step added: the view is still loading", Severity::Warning);
  try {
    if (draft.lesson.steps.size() >= kMaxLessonSteps)
      throw std::invalid_argument("a lesson has at most " + std::to_string(kMaxLessonSteps) + " steps");
    draft.lesson.steps.push_back(stepOfView(state, draft.step_title, draft.caption));
  } catch (const std::invalid_argument& e) {
    return state.say(std::string("no step added: ") + e.what(), Severity::Error);
  }
  draft.step_title.clear();
  draft.caption.clear();
  state.say("added step " + std::to_string(draft.lesson.steps.size()) + " to '" + draft.lesson.title + "'");
}

void moveDraftStep(AppState& state, std::size_t k, int by) {
  std::vector<LessonStep>& steps = state.panels.lesson_draft.lesson.steps;
  if (k >= steps.size()) return;
  const auto to = std::clamp(static_cast<long>(k) + by, 0L, static_cast<long>(steps.size()) - 1);
  LessonStep moved = std::move(steps[k]);
  steps.erase(steps.begin() + static_cast<std::ptrdiff_t>(k));
  steps.insert(steps.begin() + to, std::move(moved));
}

void deleteDraftStep(AppState& state, std::size_t k) {
  std::vector<LessonStep>& steps = state.panels.lesson_draft.lesson.steps;
  if (k < steps.size()) steps.erase(steps.begin() + static_cast<std::ptrdiff_t>(k));
}

bool saveDraftLesson(AppState& state) {
  PanelState::LessonDraft& draft = state.panels.lesson_draft;
  const std::string path = draft.file.empty() ? exportPath(state.panels.exports, "lesson", ".yaml") : draft.file;
  try {
    checkLine(draft.lesson.title, "the lesson's title");
    saveLessonFile(draft.lesson, path);
  } catch (const std::exception& e) {
    state.say(e.what(), Severity::Error);
    return false;
  }
  const std::size_t n = draft.lesson.steps.size();
  state.say("saved the lesson (" + std::to_string(n) + (n == 1 ? " step" : " steps") + ") to " + path);
  draft.file = path;
  return true;
}

void editPresentedLesson(AppState& state) {
  if (!state.lesson) return;
  PanelState::LessonDraft& draft = state.panels.lesson_draft;
  draft.lesson = *state.lesson->lesson;
  draft.file.clear();  // saved as another file: the built-in's, or the one presented, stays as it is
  state.say("copied '" + draft.lesson.title + "' into \"Make a lesson\": edit it there and save it as a file");
}

}  // namespace kinelab
