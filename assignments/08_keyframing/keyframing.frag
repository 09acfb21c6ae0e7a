#version 330 core
// Module 08 — the GL version's fragment shader (your file); see framework/contracts/keyframing.h.
// The fixed lighting is given (not a task); with POSE_PASS the framework's pose values pass through.
layout(location = 0) out vec4 frag_color;

#if POSE_PASS
flat in vec4 v_value;

void main() {
  frag_color = v_value;
}
#else
in vec3 v_normal;
in vec4 v_color;

const float kAmbient = 0.25;
const vec3 kLightDirection = vec3(0.36, 0.8, 0.48);  // unit, towards the light

void main() {
  float len2 = dot(v_normal, v_normal);
  float diffuse = 0.0;
  if (len2 > 1e-30 && len2 < 3.0e38) diffuse = max(0.0, dot(v_normal / sqrt(len2), kLightDirection));
  frag_color = vec4(clamp(v_color.rgb * (kAmbient + (1.0 - kAmbient) * diffuse), 0.0, 1.0), 1.0);
}
#endif
