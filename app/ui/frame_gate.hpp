// When the window draws: nothing while nothing changes (students run Kinelab on laptops, and a
// software rasteriser spends a core on every frame), a few frames after any input or change.
#pragma once

#include <algorithm>

namespace kinelab {

class FrameGate {
 public:
  /// An input event arrived (or the wait for a change ended).
  void woke() { due_ = kFramesAfterChange; }
  /// A frame was drawn; `seconds_until_change` is AppFrame::secondsUntilChange after it (0: the
  /// picture is changing, so the next frames are due too).
  void drew(double seconds_until_change) {
    due_ = seconds_until_change == 0.0 ? kFramesAfterChange : std::max(due_ - 1, 0);
  }
  /// Whether the next frame must be drawn without waiting for input.
  bool due() const { return due_ > 0; }

 private:
  /// What ImGui shows of an input may come a frame or two after it (a popup, a hover), and a
  /// result the worker finished is taken by the frame after.
  static constexpr int kFramesAfterChange = 3;
  int due_ = kFramesAfterChange;
};

}  // namespace kinelab
