// Lines of a width in pixels: the vertex stage only transforms; line.geom makes the quads.
#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 vertex_colour;

uniform mat4 view;
uniform mat4 projection;

out vec4 line_colour;

void main() {
  line_colour = vertex_colour;
  gl_Position = projection * view * vec4(position, 1.0);
}
