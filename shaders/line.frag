in vec4 fragment_colour;
out vec4 fragment;
void main() { fragment = fragment_colour; }
