// The results thread: one request at a time, the newest wins, cancelled runs are dropped.
#include "elapsed.hpp"
#include "results_worker.hpp"

namespace kinelab {

#ifdef __EMSCRIPTEN__
// The page has no threads (web/README.md): a request waits for runPending, which the
// page's frame loop calls after each frame.
ResultsWorker::ResultsWorker() = default;
#else
ResultsWorker::ResultsWorker() : thread_([this] { loop(); }) {}
#endif

ResultsWorker::~ResultsWorker() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    cancel_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void ResultsWorker::request(std::shared_ptr<const SceneDocument> document) {
  {
    std::lock_guard lock(mutex_);
    pending_ = std::move(document);
    if (running_ && std::chrono::steady_clock::now() - started_ > kCancelAfter) cancel_ = true;
  }
  wake_.notify_all();
}

std::shared_ptr<const SceneResults> ResultsWorker::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

long ResultsWorker::published() const {
  std::lock_guard lock(mutex_);
  return counts_.completed;
}

bool ResultsWorker::busy() const {
  std::lock_guard lock(mutex_);
  return running_ || pending_;
}

void ResultsWorker::wait() {
  if (!thread_.joinable()) return runPending();
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return !running_ && !pending_; });
}

double ResultsWorker::lastComputeMs() const {
  std::lock_guard lock(mutex_);
  return last_ms_;
}

ResultsWorker::Counts ResultsWorker::counts() const {
  std::lock_guard lock(mutex_);
  return counts_;
}

std::shared_ptr<ClikResult> ResultsWorker::RunStoragePool::take() {
  std::unique_ptr<ClikResult> storage;
  {
    std::lock_guard lock(mutex_);
    if (!free_.empty()) {
      storage = std::move(free_.back());
      free_.pop_back();
    }
  }
  if (!storage) storage = std::make_unique<ClikResult>();
  return {storage.release(), [pool = shared_from_this()](ClikResult* released) { pool->giveBack(released); }};
}

void ResultsWorker::RunStoragePool::giveBack(ClikResult* storage) {
  std::unique_ptr<ClikResult> owned(storage);
  // Two logs are all the frame and the worker hold at once; a third's memory goes back to the system.
  constexpr std::size_t kKept = 2;
  std::lock_guard lock(mutex_);
  if (free_.size() < kKept) free_.push_back(std::move(owned));
}

void ResultsWorker::loop() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stopping_ || pending_; });
    if (stopping_) return;
    // A request soon after the last start waits out kMinInterval (a newer one may replace it meanwhile).
    const auto not_before = started_ + kMinInterval;
    if (std::chrono::steady_clock::now() < not_before) {
      wake_.wait_until(lock, not_before, [this] { return stopping_; });
      if (stopping_) return;
    }
    computePending(lock);
  }
}

void ResultsWorker::runPending() {
  if (thread_.joinable()) return;
  std::unique_lock lock(mutex_);
  if (pending_) computePending(lock);
}

void ResultsWorker::computePending(std::unique_lock<std::mutex>& lock) {
  std::shared_ptr<const SceneDocument> document = std::move(pending_);
  pending_.reset();
  std::shared_ptr<const SceneResults> previous = latest_;
  running_ = true;
  cancel_ = false;
  ++counts_.started;
  started_ = std::chrono::steady_clock::now();
  lock.unlock();
  std::shared_ptr<const SceneResults> results;
  try {
    // One thread: the frame keeps the other core (on two cores, a drag's frames otherwise wait
    // for the CPU the recompute takes, which defeats computing off the frame).
    ComputeOptions options{run_storage_->take(), &cancel_, true};
    results = std::make_shared<const SceneResults>(computeResults(document, previous.get(), options));
  } catch (const Cancelled&) {
    // Superseded: the newer request is pending.
  } catch (const std::exception& e) {
    // computeResults turns failures into problems; this is memory running out or the like.
    SceneResults failed;
    failed.stamp = freshStamp();
    failed.document = document;
    failed.problems = {std::string("results: ") + e.what()};
    results = std::make_shared<const SceneResults>(std::move(failed));
  }
  previous.reset();
  document.reset();
  lock.lock();
  if (results) {
    latest_ = std::move(results);
    last_ms_ = millisecondsSince(started_);
    ++counts_.completed;
  } else {
    ++counts_.cancelled;
  }
  running_ = false;
  done_.notify_all();
  on_done_.call(lock);
}

}  // namespace kinelab
