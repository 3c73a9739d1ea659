// The derivation thread: one query at a time, the newest waiting one wins.
#include "derivation_worker.hpp"

namespace kinelab {

#ifdef __EMSCRIPTEN__
DerivationWorker::DerivationWorker() = default;
#else
DerivationWorker::DerivationWorker() : thread_([this] { loop(); }) {}
#endif

DerivationWorker::~DerivationWorker() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    cancel_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void DerivationWorker::request(DerivationQuery query) {
  {
    std::lock_guard lock(mutex_);
    if (newest_ && newest_->sameAs(query)) return;
    newest_ = query;
    pending_ = std::move(query);
    if (running_) cancel_ = true;
  }
  wake_.notify_all();
}

std::shared_ptr<const DerivationSheet> DerivationWorker::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

long DerivationWorker::published() const {
  std::lock_guard lock(mutex_);
  return counts_.completed;
}

bool DerivationWorker::busy() const {
  std::lock_guard lock(mutex_);
  return running_ || pending_;
}

void DerivationWorker::wait() {
  if (!thread_.joinable()) return runPending();
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return !running_ && !pending_; });
}

DerivationWorker::Counts DerivationWorker::counts() const {
  std::lock_guard lock(mutex_);
  return counts_;
}

void DerivationWorker::runPending() {
  if (thread_.joinable()) return;
  std::unique_lock lock(mutex_);
  if (pending_) derivePending(lock);
}

void DerivationWorker::loop() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stopping_ || pending_; });
    if (stopping_) return;
    derivePending(lock);
  }
}

void DerivationWorker::derivePending(std::unique_lock<std::mutex>& lock) {
  DerivationQuery query = std::move(*pending_);
  pending_.reset();
  running_ = true;
  cancel_ = false;
  lock.unlock();
  std::shared_ptr<const DerivationSheet> sheet;
  try {
    sheet = std::make_shared<const DerivationSheet>(deriveSheet(query, &cancel_));  // bad input: its problem
  } catch (const Cancelled&) {
    // Superseded: the newer query is pending.
  } catch (const std::exception& e) {  // memory ran out: said as the sheet's problem
    auto failed = std::make_shared<DerivationSheet>();
    failed->query = query;
    failed->problem = std::string("derivation: ") + e.what();
    sheet = std::move(failed);
  }
  lock.lock();
  if (sheet) {
    latest_ = std::move(sheet);
    ++counts_.completed;
  } else {
    ++counts_.cancelled;
  }
  running_ = false;
  done_.notify_all();
  on_done_.call(lock);
}

}  // namespace kinelab
