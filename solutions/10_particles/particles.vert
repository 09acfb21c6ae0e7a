#version 330 core
// Module 10 — the GL version's vertex shader (student file); see framework/contracts/particles.h
// ("The GL version", 10.6). The framework's prelude particles_given.glsl comes before this file,
// after the #version line and the defines (MAX_COLLIDERS, COINCIDENT): the uniforms, probe_x(i),
// probe_v(i), spring_first(i), spring_count(i), spring_entry(k) and the ids EXPLICIT_EULER,
// SYMPLECTIC_EULER, VELOCITY_VERLET, RK4, PLANE, SPHERE.
// One point a particle (gl_VertexID), drawn once a stage with GL_RASTERIZER_DISCARD; its outputs are
// captured by transform feedback and become the next stage's probe (tf_x, tf_v) and a_sum_x /
// a_sum_v. The same forces (10.1), integrators (10.2) and collision response (10.4) as the C++, in
// float.

in vec4 a_start_x;  // xyz: the position at the start of the step, w: 1 / mass (0: pinned)
in vec4 a_start_v;  // xyz: the velocity at the start of the step
in vec4 a_sum_x;    // what the previous stage wrote into tf_sum_x (undefined at stage 0)
in vec4 a_sum_v;    // what the previous stage wrote into tf_sum_v (undefined at stage 0)

out vec4 tf_x;      // the next probe position (after the last stage: the end of the step), w = 1 / mass
out vec4 tf_v;      // the next probe velocity (after the last stage: the end of the step), w = 0
out vec4 tf_sum_x;  // RK4's weighted sum of the k's, positions
out vec4 tf_sum_v;  // RK4's weighted sum of the k's, velocities

// ---- 10.1 Forces

// The force of a spring (rest length `rest`, stiffness k, damping c) on its end a at xa (velocity
// va), its other end at xb (vb): (k (l - L) + c dot(vb - va, u)) u, zero when l <= COINCIDENT.
vec3 spring_force(vec3 xa, vec3 xb, vec3 va, vec3 vb, float rest, float k, float c) {
  vec3 d = xb - xa;
  float l = length(d);
  if (!(l > COINCIDENT)) return vec3(0.0);  // coincident ends: no direction, no force
  vec3 u = d / l;
  float elastic = k * (l - rest);
  float damping = c * dot(vb - va, u);
  return (elastic + damping) * u;
}

// Particle i's acceleration at (x, v) (its probe), its neighbours at their probe states:
// f / m = g - (b v) / m + (springs) / m, zero for a pinned particle (inverse_mass 0).
vec3 acceleration(int i, vec3 x, vec3 v, float inverse_mass) {
  vec3 springs = vec3(0.0);
  int first = spring_first(i);
  int count = spring_count(i);
  for (int k = first; k < first + count; ++k) {
    vec4 entry = spring_entry(k);
    int other = int(entry.x);
    springs += spring_force(x, probe_x(other), v, probe_v(other), entry.y, entry.z, entry.w);
  }
  vec3 a = u_gravity - inverse_mass * u_drag * v + inverse_mass * springs;
  return inverse_mass > 0.0 ? a : vec3(0.0);
}

// ---- 10.4 Collisions

// Where a path first meets a collider's surface, and the outward normal there.
struct Contact {
  bool found;
  vec3 point;
  vec3 normal;
};

Contact no_contact() {
  return Contact(false, vec3(0.0), vec3(0.0, 1.0, 0.0));
}

// The signed distance of p from collider c's surface (negative inside).
float signed_distance(int c, vec3 p) {
  if (u_collider_shape[c] == PLANE) return dot(p - u_collider_point[c], u_collider_normal[c]);
  return length(p - u_collider_point[c]) - u_collider_radius[c];
}

// The outward normal of sphere c at p (its "up" at the centre itself).
vec3 sphere_normal(int c, vec3 p) {
  vec3 d = p - u_collider_point[c];
  float l = length(d);
  return l > 0.0 ? d / l : vec3(0.0, 1.0, 0.0);
}

// The contact of the path from p0 to p1 with plane c.
Contact plane_contact(int c, vec3 p0, vec3 p1) {
  float d1 = signed_distance(c, p1);
  if (!(d1 < 0.0)) return no_contact();
  vec3 n = u_collider_normal[c];
  float d0 = signed_distance(c, p0);
  if (d0 < 0.0) return Contact(true, p1 - d1 * n, n);  // started inside: the nearest point
  float s = d0 / (d0 - d1);
  return Contact(true, p0 + s * (p1 - p0), n);
}

