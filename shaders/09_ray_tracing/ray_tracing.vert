#version 330 core
// Module 09 — the framework's vertex shader of the GL version (not a student file): one triangle
// over the viewport, from gl_VertexID alone (glDrawArrays(GL_TRIANGLES, 0, 3), no vertex
// attributes): (-1, -1), (3, -1), (-1, 3) cover the clip square [-1, 1]^2, so every pixel centre
// gets one fragment, and ray_tracing.frag traces the ray through its gl_FragCoord.
// The framework puts its defines and ray_tracing_given.glsl into this stage too (ShaderProgram puts
// a program's preludes into both stages); nothing here uses them.

void main() {
  vec2 corner = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(corner, 0.0, 1.0);
}
