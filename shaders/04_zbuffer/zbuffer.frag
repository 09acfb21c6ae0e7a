#version 330 core
// Module 04: the interpolated vertex colour; depth is GL's own (the depth test decides what stays).
in vec4 v_color;
out vec4 frag_color;

void main() { frag_color = v_color; }
