#version 330 core
// Module 01: lines given in window coordinates (pixels, bottom-left origin).
// The framework picks a power-of-two viewport reaching past the framebuffer
// (framework/modules/01_dda_lines/viewport.h), so that window -> NDC -> window is exact for
// positions on the 1/256-pixel grid and GL never cuts a line the CPU does not.
layout(location = 0) in vec2 position;
layout(location = 1) in vec4 color;

uniform vec2 u_window_to_ndc_scale;   // 2 / viewport size
uniform vec2 u_window_to_ndc_offset;  // -2 * viewport origin / viewport size - 1

out vec4 v_color;

void main() {
  gl_Position = vec4(position * u_window_to_ndc_scale + u_window_to_ndc_offset, 0.0, 1.0);
  v_color = color;
}
