// Module 05 — the lighting model of the GL version (your file): the framework puts it into both
// shading.vert and shading.frag, after the #version line and the defines (MAX_LIGHTS, BLINN_PHONG),
// so it is written once. Rules as in framework/contracts/shading.h.
const float kMinDistanceSquared = 1e-4;
const float kMaxRadiance = 1e30;

uniform vec3 u_eye;
uniform vec3 u_ka;
uniform vec3 u_ks;
uniform float u_shininess;
uniform bool u_has_ambient;
uniform int u_light_count;
uniform int u_light_type[MAX_LIGHTS];  // 0 ambient, 1 directional, 2 point, 3 spot
uniform vec3 u_light_color[MAX_LIGHTS];
uniform float u_light_intensity[MAX_LIGHTS];
uniform vec3 u_light_position[MAX_LIGHTS];
uniform vec3 u_light_direction[MAX_LIGHTS];  // unit, the way the light travels
uniform float u_light_inner_degrees[MAX_LIGHTS];
uniform float u_light_outer_degrees[MAX_LIGHTS];

// safe_normalize, as contracts/shading.h says (given).
vec3 safe_normalize(vec3 v) {
  float len2 = dot(v, v);
  if (!(len2 > 1e-30) || !(len2 < 3.0e38)) return vec3(0.0);
  return v / sqrt(len2);
}

// 05.6 shade_point_visible, as contracts/shading.h says (pow(0, 0) too); BLINN_PHONG picks the specular.
vec3 shade_point_visible(vec3 position, vec3 normal, vec3 kd, float visibility[MAX_LIGHTS]) {
  // TODO(05.6): per light: light_arriving (05.4) times visibility[i], then ambient or diffuse + specular.
  return kd;
}

// shade_point with every light fully visible (given).
vec3 shade_point(vec3 position, vec3 normal, vec3 kd) {
  float visible[MAX_LIGHTS];
  for (int i = 0; i < MAX_LIGHTS; ++i) visible[i] = 1.0;
  return shade_point_visible(position, normal, kd, visible);
}
