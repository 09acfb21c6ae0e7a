#version 330 core
// Module 12's GL evaluation of the patches draws with the rasterizer off (GL_RASTERIZER_DISCARD):
// no fragment is ever shaded. The framework's ShaderProgram links a vertex and a fragment stage, so
// this is the fragment stage.
layout(location = 0) out vec4 frag_color;

void main() {
  frag_color = vec4(0.0);
}
