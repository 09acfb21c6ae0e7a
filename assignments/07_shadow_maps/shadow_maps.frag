#version 330 core
// Module 07 — the GL version's fragment shader (student file); see framework/contracts/shadow_maps.h.
// The lighting is your module 05's lighting.glsl (Blinn-Phong); the shadow part is yours (07.6):
// for each light with a shadow map, the light-space transform, the bias (or normal offset), the
// border rule and PCF, read with texelFetch (a manual compare), as the CPU version does.

layout(location = 0) out vec4 frag_color;

// The lighting model is your module 05's lighting.glsl, which the framework puts before this file
// (with BLINN_PHONG 1): its uniforms, safe_normalize and shade_point_visible.

// ---- The shadow maps (07.6). Uniforms and defines as in framework/contracts/shadow_maps.h.
const float kMaxSlopeScale = 10.0;

uniform int u_light_shadow[MAX_LIGHTS];  // the light's shadow map, -1 for none
#if SHADOW_MAPS > 0
uniform sampler2D u_shadow_map[SHADOW_MAPS];
uniform mat4 u_shadow_matrix[SHADOW_MAPS];
uniform float u_shadow_texel_world[SHADOW_MAPS];
uniform float u_shadow_near[SHADOW_MAPS];
#endif
uniform int u_shadow_size;
uniform float u_bias_amount;
uniform float u_normal_offset_texels;

in vec3 v_position;
in vec3 v_normal;
in vec3 v_kd;

// Put helper functions here (shadow_texel, stored_depth, shadow_bias, shadow_visibility, ...).

void main() {
  float visibility[MAX_LIGHTS];
  for (int i = 0; i < MAX_LIGHTS; ++i) visibility[i] = 1.0;
  float first = 1.0;  // the first shadow map's light (VIEW 1)
  // TODO(07.6): visibility[i] of each mapped light as shadow_visibility does; `first`: map 0's light.
#if VIEW == 1
  frag_color = vec4(vec3(first), 1.0);
#else
  frag_color = vec4(shade_point_visible(v_position, v_normal, v_kd, visibility), 1.0);
#endif
}
