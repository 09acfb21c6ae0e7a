#pragma once
// Module 10 — Particles and springs. The student's contract: the functions declared here are the
// ones you write, in assignments/10_particles/ (C++ for the CPU version), together with the GL
// version's vertex shader particles.vert in the same folder. Do not change this file.
//
// The lecture's model: particles i with mass m_i, position x_i and velocity v_i, moved by
//   x' = v,  v' = a(x, v) = f(x, v) / m
// where f sums gravity, linear drag and damped springs. A time integrator advances the whole state
// (every x and v) by a step h; how it does so decides whether a stiff spring (a large k / m, so a
// large angular frequency omega = sqrt(k / m)) stays bounded at a step a renderer would use:
//   explicit Euler grows at every h; symplectic Euler and velocity Verlet are stable for omega h < 2;
//   RK4 for omega h < 2.83; backward Euler at every h (and damps what it should not).
//
// Conventions (the CPU and the GL version follow the same ones):
//  - Units are SI (m, s, kg, N). The CPU version works in double precision, the GL version in float.
//  - A pinned particle never moves: the framework gives it zero velocity, its acceleration is zero
//    (system_acceleration below), and backward Euler keeps its velocity change zero (10.3).
//  - Particle indices are positions in System::mass; a spring joins particles a and b (a != b).
//
// The GL version (10.6, your particles.vert, #version 330 core): one point per particle, drawn with
// GL_RASTERIZER_DISCARD, its outputs captured by transform feedback (interleaved, four vec4 a
// particle). One step of an integrator is `stages` draws (explicit and symplectic Euler 1, velocity
// Verlet 2, RK4 4); each stage reads
//   in vec4 a_start_x (xyz: the position at the start of the step, w: 1 / mass, 0 when pinned),
//   in vec4 a_start_v (xyz: the velocity at the start of the step),
//   in vec4 a_sum_x, a_sum_v (what the previous stage wrote into tf_sum_x / tf_sum_v; undefined at
//     stage 0),
// and every particle's "probe" state, the one the previous stage wrote into tf_x / tf_v (at stage 0
// the start state), through the prelude's probe_x(i) and probe_v(i); it writes
//   out vec4 tf_x, tf_v (the next probe: after the last stage, the particle's state at the end of
//     the step; keep w = the input's w), tf_sum_x, tf_sum_v (free for RK4's weighted sum).
// The framework's prelude particles_given.glsl (shaders/10_particles/) comes after the #version line
// and the defines, before your file: it declares the uniforms below, probe_x(i), probe_v(i), and the
// spring topology from a buffer texture: spring_first(i) and spring_count(i) (particle i's springs,
// each listed at both of its ends) and spring_entry(k) = (other particle, rest length, stiffness,
// damping).
//   uniforms: int u_integrator (0 explicit Euler, 1 symplectic Euler, 2 velocity Verlet, 3 RK4),
//     int u_stage (0 .. stages - 1), float u_h, vec3 u_gravity, float u_drag, int u_particles;
//     int u_collider_count; int u_collider_shape[MAX_COLLIDERS] (0 plane, 1 sphere);
//     vec3 u_collider_point[] (the plane's point, the sphere's centre), u_collider_normal[] (unit);
//     float u_collider_radius[], u_collider_restitution[], u_collider_friction[].
//   defines: MAX_COLLIDERS 4, COINCIDENT (kCoincident).
//   you write: main(), with the same forces (10.1) and, after the last stage, the same collision
//     response (10.4) as your C++; gl_VertexID is the particle's index.

#include <functional>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace gfxlab::particles {

using Vec3 = glm::dvec3;

/// Two spring ends closer than this (m) give the spring no direction: it exerts no force (10.1).
inline constexpr double kCoincident = 1e-9;

/// A damped spring between particles a and b.
struct Spring {
  int a = 0, b = 1;
  double rest_length = 1.0;  ///< L >= 0 (m); 0 is a zero-length spring
  double stiffness = 100.0;  ///< k (N/m)
  double damping = 0.0;      ///< c (N s/m), along the spring
};

/// What does not change while a system moves.
struct System {
  std::vector<double> mass;  ///< m_i > 0 (kg), one per particle
  std::vector<char> pinned;  ///< 1: particle i never moves
  std::vector<Spring> springs;
  Vec3 gravity{0.0, -9.81, 0.0};  ///< g (m/s^2): force m_i g on each particle
  double drag = 0.0;              ///< linear drag b (N s/m): force -b v_i on each particle
};

