#version 330 core
// Module 02: flat shading, the colour of each triangle's last corner (GL's provoking vertex).
flat in vec4 v_color;
out vec4 frag_color;

void main() { frag_color = v_color; }
