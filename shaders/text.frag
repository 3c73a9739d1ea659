in vec4 text_colour;
in vec2 uv;
uniform sampler2D atlas;  // glyph coverage in the red channel
out vec4 fragment;
void main() {
  float coverage = uv.x < 0.0 ? 1.0 : texture(atlas, uv).r;
  fragment = vec4(text_colour.rgb, text_colour.a * coverage);
}
