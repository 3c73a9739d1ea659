// Labels, leader lines and the caption: quads in pixel coordinates (origin top-left) with atlas
// texture coordinates; a negative u marks a solid quad.
layout(location = 0) in vec4 pixel_uv;
layout(location = 1) in vec4 vertex_colour;

uniform vec2 viewport;

out vec4 text_colour;
out vec2 uv;

void main() {
  text_colour = vertex_colour;
  uv = pixel_uv.zw;
  gl_Position = vec4(pixel_uv.x / viewport.x * 2.0 - 1.0, 1.0 - pixel_uv.y / viewport.y * 2.0, 0.0, 1.0);
}
