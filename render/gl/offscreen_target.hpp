// A framebuffer object to render into without a window: colour and depth, multisampled or not; a
// multisampled one is resolved into a plain colour buffer for reading back as an Image.
#pragma once

#include "gl_api.hpp"
#include "image.hpp"

namespace kinelab {

class OffscreenTarget {
 public:
  /// Needs a current GL context. `samples` 0 or 1 = no multisampling. Throws std::runtime_error
  /// when the framebuffer is incomplete or the size is not positive.
  OffscreenTarget(int width, int height, int samples);
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  void bind() const;
  GLuint framebuffer() const { return draw_fbo_; }
  /// Resolves the samples and reads the picture (top row first).
  Image read() const;
  /// Resolves the samples into the target's own single-sampled copy, once per picture drawn (a
  /// single-sampled target is its own copy)...
  void resolve() const;
  /// ...which is then copied as often as needed: a plain copy costs a fraction of a resolve on a
  /// software rasteriser (a frame whose 3-D view did not change pays only this). (x, y) in GL's
  /// convention, from the bottom left of `framebuffer`.
  void copyResolvedInto(GLuint framebuffer, int x, int y) const;

 private:
  int width_, height_, samples_;
  GLuint draw_fbo_ = 0, resolve_fbo_ = 0, colour_ = 0, depth_ = 0, resolved_colour_ = 0;
};

/// The picture in a single-sampled framebuffer (0: the window's back buffer), top row first, opaque.
Image readFramebuffer(GLuint framebuffer, int width, int height);

}  // namespace kinelab
