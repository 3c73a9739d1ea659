// Undo and redo over document edits: the documents before each edit, as shared immutable values
// (an edit copies the robot, the path and the options: a few kilobytes).
#pragma once

#include <deque>
#include <memory>
#include <string>

#include "scene_document.hpp"

namespace kinelab {

class DocumentHistory {
 public:
  /// Remembers `before` as the state an undo of the edit `label` returns to, and forgets what could
  /// be redone. A `continuing` edit with the same label as the last (the frames of one drag) adds
  /// no step: one undo takes the whole drag back.
  void record(std::shared_ptr<const SceneDocument> before, const std::string& label, bool continuing);
  /// The document before the last edit, with `current` kept for redo; null when there is none.
  std::shared_ptr<const SceneDocument> undo(std::shared_ptr<const SceneDocument> current);
  /// The document the last undo left, with `current` kept for undo; null when there is none.
  std::shared_ptr<const SceneDocument> redo(std::shared_ptr<const SceneDocument> current);
  /// What undo or redo would take back or bring back, e.g. "D-H q1 a"; empty when there is nothing.
  const std::string& undoLabel() const;
  const std::string& redoLabel() const;
  void clear();

  static constexpr std::size_t kSteps = 200;  ///< older steps are forgotten

 private:
  struct Step {
    std::shared_ptr<const SceneDocument> document;
    std::string label;
  };
  /// Takes the last step of `from` and keeps `current` at the end of `to`.
  std::shared_ptr<const SceneDocument> step(std::deque<Step>& from, std::deque<Step>& to,
                                            std::shared_ptr<const SceneDocument> current);
  std::deque<Step> undo_, redo_;
  bool extendable_ = false;  ///< the last step was recorded here (no undo or redo since): a drag may extend it
};

}  // namespace kinelab
