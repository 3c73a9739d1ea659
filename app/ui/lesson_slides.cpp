// Slides: the app's frame in presentation mode, headless, at each step of the lesson in turn.
#include "lesson_slides.hpp"

#include <cctype>
#include <filesystem>
#include <stdexcept>

#include "app_frame.hpp"
#include "app_start.hpp"
#include "lesson_player.hpp"
#include "panels.hpp"
#include "target_platform.hpp"

namespace kinelab {
namespace {

constexpr std::size_t kMostTitleCharacters = 48;

/// What the status line says went wrong, as the step's failure.
[[noreturn]] void throwFailure(const AppState& state, std::size_t step, const char* what) {
  throw std::runtime_error("slide " + std::to_string(step + 1) + " (" + what + "): " + state.status);
}

/// The step's frame as the projector shows it: the first frame lays the bar out and reframes the
/// camera above it; the next ones draw the step as it settles.
void showStep(AppFrame& frame, AppState& state, std::size_t k) {
  state.say("");
  goToStep(state, k);
  if (state.status_severity == Severity::Error) throwFailure(state, k, "its subject");
  for (int i = 0; i < 3; ++i) {
    settle(state);
    frame.frame(state, 0.0);
  }
}

}  // namespace

std::string slideStem(std::size_t step, std::size_t steps, const std::string& title) {
  const std::size_t digits = std::max<std::size_t>(2, std::to_string(steps).size());
  std::string stem = std::to_string(step);
  stem.insert(0, digits - std::min(digits, stem.size()), '0');
  std::string words;
  for (const char c : title) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\'')  // "the wrist's axes": one word
      continue;
    if (u < 128 && std::isalnum(u))
      words += static_cast<char>(std::tolower(u));
    else if (!words.empty() && words.back() != '-')
      words += '-';
  }
  if (words.size() > kMostTitleCharacters) words.resize(kMostTitleCharacters);
  while (!words.empty() && words.back() == '-') words.pop_back();
  return words.empty() ? stem : stem + "-" + words;
}

std::vector<std::string> writeLessonSlides(const SlidesRequest& request, HeadlessPlatform& headless) {
  AppState state;
  state.presentation = true;
  state.settings.ui_scale = request.ui_scale;
  state.hooks.show_timings = false;
  headless.beginFrame();  // its context is current: the slides draw into a target of their own there
  TargetPlatform platform(request.width, request.height);
  AppFrame frame(platform, nullptr, state.settings);
  loadInto(frame, state, request.lesson);
  if (!state.open.document || !state.lesson) throw std::runtime_error(state.status);
  std::vector<std::string> written;
  const std::size_t steps = state.lesson->lesson->steps.size();
  for (std::size_t k = 0; k < steps; ++k) {
    showStep(frame, state, k);
    const LessonStep& step = state.lesson->lesson->steps[k];
    const std::string stem = (std::filesystem::path(request.folder) / slideStem(k + 1, steps, step.title)).string();
    writePng(frame.capture(), stem + ".png");
    written.push_back(stem + ".png");
    if (step.plot) {
      if (!writePlotExport(state, ActionKind::PlotSvg, stem + "-plot.svg")) throwFailure(state, k, "its plot");
      written.push_back(stem + "-plot.svg");
    }
    if (!step.derivation.empty()) {
      if (!writeFormulaExport(state, ActionKind::FormulaSvg, stem + "-formula.svg"))
        throwFailure(state, k, "its derivation step");
      written.push_back(stem + "-formula.svg");
    }
  }
  return written;
}

}  // namespace kinelab
