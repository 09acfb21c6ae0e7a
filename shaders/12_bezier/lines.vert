#version 330 core
// Module 12 — a 2D scene's segments and point squares, in window coordinates (pixels, origin
// bottom-left), to clip space.
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec3 a_color;
uniform vec2 u_size;  // the framebuffer's width and height
out vec3 v_color;

void main() {
  gl_Position = vec4(2.0 * a_position / u_size - 1.0, 0.0, 1.0);
  v_color = a_color;
}
