// Which OpenGL the renderer talks to: desktop OpenGL 3.3 core (GLFW windows, EGL stills) or
// OpenGL ES 3.0, which is what WebGL2 is. The shaders are written once, in the GLSL both accept;
// their #version line (and ES's default precisions) come from the flavour.
#pragma once

#include "name_table.hpp"

namespace kinelab {

enum class GlFlavour { DesktopCore33, Es30 };

/// The flavour of the platform's own contexts: WebGL2 in the browser, desktop OpenGL elsewhere.
#ifdef __EMSCRIPTEN__
inline constexpr GlFlavour kPlatformGlFlavour = GlFlavour::Es30;
#else
inline constexpr GlFlavour kPlatformGlFlavour = GlFlavour::DesktopCore33;
#endif

inline constexpr NameTable<GlFlavour, 2> kGlFlavourNames{
    {{{GlFlavour::DesktopCore33, "OpenGL 3.3 core"}, {GlFlavour::Es30, "OpenGL ES 3.0"}}}};
inline const char* glFlavourName(GlFlavour flavour) { return kGlFlavourNames.name(flavour); }

/// The lines each shader starts with in `flavour`, ending with "#line 1" so that compiler logs
/// give the file's own line numbers.
inline const char* glslPreamble(GlFlavour flavour) {
  return flavour == GlFlavour::Es30 ? "#version 300 es\nprecision highp float;\nprecision highp int;\n#line 1\n"
                                    : "#version 330 core\n#line 1\n";
}

}  // namespace kinelab
