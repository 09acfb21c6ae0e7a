#version 330 core
// Module 13: the checks' read-back of the student's implicit.glsl (13.5), one point a probe, by
// transform feedback: the tree's value at a_origin, the march along the probe's ray with the
// evaluations counted, the gradient at a_origin and the soft shadow from a_origin along
// a_direction.
layout(location = 0) in vec3 a_origin;
layout(location = 1) in vec3 a_direction;
layout(location = 2) in vec2 a_range;  // t_min, t_max
uniform float u_gradient_h;
out vec4 tf_march;     // t, the steps it reported, status, the evaluations counted
out vec4 tf_values;    // tree_distance(a_origin), soft_shadow(a_origin, a_direction, a_range.y), 0, 0
out vec3 tf_gradient;  // scene_gradient(a_origin, u_gradient_h)

void main() {
  tf_values = vec4(tree_distance(a_origin), soft_shadow(a_origin, a_direction, a_range.y), 0.0, 0.0);
  tf_gradient = scene_gradient(a_origin, u_gradient_h);
  g_evaluations = 0;
  vec4 march = sphere_trace(a_origin, a_direction, a_range.x, a_range.y);
  tf_march = vec4(march.x, march.y, march.z, float(g_evaluations));
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
