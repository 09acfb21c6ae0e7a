#version 330 core
// Module 03: clip-space vertices, passed through (the CPU computed them; both versions rasterize the
// very same numbers). INTERPOLATION is `smooth` (perspective-correct) or `noperspective` (linear in
// the window), set by the framework from the `interpolation` parameter.
layout(location = 0) in vec4 position;
layout(location = 1) in vec4 color;
layout(location = 2) in vec2 uv;

INTERPOLATION out vec4 v_color;
INTERPOLATION out vec2 v_uv;

void main() {
  gl_Position = position;
  v_color = color;
  v_uv = uv;
}
