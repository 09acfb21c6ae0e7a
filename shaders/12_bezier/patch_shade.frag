#version 330 core
// Module 12 — the framework's shading of the GL version's patches (not a student file): module 05's
// lighting model (the student's lighting.glsl, the prelude after patch_given.glsl) at each
// fragment, with the position and normal the student's bezier_patch.vert (12.5) output.
in vec3 tf_position;
in vec3 tf_normal;
in vec2 tf_uv;
uniform vec3 u_kd;
layout(location = 0) out vec4 frag_color;

void main() {
  frag_color = vec4(shade_point(tf_position, tf_normal, u_kd), 1.0);
}
