// Lit meshes: arm bodies, markers, obstacles, the ellipsoid and the workspace surface.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 vertex_colour;  // (1, 1, 1, 1) when the mesh has no colours

uniform mat4 world_T_mesh;
uniform mat3 normal_matrix;  // inverse transpose of world_T_mesh's 3 x 3 part
uniform mat4 view;
uniform mat4 projection;
uniform vec4 colour;

out vec3 world_position;
out vec3 world_normal;
out vec4 surface_colour;

void main() {
  vec4 world = world_T_mesh * vec4(position, 1.0);
  world_position = world.xyz;
  world_normal = normal_matrix * normal;
  surface_colour = colour * vertex_colour;
  gl_Position = projection * view * world;
}
