// The undo and redo stacks.
#include "document_history.hpp"

namespace kinelab {
namespace {

const std::string kNothing;

}  // namespace

void DocumentHistory::record(std::shared_ptr<const SceneDocument> before, const std::string& label, bool continuing) {
  redo_.clear();
  const bool same_drag = continuing && extendable_ && !undo_.empty() && undo_.back().label == label;
  extendable_ = true;
  if (same_drag) return;
  undo_.push_back({std::move(before), label});
  if (undo_.size() > kSteps) undo_.pop_front();
}

std::shared_ptr<const SceneDocument> DocumentHistory::step(std::deque<Step>& from, std::deque<Step>& to,
                                                           std::shared_ptr<const SceneDocument> current) {
  if (from.empty()) return nullptr;
  Step step = std::move(from.back());
  from.pop_back();
  to.push_back({std::move(current), step.label});
  extendable_ = false;
  return step.document;
}

std::shared_ptr<const SceneDocument> DocumentHistory::undo(std::shared_ptr<const SceneDocument> current) {
  return step(undo_, redo_, std::move(current));
}

std::shared_ptr<const SceneDocument> DocumentHistory::redo(std::shared_ptr<const SceneDocument> current) {
  return step(redo_, undo_, std::move(current));
}

const std::string& DocumentHistory::undoLabel() const { return undo_.empty() ? kNothing : undo_.back().label; }
const std::string& DocumentHistory::redoLabel() const { return redo_.empty() ? kNothing : redo_.back().label; }

void DocumentHistory::clear() {
  undo_.clear();
  redo_.clear();
  extendable_ = false;
}

}  // namespace kinelab
