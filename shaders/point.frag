in vec4 point_colour;
uniform float point_size;
uniform float opacity;  // the cloud's: the arm shows through a translucent workspace
out vec4 fragment;
void main() {
  // Round sprites from 3 px up; smaller ones stay square (a disc of 2 px is no rounder).
  if (point_size >= 3.0 && length(gl_PointCoord - vec2(0.5)) > 0.5) discard;
  fragment = vec4(point_colour.rgb, point_colour.a * opacity);
}
