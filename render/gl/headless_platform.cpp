// The headless platform: an EGL context and an offscreen target.
#include "headless_platform.hpp"

#include "gl_api.hpp"

namespace kinelab {

HeadlessPlatform::HeadlessPlatform(int width, int height, int samples, GlFlavour flavour)
    : context_(flavour), target_(std::make_unique<OffscreenTarget>(width, height, samples)) {}

void HeadlessPlatform::beginFrame() {
  context_.makeCurrent();
  target_->bind();
}

void HeadlessPlatform::endFrame() { glFinish(); }

}  // namespace kinelab
