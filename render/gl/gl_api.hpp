// The one place that includes the OpenGL API. On the desktop: the core profile, whose entry points
// libOpenGL (glvnd) exports, so no loader is needed for the context types we make (EGL, GLX
// through GLFW). In the browser: OpenGL ES 3.0, which emscripten maps onto WebGL2.
#pragma once

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
#endif
