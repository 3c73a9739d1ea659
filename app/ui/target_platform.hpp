// A Platform over a single-sampled offscreen target in the current GL context: the app's frame
// resolves its multisampled 3-D view into it and draws the panels on top, whatever the sampling
// of the headless context's own target (the app's stills, its benchmark and a lesson's slides).
#pragma once

#include "offscreen_target.hpp"
#include "platform.hpp"

namespace kinelab {

class TargetPlatform : public Platform {
 public:
  TargetPlatform(int width, int height) : target_(width, height, 1) {}
  FramebufferSize framebufferSize() const override { return {target_.width(), target_.height()}; }
  unsigned framebufferObject() const override { return target_.framebuffer(); }
  void beginFrame() override { target_.bind(); }
  void endFrame() override {}

 private:
  OffscreenTarget target_;
};

}  // namespace kinelab
