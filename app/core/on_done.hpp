// What a worker calls when a computation ends, for whoever waits on its results without polling
// (the window's loop, asleep until something changes): set by the waiting side, called on the
// worker's thread. The results and derivation workers share it.
#pragma once

#include <functional>
#include <mutex>
#include <utility>

namespace kinelab {

class OnDone {
 public:
  void set(std::function<void()> on_done) {
    std::lock_guard lock(mutex_);
    on_done_ = std::move(on_done);
  }
  bool isSet() const {
    std::lock_guard lock(mutex_);
    return static_cast<bool>(on_done_);
  }
  /// Calls it, if set, with `held` (the worker's own lock) released meanwhile: it may post to a window.
  void call(std::unique_lock<std::mutex>& held) const {
    std::function<void()> on_done;
    {
      std::lock_guard lock(mutex_);
      on_done = on_done_;
    }
    if (!on_done) return;
    held.unlock();
    on_done();
    held.lock();
  }

 private:
  mutable std::mutex mutex_;
  std::function<void()> on_done_;
};

}  // namespace kinelab
