// Computes documents' results on a thread of its own, so that a frame never waits: the frame takes
// the newest complete results (double-buffered: the worker fills one set while the frame draws the
// other) and a newer document supersedes an older one. In the browser there is no thread: the
// page computes between frames (runPending; web/README.md says why).
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "on_done.hpp"
#include "scene_results.hpp"

namespace kinelab {

class ResultsWorker {
 public:
  ResultsWorker();
  ~ResultsWorker();  ///< cancels what is running and joins the thread
  ResultsWorker(const ResultsWorker&) = delete;
  ResultsWorker& operator=(const ResultsWorker&) = delete;

  /// Asks for the results of `document`, replacing any request not yet started. A computation in
  /// progress for an older document is cancelled once it has run kCancelAfter: a short one (a
  /// drag's recompute) still completes, so a drag shows results as fast as they come, while a long
  /// one does not hold up the newest edit.
  void request(std::shared_ptr<const SceneDocument> document);
  /// The newest complete results (null before the first); never blocks on a computation.
  std::shared_ptr<const SceneResults> latest() const;
  /// True while a request is waiting or being computed.
  bool busy() const;
  /// `on_done` is called on the worker's thread whenever a computation ends, published or
  /// superseded, so that a window asleep until something changes wakes to show it (the window
  /// passes glfwPostEmptyEvent). Set it before the first request.
  void setOnDone(std::function<void()> on_done) { on_done_.set(std::move(on_done)); }
  /// Whether an on_done was set: a frame need not poll while this worker is busy.
  bool wakesWhenDone() const { return on_done_.isSet(); }
  /// How many have been published so far: a frame that saw fewer has a newer one to show.
  long published() const;
  /// Blocks until every request made so far has its results (headless stills, tests).
  void wait();
  /// Where there is no worker thread (the browser build), computes the waiting request here and
  /// now; elsewhere does nothing (the thread does it).
  void runPending();
  /// Wall time of the last complete computation, ms.
  double lastComputeMs() const;

  /// What the worker has done so far: computations started, published and dropped as superseded.
  struct Counts {
    long started = 0, completed = 0, cancelled = 0;
  };
  Counts counts() const;

  static constexpr std::chrono::milliseconds kCancelAfter{40};
  /// Computations start at most this often: a drag's results refresh 30 times a second, which is
  /// all the eye needs, and the frames in between keep the CPU (on two cores, a worker busy on
  /// every frame's edit slows every frame by the CPU it takes). A single edit starts at once.
  static constexpr std::chrono::milliseconds kMinInterval{33};

 private:
  void loop();
  /// Takes the pending request, computes it with `lock` released, and publishes its results.
  void computePending(std::unique_lock<std::mutex>& lock);
  /// Runs' logs, reused: a run's storage returns here, under the pool's own lock, when the last
  /// results holding it are released (on whichever thread), so the next run that overwrites it
  /// comes after every read of the old results. Shared with those results' deleters, which may
  /// outlive the worker.
  class RunStoragePool : public std::enable_shared_from_this<RunStoragePool> {
   public:
    std::shared_ptr<ClikResult> take();

   private:
    void giveBack(ClikResult* storage);
    std::mutex mutex_;
    std::vector<std::unique_ptr<ClikResult>> free_;
  };

  OnDone on_done_;
  mutable std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::shared_ptr<const SceneDocument> pending_;
  std::shared_ptr<const SceneResults> latest_;
  bool running_ = false;
  bool stopping_ = false;
  std::chrono::steady_clock::time_point started_;  ///< of the computation running or last run
  double last_ms_ = 0.0;
  CancelFlag cancel_{false};
  Counts counts_;
  std::shared_ptr<RunStoragePool> run_storage_ = std::make_shared<RunStoragePool>();
  std::thread thread_;  ///< last: starts once the members it uses exist; none in the browser
};

}  // namespace kinelab
