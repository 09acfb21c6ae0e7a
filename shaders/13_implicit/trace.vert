#version 330 core
// Module 13: one triangle over the viewport (no vertex buffer); the fragment stage traces.
void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
