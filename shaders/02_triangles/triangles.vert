#version 330 core
// Module 02: triangles given in clip space for the pipeline viewport (framework/geometry/pipeline.h),
// z = 0 and w = 1, so GL's viewport transform gives exactly the CPU's window coordinates.
layout(location = 0) in vec2 position;
layout(location = 1) in vec4 color;

flat out vec4 v_color;

void main() {
  gl_Position = vec4(position, 0.0, 1.0);
  v_color = color;
}
