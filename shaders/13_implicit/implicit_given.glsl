// Module 13's prelude to the student's implicit.glsl (13.5), put after the #version line and the
// defines (MAX_PRIMITIVES, MAX_PROGRAM, STACK_SIZE, MAX_LIGHTS), before module 05's lighting.glsl
// and the student's file, in both stages: the scene's tree as uniforms, the codes, the given
// helpers and scene_distance(), which counts every evaluation (the framework's count of the
// march's steps).

#define SHAPE_SPHERE 0
#define SHAPE_BOX 1
#define SHAPE_TORUS 2
#define SHAPE_PLANE 3
#define SHAPE_CAPSULE 4
#define OP_PRIMITIVE 0
#define OP_UNION 1
#define OP_INTERSECTION 2
#define OP_DIFFERENCE 3
#define OP_SMOOTH_UNION 4
#define STATUS_HIT 0
#define STATUS_MISS 1
#define STATUS_INSIDE 2
#define STATUS_STEP_LIMIT 3

uniform int u_primitive_count;
uniform int u_shape[MAX_PRIMITIVES];
uniform vec3 u_center[MAX_PRIMITIVES];
uniform vec3 u_size[MAX_PRIMITIVES];  // box half_size, plane normal, capsule end_a
uniform vec3 u_end[MAX_PRIMITIVES];   // capsule end_b
uniform float u_radius[MAX_PRIMITIVES];
uniform float u_minor[MAX_PRIMITIVES];
uniform float u_twist[MAX_PRIMITIVES];
uniform float u_displace[MAX_PRIMITIVES];
uniform float u_frequency[MAX_PRIMITIVES];
uniform int u_program_length;
uniform int u_program[MAX_PROGRAM];
uniform float u_smoothness[MAX_PROGRAM];
uniform float u_tolerance;
uniform float u_safety;
uniform int u_max_steps;
uniform float u_shadow_k;
uniform float u_shadow_t_min;
uniform int u_shadow_steps;

/// p turned about the y axis by rate * p.y (contracts/implicit.h twisted).
vec3 twisted(vec3 p, float rate) {
  float angle = rate * p.y;
  float c = cos(angle), s = sin(angle);
  return vec3(c * p.x - s * p.z, p.y, s * p.x + c * p.z);
}

/// amplitude sin(f x) sin(f y) sin(f z) (contracts/implicit.h displacement).
float displacement(vec3 p, float amplitude, float frequency) {
  return amplitude * sin(frequency * p.x) * sin(frequency * p.y) * sin(frequency * p.z);
}

/// The evaluations of scene_distance since the framework last set it to 0.
int g_evaluations = 0;

float tree_distance(vec3 p);  // the student's (implicit.glsl)

/// The scene's value at p: the student's tree_distance, counted.
float scene_distance(vec3 p) {
  ++g_evaluations;
  return tree_distance(p);
}
