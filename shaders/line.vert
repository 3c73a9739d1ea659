// Lines of a width in pixels, one screen-aligned quad per segment (core profiles need not draw wide
// lines): each instance is a segment, each of its four vertices (gl_VertexID 0 to 3) a corner, at
// end a or b, on one side or the other. A segment that crosses the near plane is cut there first,
// so lines behind the eye vanish. Instancing, not a geometry shader: WebGL2 has none.
layout(location = 0) in vec3 end_a;
layout(location = 1) in vec4 colour_a;
layout(location = 2) in vec3 end_b;
layout(location = 3) in vec4 colour_b;
layout(location = 4) in float width;  // pixels

uniform mat4 view;
uniform mat4 projection;
uniform vec2 viewport;  // pixels

out vec4 fragment_colour;

void main() {
  vec4 a = projection * view * vec4(end_a, 1.0), b = projection * view * vec4(end_b, 1.0);
  vec4 ca = colour_a, cb = colour_b;
  // Clip against the near plane z = -w (OpenGL clip space).
  float da = a.z + a.w, db = b.z + b.w;
  if (da < 0.0 && db < 0.0) {  // wholly behind the eye: a corner outside the clip volume, so nothing is drawn
    fragment_colour = ca;
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    return;
  }
  if (da < 0.0) { float s = da / (da - db); a = mix(a, b, s); ca = mix(ca, cb, s); }
  if (db < 0.0) { float s = db / (db - da); b = mix(b, a, s); cb = mix(cb, ca, s); }
  const float near_w = 1e-5;
  a.w = max(a.w, near_w);
  b.w = max(b.w, near_w);
  vec2 sa = a.xy / a.w * viewport, sb = b.xy / b.w * viewport;
  vec2 d = sb - sa;
  if (dot(d, d) < 1e-12) d = vec2(1.0, 0.0);
  vec2 offset = normalize(vec2(-d.y, d.x)) * width / viewport;  // half width in NDC is width/2 px * 2/viewport
  bool at_b = gl_VertexID >= 2;
  float side = gl_VertexID % 2 == 0 ? 1.0 : -1.0;
  vec4 p = at_b ? b : a;
  fragment_colour = at_b ? cb : ca;
  gl_Position = vec4(p.xy + side * offset * p.w, p.z, p.w);
}
