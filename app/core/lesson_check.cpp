// A lesson checked against its robots: the derivation titles against the derivations, the branch
// tasks against the IK.
#include "lesson_check.hpp"

#include <algorithm>

#include "derivation_sheet.hpp"
#include "lesson_tasks.hpp"
#include "scene_document.hpp"

namespace kinelab {

namespace {

void checkDerivationTitle(const Lesson& lesson, std::size_t k, const std::shared_ptr<const SceneDocument>& document) {
  const LessonStep& step = lesson.steps[k];
  const DerivationSheet sheet = deriveSheet({document, {}, step.derivation_as, false});
  const auto titled = [&](const DerivationStep& s) { return s.title == step.derivation; };
  if (std::any_of(sheet.steps.begin(), sheet.steps.end(), titled)) return;
  std::string titles;
  for (const DerivationStep& s : sheet.steps)
    if (s.kind != StepKind::Definitions) titles += (titles.empty() ? "" : "; ") + s.title;
  throw FileError(lesson.file, step.line, "steps[" + std::to_string(k) + "].derivation",
                  "the derivation has no step titled " + quote(step.derivation) + " (its steps: " + titles + ")");
}

/// The branch the jog takes from the step's configuration.
void checkBranchTask(const Lesson& lesson, std::size_t k, const Robot& robot) {
  const LessonStep& step = lesson.steps[k];
  const BranchQuestion question = branchQuestion(robot, step);
  if (!question.taken)
    throw FileError(lesson.file, step.line, "steps[" + std::to_string(k) + "].task",
                    "the branch task's target has no branch to take: " + question.reason);
}

}  // namespace

void checkLesson(const Lesson& lesson) {
  for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
    const LessonStep& step = lesson.steps[k];
    const bool branch_task = step.task && step.task->kind == TaskKind::Branch;
    if (step.derivation.empty() && !branch_task) continue;
    const auto document = std::make_shared<const SceneDocument>(loadDocument(step.subject));
    if (!step.derivation.empty()) checkDerivationTitle(lesson, k, document);
    if (branch_task) checkBranchTask(lesson, k, document->robot);
  }
}

}  // namespace kinelab
