#version 330 core
// Module 01: lines given in window coordinates (pixels, bottom-left origin).
// The framework sets the viewport to a power-of-two size V (>= the framebuffer), so that
// position * (2 / V) - 1 and GL's viewport transform back are exact for 1/256-pixel positions.
layout(location = 0) in vec2 position;
layout(location = 1) in vec4 color;

uniform vec2 u_two_over_viewport;  // 2 / V, per axis

out vec4 v_color;

void main() {
  gl_Position = vec4(position * u_two_over_viewport - 1.0, 0.0, 1.0);
  v_color = color;
}
