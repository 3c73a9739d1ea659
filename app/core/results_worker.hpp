// Computes documents' results on a thread of its own, so that a frame never waits: the frame takes
// the newest complete results (double-buffered: the worker fills one set while the frame draws the
// other) and a newer document supersedes an older one. In the browser there is no thread: the
// page computes between frames (runPending; web/README.md says why).
#pragma once

#include <array>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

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
  /// Blocks until every request made so far has its results (headless stills, tests).
  void wait();
  /// Where there is no worker thread (the browser build), computes the waiting request here and
  /// now; elsewhere does nothing (the thread does it).
  void runPending();
  /// Wall time of the last complete computation, ms.
  double lastComputeMs() const;

  static constexpr std::chrono::milliseconds kCancelAfter{40};
  /// Computations start at most this often: a drag's results refresh 30 times a second, which is
  /// all the eye needs, and the frames in between keep the CPU (on two cores, a worker busy on
  /// every frame's edit slows every frame by the CPU it takes). A single edit starts at once.
  static constexpr std::chrono::milliseconds kMinInterval{33};

 private:
  void loop();
  /// Takes the pending request, computes it with `lock` released, and publishes its results.
  void computePending(std::unique_lock<std::mutex>& lock);
  /// Storage for the next run: a slot no published results hold any more (its log's memory is
  /// reused), else fresh. Called on the worker thread only.
  std::shared_ptr<ClikResult> freeRunStorage();

  mutable std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::shared_ptr<const SceneDocument> pending_;
  std::shared_ptr<const SceneResults> latest_;
  bool running_ = false;
  bool stopping_ = false;
  std::chrono::steady_clock::time_point started_;  ///< of the computation running or last run
  double last_ms_ = 0.0;
  CancelFlag cancel_{false};
  std::array<std::shared_ptr<ClikResult>, 2> run_slots_;  ///< the two buffers of the run's log
  std::thread thread_;  ///< last: starts once the members it uses exist; none in the browser
};

}  // namespace kinelab
