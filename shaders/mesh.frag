// A headlight (from the eye) plus a sky/ground ambient: every face visible from the camera is lit,
// whatever the view, which suits a teaching display. Two-sided, for meshes of either winding.
in vec3 world_position;
in vec3 world_normal;
in vec4 surface_colour;

uniform vec3 eye;
out vec4 fragment;

void main() {
  vec3 n = normalize(world_normal);
  vec3 to_eye = normalize(eye - world_position);
  if (dot(n, to_eye) < 0.0) n = -n;
  float ambient = 0.35 + 0.15 * n.z;
  float diffuse = 0.55 * max(dot(n, to_eye), 0.0);
  vec3 half_vector = normalize(to_eye + vec3(0.0, 0.0, 0.3));
  float specular = 0.18 * pow(max(dot(n, half_vector), 0.0), 32.0);
  fragment = vec4(surface_colour.rgb * (ambient + diffuse) + vec3(specular), surface_colour.a);
}
