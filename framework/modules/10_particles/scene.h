#pragma once
// Module 10: the scene's `simulation` section, and the module's parameters.
//
//   "simulation": {
//     "particles":  [ { "position": [x, y, z], "velocity": [x, y, z], "mass": m, "pinned": false } ],
//     "springs":    [ { "a": i, "b": j, "stiffness": k, "damping": c, "rest_length": L } ],
//     "cloth":      { "columns": n, "rows": n, "corner": [x, y, z], "across": [x, y, z], "up": [x, y, z],
//                     "mass": total kg, "pins": [particle indices of the cloth] | "top_corners",
//                     "structural": k, "shear": k, "bend": k, "damping": c },
//     "colliders":  [ { "type": "plane", "point": [..], "normal": [..], "size": half extent drawn,
//                       "restitution": e, "friction": mu },
//                     { "type": "sphere", "center": [..], "radius": r, "restitution": e, "friction": mu } ],
//     "gravity": [0, -9.81, 0], "drag": b,
//     "integrator": "explicit_euler" | "symplectic_euler" | "velocity_verlet" | "rk4" | "backward_euler",
//     "h": step (s), "end_time": s,
//     "cg": { "tolerance": t, "max_iterations": n },
//     "particle_radius": r (drawn), "color": [r, g, b] }
//
// Particles and a cloth may both be given; the cloth's particles come after the listed ones (a
// spring's "a" and "b" index the listed ones). "velocity" defaults to zero, "mass" to 1, a spring's
// "rest_length" to its ends' starting distance, "damping" to 0. A pinned particle's velocity must be
// zero. Errors name the file and the JSON path: a mass <= 0, a spring joining a particle to itself or
// an unknown one, a negative stiffness, damping or rest length, a zero normal, a radius <= 0, h <= 0,
// h > 1 s, an end time <= 0 or over 600 s, more than 4 colliders (the GL version's uniform arrays),
// over 100,000 steps, over 65,536 particles, an unknown integrator.

#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "contracts/particles.h"
#include "module_api/parameters.h"
#include "modules/10_particles/integrators.h"
#include "scene/camera.h"
#include "scene/scene.h"

namespace gfxlab::particles {

/// A collider as drawn: the contract's with the plane's drawn half extent.
struct SceneCollider {
  Collider collider;
  double size = 5.0;  ///< planes: half the side of the square drawn
};

/// The cloth's grid within the particles.
struct ClothGrid {
  int columns = 0, rows = 0;  ///< 0: no cloth
  int first = 0;              ///< the index of its particle (0, 0)
  ClothSettings springs;
};

/// Everything a simulation and its pictures need.
struct SimScene {
  System system;
  State start;
  std::vector<SceneCollider> colliders;
  ClothGrid cloth;
  Integrator integrator = Integrator::SymplecticEuler;
  double h = 1.0 / 60.0;
  double end_time = 2.0;
  CgSettings cg;
  double particle_radius = 0.05;
  glm::vec3 color{0.85f, 0.45f, 0.2f};
  Camera camera;
  glm::vec3 background{0.0f};
  std::string key;  ///< what it was made from (sim_scene's cache key)

  /// The contract's colliders.
  std::vector<Collider> contract_colliders() const {
    std::vector<Collider> out;
    for (const SceneCollider& c : colliders) out.push_back(c.collider);
    return out;
  }
};

/// The most colliders a scene may have (the GL version's uniform arrays).
inline constexpr int kMaxColliders = 4;
/// The most steps one simulation may take, and the most particles.
inline constexpr long long kMaxSteps = 100000;
inline constexpr int kMaxParticles = 65536;

/// The scene's simulation, remembered for the last few scenes; the cloth's springs come from your
/// cloth_springs (10.5). Throws InputError naming the file and the JSON path (see above).
std::shared_ptr<const SimScene> sim_scene(const Scene& scene);

/// What the module's parameters ask for.
struct SimSetup {
  std::optional<Integrator> integrator;  ///< nothing: the scene's
  std::optional<Integrator> beside;      ///< a second simulation drawn in the right half
  int halvings = 0;                      ///< h = the scene's h / 2^halvings
  double time = 1e9;                     ///< clamped to the scene's end time
  bool reuse_runs = true;                ///< continue the last run (simulate_cpu / simulate_gl)
};

/// The setup from the parameters integrator, beside, h_halvings, time, reuse_runs.
SimSetup sim_setup(const ParameterValues& parameters);

}  // namespace gfxlab::particles