/// Every particle's position and velocity.
struct State {
  std::vector<Vec3> x;
  std::vector<Vec3> v;
};

// ---- 10.1 Forces

/// 10.1 — The force of `spring` on its end a at xa (velocity va), its other end b at xb (vb); b
/// feels the opposite. With d = xb - xa, l = |d| and the unit direction u = d / l (Hooke's law plus
/// damping along the spring):
///   f_a = (k (l - L) + c dot(vb - va, u)) u.
/// When l <= kCoincident the direction is undefined and the force is zero (elastic and damping
/// alike: the rule for coincident ends, also for a zero-length spring). Never NaN for ends up to
/// 1e150 m apart (the simulations stop far sooner: pipeline.h's state bounds).
Vec3 spring_force(const Spring& spring, Vec3 xa, Vec3 xb, Vec3 va, Vec3 vb);

/// 10.1 — Every particle's total force in `forces` (resized to the particle count): m_i g - b v_i
/// plus each spring's spring_force on its two ends. Pinned particles get their forces too (their
/// accelerations are zeroed by system_acceleration).
void accumulate_forces(const System& system, const State& state, std::vector<Vec3>& forces);

/// The right-hand side of v' = a(x, v): fills `a` (resized) with every particle's acceleration in
/// `state`. The integrators (10.2) see the system only through this.
using Acceleration = std::function<void(const State& state, std::vector<Vec3>& a)>;

/// The framework's (not for your code to call): the system's accelerations through your
/// accumulate_forces, f_i / m_i, zero for a pinned particle; the integrators get this. `system` must
/// outlive the result.
Acceleration system_acceleration(const System& system);

// ---- 10.2 Explicit integrators: one step of h (> 0) over the whole state, in place.

/// 10.2 — Explicit (forward) Euler: x' = x + h v, v' = v + h a(x, v) (both from the old state).
void explicit_euler_step(const Acceleration& acceleration, State& state, double h);

/// 10.2 — Symplectic (semi-implicit) Euler: v' = v + h a(x, v), then x' = x + h v' (the new velocity).
void symplectic_euler_step(const Acceleration& acceleration, State& state, double h);

/// 10.2 — Velocity Verlet: v_half = v + h/2 a(x, v), x' = x + h v_half, v' = v_half + h/2 a(x', v_half)
/// (the velocity at which drag and damping are evaluated at the end is v_half).
void velocity_verlet_step(const Acceleration& acceleration, State& state, double h);

/// 10.2 — Classic RK4 on y = (x, v), y' = F(y) = (v, a(x, v)): k1 = F(y), k2 = F(y + h/2 k1),
/// k3 = F(y + h/2 k2), k4 = F(y + h k3), y' = y + h/6 (k1 + 2 k2 + 2 k3 + k4).
void rk4_step(const Acceleration& acceleration, State& state, double h);

// ---- 10.3 Implicit integrator

/// The derivatives of a spring's force on its end a: dfdx = d f_a / d x_a, dfdv = d f_a / d v_a. The
/// other blocks follow: d f_a / d x_b = -dfdx, d f_b / d x_b = dfdx (and the same for dfdv).
struct SpringJacobian {
  glm::dmat3 dfdx{0.0};
  glm::dmat3 dfdv{0.0};
};

/// 10.3 — The Jacobian blocks of spring_force (the notation there; P = u u^T, I the identity):
///   dfdx = -k (P + max(0, 1 - L / l) (I - P)),  dfdv = -c P.
/// The transverse term is dropped when the spring is compressed (l < L), which keeps the system
/// matrix of backward Euler symmetric positive definite (Choi and Ko's rule), and the damping
/// force's dependence on x is left out (as Baraff and Witkin do). Both are zero when l <= kCoincident.
SpringJacobian spring_jacobian(const Spring& spring, Vec3 xa, Vec3 xb, Vec3 va, Vec3 vb);

/// y = A x for a symmetric positive definite A (y is resized to x's size).
using LinearOperator = std::function<void(const std::vector<Vec3>& x, std::vector<Vec3>& y)>;

/// When conjugate gradients stop.
struct CgSettings {
  double tolerance = 1e-10;  ///< stop when |r| <= tolerance |b| (Euclidean norms over every component)
  int max_iterations = 200;  ///< or after this many iterations (each one product with A)
};

