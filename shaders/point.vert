// The workspace cloud: one round sprite of `point_size` pixels per sample.
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 vertex_colour;

uniform mat4 view;
uniform mat4 projection;
uniform float point_size;

out vec4 point_colour;

void main() {
  point_colour = vertex_colour;
  gl_Position = projection * view * vec4(position, 1.0);
  gl_PointSize = point_size;
}
