// Wall time for the reports and the frame statistics ("in 412 ms"), on the steady clock.
#pragma once

#include <chrono>

namespace kinelab {

/// Milliseconds since `start`.
inline double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace kinelab
