// A desktop OpenGL 3.3 core context with no window system at all: EGL on Mesa's surfaceless
// platform, or on the first EGL device (EGL_EXT_platform_device) where that is what the driver has.
#pragma once

#include <stdexcept>
#include <string>

namespace kinelab {

class EglError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class EglContext {
 public:
  /// Makes the context current on this thread. Throws EglError saying which step failed and why
  /// (no EGL display or device, no desktop GL, no 3.3 core context) with EGL's error name.
  EglContext();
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
