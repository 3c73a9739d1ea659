// The one place that includes the OpenGL core-profile API. libOpenGL (glvnd) exports every core
// entry point, so no loader is needed for the context types we make (EGL, GLX through GLFW).
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
