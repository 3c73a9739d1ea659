// The state dump and the items' places.
#include "state_dump.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace kinelab {

void writeStateDump(const AppState& state, std::ostream& out) {
  const SceneDocument& document = *state.open.document;
  const Eigen::VectorXd q = shownConfiguration(state);
  nlohmann::ordered_json dump{{"subject", state.open.subject},
                              {"time", state.view.time},
                              {"playing", state.view.playing},
                              {"jogging", state.view.jogging},
                              {"q", std::vector<double>(q.data(), q.data() + q.size())}};
  const std::optional<DhTable>& table = document.robot.dh();
  if (table && !state.panels.answerHidden()) {  // an exercise's answer stays out of the dump too
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const DhRow& r : table->rows) rows.push_back({r.a, r.alpha, r.d, r.theta});
    dump["dh"] = rows;
  }
  if (document.motion) {
    nlohmann::ordered_json waypoints = nlohmann::ordered_json::array();
    for (const Eigen::Vector3d& w : document.motion->plan.waypoints) waypoints.push_back({w.x(), w.y(), w.z()});
    dump["waypoints"] = waypoints;
    dump["gain"] = document.motion->clik.gain[0];
    dump["rms_error"] = state.open.results->run ? state.open.results->run->rms_error_after_settling : -1.0;
  }
  dump["camera"] = viewKindName(state.view.camera.view);
  nlohmann::ordered_json plots = nlohmann::ordered_json::object();
  for (const auto& [tab, interaction] : state.panels.plot_views) {
    nlohmann::ordered_json entry{{"zoomed", interaction.zoom.has_value()}, {"hidden", interaction.hidden}};
    if (interaction.zoom) entry["time"] = {interaction.zoom->x.lo, interaction.zoom->x.hi};
    plots[kPlotTabNames.name(tab)] = entry;
  }
  dump["plots"] = plots;
  dump["derivation"] = {{"shown", state.derivationShown() && !state.panels.answerHidden()},
                        {"step", state.panels.derivation.step_title}};
  if (const std::optional<ViewState::Construction>& shown = state.view.construction)
    dump["construction"] = {{"step", shown->step},
                            {"convention", shown->both ? "both" : dhConventionName(shown->convention)}};
  else
    dump["construction"] = nullptr;
  dump["exercise"] = {{"on", state.panels.exercise.on}, {"answer_shown", state.panels.exercise.answer_shown}};
  dump["student_verdict"] = state.panels.student_verdict;
  if (state.lesson) {
    dump["lesson"] = {{"title", state.lesson->lesson->title},
                      {"step", state.lesson->step + 1},
                      {"of", state.lesson->lesson->steps.size()},
                      {"blank", state.lesson->blank}};
    if (const auto& task = state.lesson->lesson->steps[state.lesson->step].task) {
      const std::optional<TaskVerdict>& verdict = state.lesson->task.verdict;
      dump["lesson"]["task"] = {{"kind", kTaskKindNames.name(task->kind)},
                                {"right", verdict && verdict->right},
                                {"verdict", verdict ? verdict->text : ""}};
    }
  } else {
    dump["lesson"] = nullptr;
  }
  dump["presentation"] = state.presentation;
  dump["status"] = state.status;
  dump["severity"] = kSeverityNames.name(state.status_severity);
  // Text that is not UTF-8 (a file name's bytes in the status) is replaced, not a reason to fail.
  out << dump.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << '\n';
}

void writePlaces(const AppState& state, std::ostream& out) {
  for (const auto& [name, box] : state.hooks.places) {
    out << name << '\t';
    for (int k = 0; k < 4; ++k) out << std::lround(box[static_cast<std::size_t>(k)]) << (k < 3 ? ' ' : '\n');
  }
}

}  // namespace kinelab
