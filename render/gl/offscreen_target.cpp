// Offscreen framebuffers: multisampled drawing, resolving, copying and reading back.
#include "offscreen_target.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace kinelab {

OffscreenTarget::OffscreenTarget(int width, int height, int samples)
    : width_(width), height_(height), samples_(samples) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw std::runtime_error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is outside 1x1 .. 16384x16384");
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  // One sample would still make a multisampled buffer (which glReadPixels refuses): 1 means none.
  samples_ = samples <= 1 ? 0 : std::min(samples, max_samples);
  glGenFramebuffers(1, &draw_fbo_);
  glGenRenderbuffers(1, &colour_);
  glGenRenderbuffers(1, &depth_);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  glBindRenderbuffer(GL_RENDERBUFFER, colour_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("offscreen framebuffer incomplete at " + std::to_string(width) + "x" +
                             std::to_string(height));
  if (samples_ == 0) {
    resolve_fbo_ = draw_fbo_;  // its own picture is the resolved one: nothing to copy
  } else {
    glGenFramebuffers(1, &resolve_fbo_);
    glGenRenderbuffers(1, &resolved_colour_);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
    glBindRenderbuffer(GL_RENDERBUFFER, resolved_colour_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolved_colour_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("offscreen resolve framebuffer incomplete");
  }
  bind();
}

OffscreenTarget::~OffscreenTarget() {
  glDeleteFramebuffers(1, &draw_fbo_);
  if (resolve_fbo_ != draw_fbo_) glDeleteFramebuffers(1, &resolve_fbo_);
  GLuint buffers[3] = {colour_, depth_, resolved_colour_};  // GL ignores a 0
  glDeleteRenderbuffers(3, buffers);
}

void OffscreenTarget::bind() const { glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_); }

Image OffscreenTarget::read() const {
  resolve();
  Image image = readFramebuffer(resolve_fbo_, width_, height_);
  bind();
  return image;
}

void OffscreenTarget::resolve() const {
  if (resolve_fbo_ == draw_fbo_) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  bind();
}

void OffscreenTarget::copyResolvedInto(GLuint framebuffer, int x, int y) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  glBlitFramebuffer(0, 0, width_, height_, x, y, x + width_, y + height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
}

Image readFramebuffer(GLuint framebuffer, int width, int height) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  if (framebuffer == 0) glReadBuffer(GL_BACK);
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  // GL's rows run bottom to top; PNG's top to bottom.
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  std::vector<std::uint8_t> swap(row);
  for (int y = 0; y < height / 2; ++y) {
    std::uint8_t* a = &image.rgba[static_cast<std::size_t>(y) * row];
    std::uint8_t* b = &image.rgba[static_cast<std::size_t>(height - 1 - y) * row];
    std::memcpy(swap.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, swap.data(), row);
  }
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;  // opaque picture
  return image;
}

}  // namespace kinelab
