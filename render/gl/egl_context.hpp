// An OpenGL context with no window system at all: EGL on Mesa's surfaceless platform, or on the
// first EGL device (EGL_EXT_platform_device) where that is what the driver has. Desktop OpenGL 3.3
// core for the renderer; OpenGL ES 3.0 (what WebGL2 is) to check that the shaders serve the browser too.
#pragma once

#include <stdexcept>
#include <string>

#include "gl_flavour.hpp"

namespace kinelab {

class EglError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class EglContext {
 public:
  /// Makes a context of `flavour` current on this thread. Throws EglError saying which step failed
  /// and why (no EGL display or device, no such API, no such context) with EGL's error name.
  explicit EglContext(GlFlavour flavour = GlFlavour::DesktopCore33);
  /// Destroys the context; the EGL display stays initialised for later contexts.
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// "surfaceless" or "device", and GL_RENDERER (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  const std::string& platform() const { return platform_; }
  std::string renderer() const;
  /// Makes this context current on this thread again (after another context was made current).
  void makeCurrent() const;

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string platform_;
};

}  // namespace kinelab
