#version 330 core
// Module 07 — the framework's depth pass into a shadow map (not a student file): the clip position
// in the light's clip space, for the pipeline viewport of the map, computed on the CPU exactly as
// the CPU version's depth pass computes it.
layout(location = 0) in vec4 a_clip;

void main() {
  gl_Position = a_clip;
}
