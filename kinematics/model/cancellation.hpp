// Asking a long computation on another thread to stop: a flag it polls between steps, and the
// exception it throws when it sees the flag set (the caller discards the half-done work).
#pragma once

#include <atomic>
#include <stdexcept>

namespace kinelab {

/// Set (by any thread) to ask a running computation to stop. Polled with relaxed loads: a stop is
/// seen within a few thousand steps, which is all a superseded run needs.
using CancelFlag = std::atomic<bool>;

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled: a newer request superseded this computation") {}
};

/// Throws Cancelled when `flag` is given and set.
inline void stopIfCancelled(const CancelFlag* flag) {
  if (flag && flag->load(std::memory_order_relaxed)) throw Cancelled();
}

}  // namespace kinelab
