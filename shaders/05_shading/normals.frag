#version 330 core
// The interpolated world normal, made unit, as a colour: n / 2 + 1/2 (x red, y green, z blue).
in vec3 v_normal;
out vec4 frag_color;

void main() {
  float len = length(v_normal);
  vec3 n = len > 0.0 ? v_normal / len : vec3(0.0);
  frag_color = vec4(n * 0.5 + 0.5, 1.0);
}
