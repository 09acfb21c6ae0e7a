#version 330 core
// Module 12 — the colour of a 2D scene's segment or point square.
in vec3 v_color;
layout(location = 0) out vec4 frag_color;

void main() {
  frag_color = vec4(v_color, 1.0);
}
