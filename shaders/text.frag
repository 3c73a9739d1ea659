#version 330 core
in vec4 text_colour;
out vec4 fragment;
void main() { fragment = text_colour; }
