// The headless Platform: an EGL context with no window system and an offscreen target of a fixed
// size; each frame can be captured as an Image.
#pragma once

#include <memory>

#include "egl_context.hpp"
#include "image.hpp"
#include "offscreen_target.hpp"
#include "platform.hpp"

namespace kinelab {

class HeadlessPlatform : public Platform {
 public:
  /// A context of `flavour` and a target of the size. Throws EglError when there is no usable EGL,
  /// std::runtime_error for a bad size.
  HeadlessPlatform(int width, int height, int samples, GlFlavour flavour = GlFlavour::DesktopCore33);
  FramebufferSize framebufferSize() const override { return {target_->width(), target_->height()}; }
  unsigned framebufferObject() const override { return target_->framebuffer(); }
  /// Makes its context current (another headless platform may have been made since) and binds its target.
  void beginFrame() override;
  void endFrame() override;
  Image capture() const { return target_->read(); }
  const EglContext& context() const { return context_; }

 private:
  EglContext context_;
  std::unique_ptr<OffscreenTarget> target_;
};

}  // namespace kinelab
