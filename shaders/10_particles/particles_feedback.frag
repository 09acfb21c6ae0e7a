#version 330 core
// Module 10's transform feedback pass draws with the rasterizer off (GL_RASTERIZER_DISCARD): no
// fragment is ever shaded. GL 3.3 core still links a program from a vertex and a fragment stage in
// this framework (ShaderProgram), so this is the fragment stage.
layout(location = 0) out vec4 frag_color;

void main() {
  frag_color = vec4(0.0);
}
