// Each segment becomes a screen-aligned quad `width` pixels wide (core profiles need not draw wide
// lines). A segment that crosses the near plane is cut there first, so lines behind the eye vanish.
#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

in vec4 line_colour[];
out vec4 fragment_colour;

uniform vec2 viewport;  // pixels
uniform float width;    // pixels

void main() {
  vec4 a = gl_in[0].gl_Position, b = gl_in[1].gl_Position;
  vec4 ca = line_colour[0], cb = line_colour[1];
  const float near_w = 1e-5;
  // Clip against the near plane z = -w (OpenGL clip space).
  float da = a.z + a.w, db = b.z + b.w;
  if (da < 0.0 && db < 0.0) return;
  if (da < 0.0) { float s = da / (da - db); a = mix(a, b, s); ca = mix(ca, cb, s); }
  if (db < 0.0) { float s = db / (db - da); b = mix(b, a, s); cb = mix(cb, ca, s); }
  a.w = max(a.w, near_w);
  b.w = max(b.w, near_w);
  vec2 sa = a.xy / a.w * viewport, sb = b.xy / b.w * viewport;
  vec2 d = sb - sa;
  if (dot(d, d) < 1e-12) d = vec2(1.0, 0.0);
  vec2 offset = normalize(vec2(-d.y, d.x)) * width / viewport;  // half width in NDC is width/2 px * 2/viewport
  fragment_colour = ca;
  gl_Position = vec4(a.xy + offset * a.w, a.z, a.w); EmitVertex();
  gl_Position = vec4(a.xy - offset * a.w, a.z, a.w); EmitVertex();
  fragment_colour = cb;
  gl_Position = vec4(b.xy + offset * b.w, b.z, b.w); EmitVertex();
  gl_Position = vec4(b.xy - offset * b.w, b.z, b.w); EmitVertex();
  EndPrimitive();
}
