// Labels and captions: quads in pixel coordinates (origin top-left), made by stb_easy_font.
#version 330 core
layout(location = 0) in vec2 pixel;
layout(location = 1) in vec4 vertex_colour;

uniform vec2 viewport;

out vec4 text_colour;

void main() {
  text_colour = vertex_colour;
  gl_Position = vec4(pixel.x / viewport.x * 2.0 - 1.0, 1.0 - pixel.y / viewport.y * 2.0, 0.0, 1.0);
}