/// How a solve ended.
struct CgResult {
  int iterations = 0;      ///< products with A after the first residual
  double residual = 0.0;   ///< |b - A x| / |b| at the end (0 when b = 0)
  bool converged = false;  ///< residual <= tolerance
};

/// 10.3 — Conjugate gradients: solves A x = b starting from the given x (resized to b's size, zeros
/// where new). Matrix-free: A is only applied. Stops as CgSettings says; b = 0 gives x = 0 at once.
CgResult conjugate_gradient(const LinearOperator& A, const std::vector<Vec3>& b, std::vector<Vec3>& x,
                            const CgSettings& settings);

/// 10.3 — One step of backward Euler linearised once (Baraff and Witkin): with f0 = f(x, v) and the
/// Jacobians at (x, v), solve
///   (M - h df/dv - h^2 df/dx) dv = h (f0 + h df/dx v)
/// by conjugate_gradient from dv = 0, never forming the matrix (M is diagonal: m_i; drag adds b to
/// df/dv's diagonal as -b; each spring adds its four blocks). A pinned particle's rows and columns
/// are filtered out (its dv and its share of every product are zero). Then v' = v + dv, x' = x + h v'.
/// Returns the solve's result.
CgResult backward_euler_step(const System& system, State& state, double h, const CgSettings& settings);

// ---- 10.4 Collisions

/// A collider particles cannot enter.
struct Collider {
  enum class Shape { Plane, Sphere };
  Shape shape = Shape::Plane;
  Vec3 point{0.0};             ///< the plane's point, the sphere's centre
  Vec3 normal{0.0, 1.0, 0.0};  ///< the plane's unit normal, pointing to where particles may be
  double radius = 1.0;         ///< the sphere's
  double restitution = 0.5;    ///< e in [0, 1]: the normal speed kept, reversed
  double friction = 0.3;       ///< mu >= 0: Coulomb friction on the tangential velocity
};

/// 10.4 — After a step that moved each particle from previous[i] to state.x[i]: for every collider
/// in order and every free particle whose straight path enters the collider,
///  - where the path starts outside (or on the surface) and meets the surface at the path's first
///    contact point c (for a sphere also a path that passes through it: no tunnelling), the particle
///    is put at c; where it starts inside, it is put at the nearest surface point of x;
///  - with n the outward normal there and vn = dot(v, n): if vn < 0, the normal velocity becomes
///    -e vn, and the tangential velocity vt = v - vn n shrinks by mu (1 + e) |vn| in length (to zero
///    if that is more: Coulomb friction).
/// Pinned particles are left as they are.
void resolve_collisions(const std::vector<Collider>& colliders, const System& system,
                        const std::vector<Vec3>& previous, State& state);

// ---- 10.5 Cloth

/// Cloth spring constants.
struct ClothSettings {
  double structural = 1000.0;  ///< k of the springs to the right and upper neighbours
  double shear = 500.0;        ///< k of both diagonals of each cell
  double bend = 100.0;         ///< k of the springs two apart along a row and along a column
  double damping = 1.0;        ///< c of every spring
};

/// 10.5 — The springs of a columns x rows grid of particles (particle index row * columns + column)
/// at rest positions `rest`: structural springs from each particle to its right and upper neighbour,
/// shear springs along both diagonals of each cell, bend springs to the particle two to the right and
/// two up; each spring's rest length is its ends' distance in `rest`. Any order.
std::vector<Spring> cloth_springs(int columns, int rows, const std::vector<Vec3>& rest,
                                  const ClothSettings& settings);

/// Given: the grid's triangles, two a cell, (i, i + 1, i + columns + 1) and (i, i + columns + 1,
/// i + columns) for the cell whose lower left corner is i (counter-clockwise seen from +z at rest).
std::vector<int> cloth_triangles(int columns, int rows);

/// 10.5 — Vertex normals for shading: the sum over each vertex's triangles (three indices each into
/// x) of their unnormalised face normals (b - a) x (c - a) (so weighted by area), normalised. A
/// vertex whose triangles all have zero area (or that has none) gets (0, 0, 1).
std::vector<glm::vec3> vertex_normals(const std::vector<Vec3>& x, const std::vector<int>& triangles);

}  // namespace gfxlab::particles
