// Module 10's GL version against its CPU version and the double-precision references: the
// trajectories of every explicit integrator after N steps (the stated bound), the float against
// double drift as the steps grow, the pictures, a blow-up found on the GPU, and backward Euler
// refused with a clear error.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <iostream>

#include "core/errors.h"
#include "core/paths.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/10_particles/gl.h"
#include "modules/10_particles/truth.h"
#include "modules/registry.h"

namespace gfxlab::particles {
namespace {

using ::testing::HasSubstr;

std::shared_ptr<const SimScene> bundled(const std::string& name) {
  return sim_scene(load_scene(resolve_path("data/scenes/10_particles/" + name + ".json")));
}

double largest_distance(const State& a, const State& b) {
  double worst = a.x.size() == b.x.size() ? 0.0 : 1e300;
  for (std::size_t i = 0; i < a.x.size() && i < b.x.size(); ++i)
    worst = std::max(worst, glm::length(a.x[i] - b.x[i]));
  return worst;
}

/// The framework's double run of `integrator` (no student code), with collisions.
State reference_run(const SimScene& scene, Integrator integrator, long long steps) {
  State s = scene.start;
  const std::vector<Collider> colliders = scene.contract_colliders();
  for (long long k = 0; k < steps; ++k) {
    const std::vector<Vec3> previous = s.x;
    reference_step(integrator, scene.system, s, scene.h);
    reference_collisions(colliders, scene.system, previous, s);
  }
  return s;
}

// The stated bound: after 100 steps every particle of every smooth bundled scene is within 1e-4 m
// of the CPU's (double) run; the measured distances are printed.
TEST(ParticlesGlMatch, EveryExplicitIntegratorsTrajectoryAgreesWithTheCpusAfterAHundredSteps) {
  GlSession gl;
  for (const char* name : {"harmonic_oscillator", "damped_oscillator", "projectile_drag", "spring_pendulum"})
    for (const Integrator integrator : {Integrator::ExplicitEuler, Integrator::SymplecticEuler,
                                        Integrator::VelocityVerlet, Integrator::Rk4}) {
      const std::shared_ptr<const SimScene> scene = bundled(name);
      const Trajectory cpu = run_cpu(*scene, integrator, scene->h, 100);
      const Trajectory on_gpu = run_gl(*scene, integrator, scene->h, 100, nullptr, gl, "10_particles");
      ASSERT_EQ(on_gpu.steps, 100) << name;
      const double d = largest_distance(cpu.state, on_gpu.state);
      std::cout << name << " " << integrator_name(integrator) << ": CPU - GL after 100 steps " << d << " m\n";
      EXPECT_LT(d, 1e-4) << name << " " << integrator_name(integrator);
    }
}

// Float against double: the GL run's distance from the framework's double run of the same
// integrator, at 10, 100 and 1000 steps of the spring pendulum (k = 1e4 N/m, omega h = 0.42), for the
// integrators stable there (the stated bound: 1e-5 m). Explicit Euler blows up there, on the GPU at
// the CPU's step (within the GL version's check interval).
TEST(ParticlesGlMatch, FloatAgainstDoubleDriftStaysWithinTheStatedBound) {
  GlSession gl;
  const std::shared_ptr<const SimScene> scene = bundled("spring_pendulum");
  const Trajectory cpu = run_cpu(*scene, Integrator::ExplicitEuler, scene->h, 1000);
  const Trajectory blown =
      run_gl(*scene, Integrator::ExplicitEuler, scene->h, 1000, nullptr, gl, "10_particles");
  ASSERT_TRUE(cpu.blow_up && blown.blow_up);
  std::cout << "explicit Euler on the pendulum blows up at step " << cpu.blow_up->step << " (CPU), found at "
            << blown.blow_up->step << " (GL)\n";
  EXPECT_GE(blown.blow_up->step, cpu.blow_up->step - 1);
  EXPECT_LE(blown.blow_up->step, cpu.blow_up->step + kGlCheckEvery);
  for (const Integrator integrator :
       {Integrator::SymplecticEuler, Integrator::VelocityVerlet, Integrator::Rk4}) {
    std::cout << integrator_name(integrator) << " float - double:";
    for (const long long steps : {10LL, 100LL, 1000LL}) {
      const Trajectory on_gpu = run_gl(*scene, integrator, scene->h, steps, nullptr, gl, "10_particles");
      const double d = largest_distance(on_gpu.state, reference_run(*scene, integrator, steps));
      std::cout << " " << steps << " steps " << d << " m;";
      EXPECT_LT(d, 1e-5) << integrator_name(integrator) << " " << steps;
    }
    std::cout << "\n";
  }
}

// Contacts make small differences grow: the bouncing particles and the cloth stay close but are
// not bounded as tightly (the README states these figures).
TEST(ParticlesGlMatch, ScenesWithContactsStayCloseAndTheirPicturesAgree) {
  GlSession gl;
  const std::unique_ptr<Module> module = find_module("10");
  for (const char* name : {"bouncing_particles", "cloth_drape"}) {
    const std::shared_ptr<const SimScene> scene = bundled(name);
    const long long steps = steps_for(*scene, scene->h, 0.5);
    const Trajectory cpu = run_cpu(*scene, scene->integrator, scene->h, steps);
    const Trajectory on_gpu = run_gl(*scene, scene->integrator, scene->h, steps, nullptr, gl, "10_particles");
    const double d = largest_distance(cpu.state, on_gpu.state);
    std::cout << name << ": CPU - GL after " << steps << " steps (0.5 s) " << d << " m\n";
    EXPECT_LT(d, 0.05) << name;
  }
  const Scene scene = load_scene(resolve_path("data/scenes/10_particles/spring_pendulum.json"));
  ParameterValues params(module->info().parameters);
  const RenderOutput cpu = render_cpu(*module, scene, 64, 64, params);
  const RenderOutput on_gpu = render_gl(*module, scene, 64, 64, params, gl);
  StageLog quiet;
  const std::vector<Metric> m = module->metrics({scene, 64, 64, params, quiet}, cpu.image, on_gpu.image);
  ASSERT_FALSE(m.empty());
  EXPECT_LE(m.front().value, 4.0) << "pixels over 2 steps apart";
}

TEST(ParticlesGlMatch, AStiffChainBlowsUpOnTheGpuTooAndBackwardEulerIsRefusedClearly) {
  GlSession gl;
  const std::shared_ptr<const SimScene> scene = bundled("stiff_chain");
  const Trajectory run =
      run_gl(*scene, Integrator::ExplicitEuler, scene->h, 120, nullptr, gl, "10_particles");
  ASSERT_TRUE(run.blow_up.has_value());
  std::cout << "GL explicit Euler on the stiff chain: blow-up found at step " << run.blow_up->step << ": "
            << run.blow_up->quantity << "\n";
  EXPECT_FALSE(out_of_bounds(run.state, state_bounds(*scene)).has_value()) << "the state kept is finite";
  try {
    run_gl(*scene, Integrator::BackwardEuler, scene->h, 10, nullptr, gl, "10_particles");
    ADD_FAILURE() << "backward Euler on the GPU";
  } catch (const UsageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("CPU only"));
  }
}

}  // namespace
}  // namespace gfxlab::particles
