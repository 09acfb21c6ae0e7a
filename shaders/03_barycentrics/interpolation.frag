#version 330 core
// Module 03: the interpolated vertex colour, with the qualifier the vertex shader used.
INTERPOLATION in vec4 v_color;
out vec4 frag_color;

void main() { frag_color = v_color; }
