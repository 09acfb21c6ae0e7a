#version 330 core
// Module 13's GL version (not a student file): the camera ray through each pixel centre (module
// 09's camera_ray rule, cut to the scene's bounds), marched by the student's sphere_trace (13.5),
// shaded by module 05's lighting.glsl (its given shade_point_visible) with the student's
// scene_gradient for the normal and soft_shadow for each light's visibility. STEPS_VIEW 1 shows the evaluations counted instead.
uniform vec3 u_camera_eye;
uniform vec3 u_forward;
uniform vec3 u_right;
uniform vec3 u_up;
uniform bool u_orthographic;
uniform float u_tan_half_fov_y;
uniform float u_half_height;
uniform float u_near;
uniform float u_far;
uniform vec2 u_window_size;
uniform vec3 u_lo;
uniform vec3 u_hi;
uniform vec3 u_kd;
uniform vec3 u_background;
uniform bool u_shadows;
uniform float u_gradient_h;
uniform float u_reach;  // a directional light's shadow ray length: the bounds' diagonal
layout(location = 0) out vec4 frag_color;

vec3 steps_colour(float t);

/// The t range of the ray inside the bounds box (t_in > t_out: it misses the box).
vec2 box_range(vec3 origin, vec3 direction) {
  vec3 inverse = 1.0 / direction;
  vec3 a = (u_lo - origin) * inverse, b = (u_hi - origin) * inverse;
  vec3 near_t = min(a, b), far_t = max(a, b);
  return vec2(max(near_t.x, max(near_t.y, near_t.z)), min(far_t.x, min(far_t.y, far_t.z)));
}

void main() {
  vec2 window = gl_FragCoord.xy;
  float s = 2.0 * window.x / u_window_size.x - 1.0;
  float r = 2.0 * window.y / u_window_size.y - 1.0;
  float aspect = u_window_size.x / u_window_size.y;
  vec3 origin = u_camera_eye;
  vec3 direction = u_forward;
  float along = 1.0;
  if (u_orthographic) {
    origin = u_camera_eye + s * aspect * u_half_height * u_right + r * u_half_height * u_up;
    direction = u_forward;
  } else {
    origin = u_camera_eye;
    direction = normalize(u_forward + s * aspect * u_tan_half_fov_y * u_right + r * u_tan_half_fov_y * u_up);
    along = dot(direction, u_forward);
  }
  float t_min = u_near / along;
  float t_max = u_far / along;
  vec2 range = box_range(origin, direction);
  t_max = range.x > range.y ? -1.0 : min(t_max, range.y);
  g_evaluations = 0;
  vec4 march = t_max < t_min ? vec4(t_min, 0.0, float(STATUS_MISS), 0.0) : sphere_trace(origin, direction, t_min, t_max);
#if STEPS_VIEW
  if (int(march.z) == STATUS_STEP_LIMIT) frag_color = vec4(1.0, 0.0, 1.0, 1.0);
  else if (g_evaluations == 0) frag_color = vec4(0.0, 0.0, 0.0, 1.0);
  else frag_color = vec4(steps_colour(float(g_evaluations) / float(max(u_max_steps, 1))), 1.0);
#else
  if (int(march.z) != STATUS_HIT) {
    frag_color = vec4(u_background, 1.0);
    return;
  }
  vec3 p = origin + march.x * direction;
  vec3 n = scene_gradient(p, u_gradient_h);
  float visible[MAX_LIGHTS];
  for (int i = 0; i < MAX_LIGHTS; ++i) visible[i] = 1.0;
  if (u_shadows)
    for (int i = 0; i < u_light_count; ++i) {
      if (u_light_type[i] == 0) continue;
      // The shadow ray from the light's own uniforms (directional: against its direction; point and
      // spot: towards its position), as the CPU version computes it.
      bool directional = u_light_type[i] == 1;
      vec3 towards = directional ? -u_light_direction[i] : u_light_position[i] - p;
      float reach = directional ? u_reach : length(towards);
      if (!(reach > 0.0)) continue;
      visible[i] = soft_shadow(p, normalize(towards), reach);
    }
  frag_color = vec4(shade_point_visible(p, n, u_kd, visible), 1.0);
#endif
}

/// The buffer views' colour ramp (module_api/buffers.cpp kRamp, ramp_colour).
vec3 steps_colour(float t) {
  vec3 stops[5] = vec3[5](vec3(0.267, 0.005, 0.329), vec3(0.230, 0.322, 0.546), vec3(0.128, 0.567, 0.551),
                          vec3(0.369, 0.789, 0.383), vec3(0.993, 0.906, 0.144));
  float x = clamp(t, 0.0, 1.0) * 4.0;
  int k = min(int(x), 3);
  return mix(stops[k], stops[k + 1], x - float(k));
}
