// Module 10 — the framework's prelude of the GL version (not a student file): the framework puts it
// after the #version line and the defines (MAX_COLLIDERS, COINCIDENT) and before your
// particles.vert. Layout, uniforms and rules as in framework/contracts/particles.h ("The GL
// version", 10.6). It holds no main and no inputs or outputs: your particles.vert declares them.
//
// One step of an integrator is `stages` draws of one point a particle (GL_RASTERIZER_DISCARD, the
// outputs captured by transform feedback); gl_VertexID is the particle's index.
//
// What it gives you:
//   the uniforms below; the integrator ids EXPLICIT_EULER, SYMPLECTIC_EULER, VELOCITY_VERLET, RK4
//   and the collider shapes PLANE, SPHERE; probe_x(i) and probe_v(i), particle i's probe state (what
//   the previous stage wrote into tf_x / tf_v; at stage 0 the start state); the spring topology
//   spring_first(i), spring_count(i) and spring_entry(k).
// Its other names are taken too (u_probe, u_adjacency, u_springs).

// ---- The integrators (u_integrator) and their stages (u_stage: 0 .. stages - 1).
const int EXPLICIT_EULER = 0;    // 1 stage
const int SYMPLECTIC_EULER = 1;  // 1 stage
const int VELOCITY_VERLET = 2;   // 2 stages
const int RK4 = 3;               // 4 stages

// ---- The collider shapes (u_collider_shape).
const int PLANE = 0;
const int SPHERE = 1;

// ---- The step and the system.
uniform int u_integrator;  // EXPLICIT_EULER, SYMPLECTIC_EULER, VELOCITY_VERLET or RK4
uniform int u_stage;       // this draw's stage, 0 .. stages - 1
uniform float u_h;         // the step h (s)
uniform vec3 u_gravity;    // g (m/s^2): force m g on each particle
uniform float u_drag;      // linear drag b (N s/m): force -b v on each particle
uniform int u_particles;   // the particle count

// ---- The colliders (contracts/particles.h's Collider), in order: 0 .. u_collider_count - 1.
uniform int u_collider_count;
uniform int u_collider_shape[MAX_COLLIDERS];     // PLANE or SPHERE
uniform vec3 u_collider_point[MAX_COLLIDERS];    // the plane's point, the sphere's centre
uniform vec3 u_collider_normal[MAX_COLLIDERS];   // the plane's unit normal, towards where particles may be
uniform float u_collider_radius[MAX_COLLIDERS];  // the sphere's
uniform float u_collider_restitution[MAX_COLLIDERS];  // e in [0, 1]
uniform float u_collider_friction[MAX_COLLIDERS];     // mu >= 0

// ---- Buffer textures (RGBA32F texels).
// Four texels a particle, what the previous stage captured (at stage 0 the start state):
//   4 i: probe x (w: 1 / mass, 0 when pinned), 4 i + 1: probe v, 4 i + 2: sum x, 4 i + 3: sum v.
uniform samplerBuffer u_probe;
// Texel i: (first, count, 0, 0), particle i's springs in u_springs (as floats, exact below 2^24).
uniform samplerBuffer u_adjacency;
// Texel k: (other particle, rest length L, stiffness k, damping c); each spring is listed at both ends.
uniform samplerBuffer u_springs;

// Particle i's probe position.
vec3 probe_x(int i) {
  return texelFetch(u_probe, 4 * i).xyz;
}
// Particle i's probe velocity.
vec3 probe_v(int i) {
  return texelFetch(u_probe, 4 * i + 1).xyz;
}

// The index in u_springs of particle i's first spring.
int spring_first(int i) {
  return int(texelFetch(u_adjacency, i).x);
}
// How many springs particle i has (its entries are spring_first(i) .. spring_first(i) + count - 1).
int spring_count(int i) {
  return int(texelFetch(u_adjacency, i).y);
}
// Entry k: (other particle as a float, rest length, stiffness, damping); int(e.x) is the index.
vec4 spring_entry(int k) {
  return texelFetch(u_springs, k);
}
