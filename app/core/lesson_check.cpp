// The derivation titles of a lesson checked against the derivations themselves.
#include "lesson_check.hpp"

#include <algorithm>

#include "derivation_sheet.hpp"
#include "scene_document.hpp"

namespace kinelab {

void checkDerivationTitles(const Lesson& lesson) {
  for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
    const LessonStep& step = lesson.steps[k];
    if (step.derivation.empty()) continue;
    const auto document = std::make_shared<const SceneDocument>(loadDocument(step.subject));
    const DerivationSheet sheet = deriveSheet({document, {}, step.derivation_as, false});
    const auto titled = [&](const DerivationStep& s) { return s.title == step.derivation; };
    if (std::any_of(sheet.steps.begin(), sheet.steps.end(), titled)) continue;
    std::string titles;
    for (const DerivationStep& s : sheet.steps)
      if (s.kind != StepKind::Definitions) titles += (titles.empty() ? "" : "; ") + s.title;
    throw FileError(lesson.file, step.line, "steps[" + std::to_string(k) + "].derivation",
                    "the derivation has no step titled " + quote(step.derivation) + " (its steps: " + titles + ")");
  }
}

}  // namespace kinelab