// The contact of the path from p0 to p1 with sphere c: the entering root of
// |p0 + s (p1 - p0) - centre| = r in [0, 1], also when p1 is outside again (the path passed through).
Contact sphere_contact(int c, vec3 p0, vec3 p1) {
  vec3 centre = u_collider_point[c];
  float r = u_collider_radius[c];
  if (signed_distance(c, p0) < 0.0) {  // started inside: the nearest surface point of p1
    if (!(signed_distance(c, p1) < 0.0)) return no_contact();
    vec3 n = sphere_normal(c, p1);
    return Contact(true, centre + r * n, n);
  }
  vec3 d = p1 - p0;
  vec3 oc = p0 - centre;
  float a = dot(d, d);
  if (!(a > 0.0)) return no_contact();
  float b = dot(oc, d);
  vec3 closest = oc - (b / a) * d;
  float discriminant = a * (r * r - dot(closest, closest));
  if (!(discriminant >= 0.0) || b > 0.0) return no_contact();  // misses, or moves away
  float q = -(b - sqrt(discriminant));  // b <= 0: no cancellation
  if (!(q > 0.0)) return no_contact();  // q = 0 only on the surface moving along it (the C++'s 0 / 0)
  float s = (dot(oc, oc) - r * r) / q;
  if (!(s >= 0.0 && s <= 1.0)) return no_contact();
  vec3 point = p0 + s * d;
  return Contact(true, point, sphere_normal(c, point));
}

// The velocity after a contact with normal n: the normal part reversed times e, the tangential part
// shortened by Coulomb friction (mu (1 + e) |vn|, to zero if that is more).
vec3 respond(vec3 v, vec3 n, float restitution, float friction) {
  float vn = dot(v, n);
  if (!(vn < 0.0)) return v;
  vec3 vt = v - vn * n;
  float vt_length = length(vt);
  float slowed = max(0.0, vt_length - friction * (1.0 + restitution) * -vn);
  vec3 tangential = vt_length > 0.0 ? vt * (slowed / vt_length) : vec3(0.0);
  return tangential - restitution * vn * n;
}

// 10.4 The step moved a free particle from `previous` to x (velocity v): every collider in order.
void resolve_collisions(vec3 previous, inout vec3 x, inout vec3 v) {
  for (int c = 0; c < u_collider_count && c < MAX_COLLIDERS; ++c) {
    Contact contact = u_collider_shape[c] == PLANE ? plane_contact(c, previous, x) : sphere_contact(c, previous, x);
    if (!contact.found) continue;
    x = contact.point;
    v = respond(v, contact.normal, u_collider_restitution[c], u_collider_friction[c]);
  }
}

// ---- 10.2 and 10.6 The stages

void main() {
  int i = gl_VertexID;
  float inverse_mass = a_start_x.w;
  vec3 x0 = a_start_x.xyz;
  vec3 v0 = a_start_v.xyz;
  tf_sum_x = vec4(0.0);
  tf_sum_v = vec4(0.0);
  if (!(inverse_mass > 0.0)) {  // pinned: it never moves
    tf_x = a_start_x;
    tf_v = vec4(v0, 0.0);
    return;
  }

  vec3 px = probe_x(i);  // this particle's probe state (at stage 0 the start state)
  vec3 pv = probe_v(i);
  vec3 x = x0;  // what this stage writes into tf_x / tf_v
  vec3 v = v0;
  bool last = true;  // whether this is the integrator's last stage (collisions follow)

  if (u_integrator == EXPLICIT_EULER) {
    vec3 a = acceleration(i, px, pv, inverse_mass);
    x = px + u_h * pv;
    v = pv + u_h * a;
  } else if (u_integrator == SYMPLECTIC_EULER) {
    vec3 a = acceleration(i, px, pv, inverse_mass);
    v = pv + u_h * a;
    x = px + u_h * v;
  } else if (u_integrator == VELOCITY_VERLET) {
    vec3 a = acceleration(i, px, pv, inverse_mass);
    if (u_stage == 0) {  // the probe is the start state: v_half and x'
      v = pv + 0.5 * u_h * a;
      x = px + u_h * v;
      last = false;
    } else {  // the probe is (x', v_half)
      x = px;
      v = pv + 0.5 * u_h * a;
    }
  } else if (u_integrator == RK4) {
    // k_s = (probe v, a(probe)); the sum of k1 + 2 k2 + 2 k3 + k4 so far.
    vec3 kx = pv;
    vec3 kv = acceleration(i, px, pv, inverse_mass);
    float weight = (u_stage == 0 || u_stage == 3) ? 1.0 : 2.0;
    vec3 sum_x = weight * kx;
    vec3 sum_v = weight * kv;
    if (u_stage > 0) {  // a_sum is undefined at stage 0
      sum_x += a_sum_x.xyz;
      sum_v += a_sum_v.xyz;
    }
    if (u_stage < 3) {  // the next probe: start + h/2 k1, start + h/2 k2, start + h k3
      float s = u_stage < 2 ? 0.5 * u_h : u_h;
      x = x0 + s * kx;
      v = v0 + s * kv;
      tf_sum_x = vec4(sum_x, 0.0);
      tf_sum_v = vec4(sum_v, 0.0);
      last = false;
    } else {
      x = x0 + u_h / 6.0 * sum_x;
      v = v0 + u_h / 6.0 * sum_v;
    }
  }

  if (last) resolve_collisions(x0, x, v);
  tf_x = vec4(x, a_start_x.w);
  tf_v = vec4(v, 0.0);
}
