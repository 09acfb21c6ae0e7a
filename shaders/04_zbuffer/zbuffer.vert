#version 330 core
// Module 04: clip-space positions from the framework's vertex stage (the very numbers the CPU
// version rasterizes), passed through; the colour is interpolated perspective-correct.
layout(location = 0) in vec4 position;
layout(location = 1) in vec4 color;

out vec4 v_color;

void main() {
  gl_Position = position;
  v_color = color;
}
