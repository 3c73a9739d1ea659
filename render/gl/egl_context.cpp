// An OpenGL 3.3 core or ES 3.0 context through EGL without a window system (Mesa's llvmpipe on a GPU-less machine).
#include "egl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <cstring>
#include <vector>

#include "gl_api.hpp"

namespace kinelab {
namespace {

std::string errorName(EGLint error) {
  switch (error) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error " + std::to_string(error);
  }
}

[[noreturn]] void fail(const std::string& step) {
  throw EglError("EGL: " + step + " (" + errorName(eglGetError()) +
                 "); headless rendering needs Mesa's EGL (Debian: libegl1 libegl-mesa0 libgl1-mesa-dri)");
}

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p; p = std::strstr(p + 1, name))
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

}  // namespace

EglContext::EglContext(GlFlavour flavour) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display || !hasExtension(client, "EGL_EXT_platform_base"))
    throw EglError(
        std::string("EGL: no EGL implementation offers displays without a window system (client extensions: ") +
        (client && *client ? client : "none") +
        "); headless rendering needs Mesa's EGL (Debian: libegl1 libegl-mesa0 libgl1-mesa-dri)");
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLint major = 0, minor = 0;
  if (hasExtension(client, "EGL_MESA_platform_surfaceless")) {
    display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display != EGL_NO_DISPLAY && eglInitialize(display, &major, &minor)) platform_ = "surfaceless";
  }
  if (platform_.empty() && hasExtension(client, "EGL_EXT_platform_device")) {
    auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLDeviceEXT devices[8];
    EGLint count = 0;
    if (query_devices && query_devices(8, devices, &count) && count > 0) {
      display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
      if (display != EGL_NO_DISPLAY && eglInitialize(display, &major, &minor)) platform_ = "device";
    }
  }
  if (platform_.empty()) fail("no EGL display on the surfaceless platform or any EGL device");
  display_ = display;
  const bool es = flavour == GlFlavour::Es30;
  if (!eglBindAPI(es ? EGL_OPENGL_ES_API : EGL_OPENGL_API))
    fail(std::string("this EGL has no ") + (es ? "OpenGL ES" : "desktop OpenGL"));
  const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, es ? EGL_OPENGL_ES3_BIT : EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  eglChooseConfig(display, config_attributes, &config, 1, &configs);
  const EGLint desktop_attributes[] = {
      EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  const EGLint es_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
  const EGLint* context_attributes = es ? es_attributes : desktop_attributes;
  // A context without a config (EGL_KHR_no_config_context) when no config is offered: we draw
  // into framebuffer objects only.
  context_ = eglCreateContext(display, configs > 0 ? config : EGLConfig(nullptr), EGL_NO_CONTEXT, context_attributes);
  if (context_ == EGL_NO_CONTEXT) {
    eglTerminate(display);
    fail(std::string("cannot create an ") + glFlavourName(flavour) + " context");
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, static_cast<EGLContext>(context_))) {
    eglDestroyContext(display, static_cast<EGLContext>(context_));
    eglTerminate(display);
    fail("cannot make the context current without a surface");
  }
}

void EglContext::makeCurrent() const {
  if (eglGetCurrentContext() != static_cast<EGLContext>(context_) &&
      !eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, static_cast<EGLContext>(context_)))
    throw EglError("cannot make the headless context current again");
}

EglContext::~EglContext() {
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, static_cast<EGLContext>(context_));
  // The display stays initialised for the rest of the process: a later context reuses it (no
  // second ~85 ms driver start), and Mesa 22.3's eglTerminate unloads its driver leaving two
  // small allocations behind that LeakSanitizer reports against an unknown module.
}

std::string EglContext::renderer() const {
  const auto* text = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return text ? text : "?";
}

}  // namespace kinelab
