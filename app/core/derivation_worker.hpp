// Derives sheets on a thread of its own, so that an edit of the table never waits on the
// derivation, nor a frame: the frame takes the newest sheet, a newer query replaces one not yet
// started and cancels one under way (the Panda with every parameter kept takes seconds; the
// presets' defaults take milliseconds). In the browser there is no thread: the page derives
// between frames (runPending), as it computes results.
#pragma once

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "derivation_sheet.hpp"
#include "on_done.hpp"

namespace kinelab {

class DerivationWorker {
 public:
  DerivationWorker();
  ~DerivationWorker();  ///< cancels a derivation in progress and joins the thread
  DerivationWorker(const DerivationWorker&) = delete;
  DerivationWorker& operator=(const DerivationWorker&) = delete;

  /// Asks for `query`'s sheet unless it is the newest asked for already; a derivation under way
  /// for an older query stops.
  void request(DerivationQuery query);
  /// The newest complete sheet (null before the first); never blocks on a derivation.
  std::shared_ptr<const DerivationSheet> latest() const;
  /// True while a query is waiting or being derived.
  bool busy() const;
  /// `on_done` is called on the worker's thread whenever a computation ends, published or
  /// superseded, so that a window asleep until something changes wakes to show it (the window
  /// passes glfwPostEmptyEvent). Set it before the first request.
  void setOnDone(std::function<void()> on_done) { on_done_.set(std::move(on_done)); }
  /// Whether an on_done was set: a frame need not poll while this worker is busy.
  bool wakesWhenDone() const { return on_done_.isSet(); }
  /// How many have been published so far: a frame that saw fewer has a newer one to show.
  long published() const;
  /// Blocks until every query asked so far has its sheet (headless stills, tests).
  void wait();
  /// Without a thread (the browser), derives the waiting query here; elsewhere does nothing.
  void runPending();
  /// Derivations completed, and stopped for a newer query.
  struct Counts {
    long completed = 0, cancelled = 0;
  };
  Counts counts() const;

 private:
  void loop();
  void derivePending(std::unique_lock<std::mutex>& lock);

  OnDone on_done_;
  mutable std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::optional<DerivationQuery> pending_, newest_;  ///< waiting; the last one asked for
  std::shared_ptr<const DerivationSheet> latest_;
  bool running_ = false, stopping_ = false;
  CancelFlag cancel_{false};  ///< the running derivation's
  Counts counts_;
  std::thread thread_;  ///< last: starts once the members it uses exist; none in the browser
};

}  // namespace kinelab
