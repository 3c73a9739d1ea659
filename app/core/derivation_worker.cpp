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
  }
  wake_.notify_all();
}

std::shared_ptr<const DerivationSheet> DerivationWorker::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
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
  lock.unlock();
  auto sheet = std::make_shared<const DerivationSheet>(deriveSheet(query));  // never throws for bad input
  query.document.reset();
  lock.lock();
  latest_ = std::move(sheet);
  running_ = false;
  done_.notify_all();
}

}  // namespace kinelab
