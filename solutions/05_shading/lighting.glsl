// Module 05 — the lighting model of the GL version (student file): the framework puts it into both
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

// v / |v|, or zero for a zero-length, NaN or infinite v.
vec3 safe_normalize(vec3 v) {
  float len2 = dot(v, v);
  if (!(len2 > 1e-30) || !(len2 < 3.0e38)) return vec3(0.0);
  return v / sqrt(len2);
}

// x^s with x^0 = 1, also for x = 0 (pow(0, 0) is undefined in GLSL).
float specular_power(float x, float shininess) {
  return shininess == 0.0 ? 1.0 : pow(x, shininess);
}

// 05.1 Lambertian diffuse.
vec3 diffuse(vec3 kd, vec3 n, vec3 l, vec3 radiance) {
  float n_dot_l = dot(n, l);
  if (!(n_dot_l > 0.0)) return vec3(0.0);
  return kd * n_dot_l * radiance;
}

// 05.2 Phong specular.
vec3 phong_specular(vec3 ks, float shininess, vec3 n, vec3 l, vec3 v, vec3 radiance) {
  float n_dot_l = dot(n, l);
  if (!(n_dot_l > 0.0)) return vec3(0.0);
  vec3 r = 2.0 * n_dot_l * n - l;
  return ks * specular_power(max(0.0, dot(r, v)), shininess) * radiance;
}

// 05.3 Blinn-Phong specular.
vec3 blinn_phong_specular(vec3 ks, float shininess, vec3 n, vec3 l, vec3 v, vec3 radiance) {
  if (!(dot(n, l) > 0.0)) return vec3(0.0);
  vec3 h = safe_normalize(l + v);
  return ks * specular_power(max(0.0, dot(n, h)), shininess) * radiance;
}

// 05.4 The light arriving at `point` from light i: the direction towards it and its radiance.
void light_arriving(int i, vec3 point, out vec3 to_light, out vec3 radiance) {
  vec3 emitted = u_light_color[i] * u_light_intensity[i];
  int type = u_light_type[i];
  to_light = vec3(0.0);
  radiance = emitted;
  if (type == 1) {
    to_light = -u_light_direction[i];
  } else if (type >= 2) {
    vec3 d = u_light_position[i] - point;
    float d2 = dot(d, d);
    to_light = safe_normalize(d);
    radiance = emitted / max(d2, kMinDistanceSquared);
    if (type == 3) {
      float c = dot(-to_light, u_light_direction[i]);
      float c_in = cos(radians(u_light_inner_degrees[i]));
      float c_out = cos(radians(u_light_outer_degrees[i]));
      float factor;
      if (c_in <= c_out) {
        factor = c >= c_out ? 1.0 : 0.0;
      } else {
        float t = clamp((c - c_out) / (c_in - c_out), 0.0, 1.0);
        factor = t * t * (3.0 - 2.0 * t);
      }
      if (to_light == vec3(0.0)) factor = 0.0;
      radiance *= factor;
    }
  }
  radiance = vec3(radiance.r > 0.0 ? min(radiance.r, kMaxRadiance) : 0.0,
                  radiance.g > 0.0 ? min(radiance.g, kMaxRadiance) : 0.0,
                  radiance.b > 0.0 ? min(radiance.b, kMaxRadiance) : 0.0);
}

float output_channel(float c) {
  return c > 0.0 ? (c < 1.0 ? c : 1.0) : 0.0;
}

// 05.3 The colour of a surface point: ambient + diffuse + specular over all lights, clamped to [0, 1].
vec3 shade_point_visible(vec3 position, vec3 normal, vec3 kd, float visibility[MAX_LIGHTS]) {
  vec3 ka = u_has_ambient ? u_ka : kd;
  vec3 n = safe_normalize(normal);
  vec3 v = safe_normalize(u_eye - position);
  vec3 color = vec3(0.0);
  for (int i = 0; i < u_light_count; ++i) {
    vec3 l, radiance;
    light_arriving(i, position, l, radiance);
    radiance *= visibility[i];
    if (u_light_type[i] == 0) {
      color += ka * radiance;
      continue;
    }
    color += diffuse(kd, n, l, radiance);
#if BLINN_PHONG
    color += blinn_phong_specular(u_ks, u_shininess, n, l, v, radiance);
#else
    color += phong_specular(u_ks, u_shininess, n, l, v, radiance);
#endif
  }
  return vec3(output_channel(color.r), output_channel(color.g), output_channel(color.b));
}

// shade_point with every light fully visible (given).
vec3 shade_point(vec3 position, vec3 normal, vec3 kd) {
  float visible[MAX_LIGHTS];
  for (int i = 0; i < MAX_LIGHTS; ++i) visible[i] = 1.0;
  return shade_point_visible(position, normal, kd, visible);
}
