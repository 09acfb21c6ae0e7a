#version 330 core
// Module 10 — the GL version's vertex shader (student file); see framework/contracts/particles.h
// ("The GL version", 10.6). The framework's prelude particles_given.glsl comes before this file,
// after the #version line and the defines (MAX_COLLIDERS, COINCIDENT): the uniforms, probe_x(i),
// probe_v(i), spring_first(i), spring_count(i), spring_entry(k) and the ids EXPLICIT_EULER,
// SYMPLECTIC_EULER, VELOCITY_VERLET, RK4, PLANE, SPHERE.
// One point a particle (gl_VertexID), drawn once a stage with GL_RASTERIZER_DISCARD; its outputs are
// captured by transform feedback and become the next stage's probe (tf_x, tf_v) and a_sum_x /
// a_sum_v. The same forces (10.1), integrators (10.2) and collision response (10.4) as your C++, in
// float.

in vec4 a_start_x;  // xyz: the position at the start of the step, w: 1 / mass (0: pinned)
in vec4 a_start_v;  // xyz: the velocity at the start of the step
in vec4 a_sum_x;    // what the previous stage wrote into tf_sum_x (undefined at stage 0)
in vec4 a_sum_v;    // what the previous stage wrote into tf_sum_v (undefined at stage 0)

out vec4 tf_x;      // the next probe position (after the last stage: the end of the step), w = 1 / mass
out vec4 tf_v;      // the next probe velocity (after the last stage: the end of the step), w = 0
out vec4 tf_sum_x;  // free for RK4's weighted sum of the k's, positions
out vec4 tf_sum_v;  // free for RK4's weighted sum of the k's, velocities

// Put your helper functions here (the spring force, the acceleration, the collision response, ...).
// Every loop must end (bound it), and GLSL has no recursion.

void main() {
  int i = gl_VertexID;
  // TODO(10.6): forces (10.1): particle i's acceleration at its probe state (probe_x(i), probe_v(i)):
  //   u_gravity - w u_drag v + w (the sum of spring_force over its springs spring_first(i) ..
  //   + spring_count(i) - 1, each neighbour spring_entry(k).x at its probe state), with w = a_start_x.w,
  //   and zero for a pinned particle (w == 0); a spring with l <= COINCIDENT exerts no force.
  // TODO(10.6): explicit Euler (u_integrator EXPLICIT_EULER, 1 stage): x' = x + h v, v' = v + h a(x, v)
  //   from the start state (the probe at stage 0), as explicit_euler_step (10.2).
  // TODO(10.6): symplectic Euler (SYMPLECTIC_EULER, 1 stage): v' = v + h a(x, v), then x' = x + h v',
  //   as symplectic_euler_step (10.2).
  // TODO(10.6): velocity Verlet (VELOCITY_VERLET, 2 stages): stage 0 writes x' and v_half into tf_x /
  //   tf_v, stage 1 (whose probe is (x', v_half)) writes x' and v_half + h/2 a(x', v_half), as
  //   velocity_verlet_step (10.2).
  // TODO(10.6): RK4 (RK4, 4 stages): stage s evaluates k = (probe v, a(probe)), adds it with weight
  //   1, 2, 2, 1 to the sum in tf_sum_x / tf_sum_v (fresh at stage 0: a_sum is undefined there) and
  //   writes the next probe start + h/2 k, start + h/2 k, start + h k; stage 3 writes
  //   start + h/6 (the sum), as rk4_step (10.2).
  // TODO(10.6): collisions (10.4): after the last stage of each integrator, for a free particle, the
  //   path from a_start_x.xyz to the new position against each collider in order (u_collider_*),
  //   as resolve_collisions: the contact point (the nearest surface point when the path starts
  //   inside), restitution and Coulomb friction.
  // TODO(10.6): pinned particles (a_start_x.w == 0) keep their start state; keep tf_x.w = a_start_x.w
  //   and tf_v.w = 0.
  tf_x = a_start_x;  // for now: nothing moves
  tf_v = vec4(a_start_v.xyz, 0.0);
  tf_sum_x = vec4(0.0);
  tf_sum_v = vec4(0.0);
}
