#version 330 core
// Module 13: the probe pass draws nothing (the rasterizer is off).
layout(location = 0) out vec4 frag_color;
void main() {
  frag_color = vec4(0.0);
}
