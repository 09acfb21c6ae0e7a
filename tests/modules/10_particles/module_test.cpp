// Module 10 with the reference solutions: bad simulation input names its JSON path, degenerate
// input has a defined result, a blow-up is found and reported, --verbose shows the passes a scene
// leaves out, a continued run is the run from the start, the split view, the closed-form truths
// against the framework's RK4, and the sweep's convergence.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/paths.h"
#include "image/compare.h"
#include "module_api/render.h"
#include "module_api/sweep.h"
#include "modules/10_particles/pipeline.h"
#include "modules/10_particles/truth.h"
#include "modules/registry.h"
#include "scene/json_reader.h"

namespace gfxlab::particles {
namespace {

using ::testing::HasSubstr;

const std::string kDir = "data/scenes/10_particles/";

nlohmann::json bundled_json(const std::string& name) {
  return JsonNode::parse_file(resolve_path(kDir + name + ".json"));
}

Scene bundled(const std::string& name) {
  return load_scene(resolve_path(kDir + name + ".json"));
}

ParameterValues params_with(const Module& module, const std::vector<std::string>& sets) {
  ParameterValues p(module.info().parameters);
  for (const std::string& s : sets) p.set_assignment(s);
  return p;
}

/// True when the log has an entry of `kind` ("stage", "skip") containing `text`.
bool logged(const StageLog& log, const std::string& kind, const std::string& text) {
  for (const StageEntry& e : log.entries())
    if (e.kind == kind && e.detail.find(text) != std::string::npos) return true;
  return false;
}

/// The same pixel in 8-bit steps.
bool same_pixel(const Color& a, const Color& b) {
  return quantize_channel(a.r) == quantize_channel(b.r) && quantize_channel(a.g) == quantize_channel(b.g) &&
         quantize_channel(a.b) == quantize_channel(b.b);
}

bool all_finite(const State& s) {
  for (std::size_t i = 0; i < s.x.size(); ++i)
    if (!std::isfinite(s.x[i].x + s.x[i].y + s.x[i].z + s.v[i].x + s.v[i].y + s.v[i].z)) return false;
  return true;
}

TEST(Particles, BadSimulationInputIsAnErrorNamingTheJsonPath) {
  struct Case {
    const char* what;
    std::function<void(nlohmann::json&)> change;
    const char* expected;
  };
  const std::vector<Case> cases = {
      {"zero mass", [](nlohmann::json& s) { s["particles"][1]["mass"] = 0; }, "simulation.particles[1].mass"},
      {"negative mass", [](nlohmann::json& s) { s["particles"][1]["mass"] = -2; },
       "simulation.particles[1].mass"},
      {"h = 0", [](nlohmann::json& s) { s["h"] = 0; }, "simulation.h"},
      {"h < 0", [](nlohmann::json& s) { s["h"] = -0.01; }, "simulation.h"},
      {"h over 1 s", [](nlohmann::json& s) { s["h"] = 1.5; }, "simulation.h"},
      {"a spring to itself", [](nlohmann::json& s) { s["springs"][0]["b"] = 0; }, "simulation.springs[0].b"},
      {"an unknown particle", [](nlohmann::json& s) { s["springs"][0]["b"] = 7; }, "simulation.springs[0].b"},
      {"a negative stiffness", [](nlohmann::json& s) { s["springs"][0]["stiffness"] = -1; },
       "simulation.springs[0].stiffness"},
      {"a negative rest length", [](nlohmann::json& s) { s["springs"][0]["rest_length"] = -1; },
       "simulation.springs[0].rest_length"},
      {"an unknown integrator", [](nlohmann::json& s) { s["integrator"] = "leapfrog"; },
       "simulation.integrator"},
      {"a pinned particle moving",
       [](nlohmann::json& s) {
         s["particles"][0]["velocity"] = {1, 0, 0};
       },
       "simulation.particles[0].velocity"},
      {"a NaN position",
       [](nlohmann::json& s) { s["particles"][1]["position"][0] = std::numeric_limits<double>::quiet_NaN(); },
       "simulation.particles[1].position[0]"},
      {"an infinite velocity",
       [](nlohmann::json& s) {
         s["particles"][1]["velocity"] = {0, std::numeric_limits<double>::infinity(), 0};
       },
       "simulation.particles[1].velocity[1]"},
      {"an infinite stiffness",
       [](nlohmann::json& s) { s["springs"][0]["stiffness"] = std::numeric_limits<double>::infinity(); },
       "simulation.springs[0].stiffness"},
      {"a string position", [](nlohmann::json& s) { s["particles"][1]["position"][0] = "abc"; },
       "simulation.particles[1].position[0]"},
      {"too many steps",
       [](nlohmann::json& s) {
         s["end_time"] = 600;
         s["h"] = 1e-4;
       },
       "simulation.end_time"},
      {"a zero plane normal",
       [](nlohmann::json& s) {
         s["colliders"] = {{{"type", "plane"}, {"point", {0, 0, 0}}, {"normal", {0, 0, 0}}}};
       },
       "simulation.colliders[0].normal"},
      {"a zero radius",
       [](nlohmann::json& s) {
         s["colliders"] = {{{"type", "sphere"}, {"center", {0, 0, 0}}, {"radius", 0}}};
       },
       "simulation.colliders[0].radius"},
      {"five colliders",
       [](nlohmann::json& s) {
         s["colliders"] = nlohmann::json::array();
         for (int i = 0; i < 5; ++i)
           s["colliders"].push_back({{"type", "sphere"}, {"center", {0, i, 0}}, {"radius", 1}});
       },
       "simulation.colliders"},
      {"a typo",
       [](nlohmann::json& s) {
         s["gravty"] = {0, 0, 0};
       },
       "gravty"},
      {"no particles",
       [](nlohmann::json& s) {
         s.erase("particles");
         s.erase("springs");
       },
       "no particles"},
  };
  const std::unique_ptr<Module> module = find_module("10");
  for (const Case& c : cases) {
    nlohmann::json doc = bundled_json("harmonic_oscillator");
    c.change(doc["simulation"]);
    try {
      render_cpu(*module, parse_scene(doc, "bad.json"), 16, 16, ParameterValues(module->info().parameters));
      ADD_FAILURE() << c.what << ": no error";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("bad.json")) << c.what;
      EXPECT_THAT(e.what(), HasSubstr(c.expected)) << c.what;
    }
  }
}

// Zero rest length, coincident particles and a step of a whole second: defined, finite, no NaN pixel.
TEST(Particles, DegenerateInputHasADefinedFiniteResult) {
  nlohmann::json doc = bundled_json("stiff_chain");
  doc["simulation"]["springs"][2]["rest_length"] = 0.0;
  doc["simulation"]["particles"][4]["position"] = doc["simulation"]["particles"][3]["position"];
  const std::unique_ptr<Module> module = find_module("10");
  for (const std::string integrator :
       {"explicit_euler", "symplectic_euler", "velocity_verlet", "rk4", "backward_euler"})
    for (const double h : {1.0 / 600.0, 1.0 / 60.0, 1.0}) {
      nlohmann::json d = doc;
      d["simulation"]["h"] = h;
      const Scene scene = parse_scene(d, "degenerate.json");
      const RenderOutput out = render_cpu(
          *module, scene, 48, 36, params_with(*module, {"integrator=" + integrator, "reuse_runs=false"}));
      EXPECT_FALSE(has_non_finite(out.image)) << integrator << " h = " << h;
      const Trajectory run = run_cpu(*sim_scene(scene), *parse_integrator(integrator), h, 120);
      EXPECT_TRUE(all_finite(run.state)) << integrator << " h = " << h;
    }
}

TEST(Particles, ABlowUpIsFoundWithItsStepAndQuantityAndTheLastFiniteStateIsShown) {
  const Scene scene = bundled("stiff_chain");
  const std::shared_ptr<const SimScene> sim = sim_scene(scene);
  const Trajectory run =
      run_cpu(*sim, Integrator::ExplicitEuler, sim->h, steps_for(*sim, sim->h, sim->end_time));
  ASSERT_TRUE(run.blow_up.has_value()) << "explicit Euler at omega h = 5.3 must leave its bounds";
  std::cout << "explicit Euler on the stiff chain: blow-up at step " << run.blow_up->step << ": "
            << run.blow_up->quantity << "\n";
  EXPECT_EQ(run.steps, run.blow_up->step - 1);
  EXPECT_LT(run.blow_up->step, 120);
  EXPECT_THAT(run.blow_up->quantity, HasSubstr("of particle"));
  EXPECT_TRUE(all_finite(run.state));
  EXPECT_FALSE(out_of_bounds(run.state, state_bounds(*sim)).has_value());
  const Trajectory stable =
      run_cpu(*sim, Integrator::BackwardEuler, sim->h, steps_for(*sim, sim->h, sim->end_time));
  EXPECT_FALSE(stable.blow_up.has_value());

  const std::unique_ptr<Module> module = find_module("10");
  const RenderOutput out =
      render_cpu(*module, scene, 64, 48, params_with(*module, {"integrator=explicit_euler"}));
  EXPECT_FALSE(has_non_finite(out.image));
  EXPECT_TRUE(out.log.mentions("blow-up at step " + std::to_string(run.blow_up->step)));
  EXPECT_TRUE(out.log.mentions("showing the last finite state"));
}

TEST(Particles, VerboseShowsWhichPassesRanAndWhichWereLeftOut) {
  const std::unique_ptr<Module> module = find_module("10");
  const auto log_of = [&](const std::string& name, const std::vector<std::string>& sets) {
    return render_cpu(*module, bundled(name), 32, 24, params_with(*module, sets)).log;
  };
  const StageLog projectile = log_of("projectile_drag", {});
  EXPECT_TRUE(logged(projectile, "skip", "spring forces: none"));
  EXPECT_TRUE(logged(projectile, "skip", "collisions: none"));
  EXPECT_TRUE(logged(projectile, "skip", "CG solver: none"));
  const StageLog chain = log_of("stiff_chain", {"integrator=backward_euler"});
  EXPECT_TRUE(logged(chain, "stage", "spring forces: 8 springs"));
  EXPECT_TRUE(logged(chain, "stage", "backward Euler: a CG solve a step"));
  EXPECT_TRUE(logged(log_of("bouncing_particles", {}), "stage", "collisions: 2 colliders"));
}

TEST(Particles, AContinuedRunIsBitForBitTheRunFromTheStart) {
  const std::shared_ptr<const SimScene> sim = sim_scene(bundled("cloth_drape"));
  StageLog log;
  const double h = sim->h;
  simulate_cpu(*sim, Integrator::SymplecticEuler, h, 0.3, log);
  const std::shared_ptr<const Trajectory> continued =
      simulate_cpu(*sim, Integrator::SymplecticEuler, h, 0.6, log);
  const Trajectory fresh = run_cpu(*sim, Integrator::SymplecticEuler, h, steps_for(*sim, h, 0.6));
  ASSERT_EQ(continued->steps, fresh.steps);
  ASSERT_EQ(continued->state.x.size(), fresh.state.x.size());
  for (std::size_t i = 0; i < fresh.state.x.size(); ++i) {
    EXPECT_EQ(continued->state.x[i], fresh.state.x[i]) << "particle " << i;
    EXPECT_EQ(continued->state.v[i], fresh.state.v[i]) << "particle " << i;
  }
}

TEST(Particles, TheSplitViewDrawsEachIntegratorInItsOwnHalf) {
  const std::unique_ptr<Module> module = find_module("10");
  const Scene scene = bundled("stiff_chain");
  const Image split = render_cpu(*module, scene, 96, 48,
                                 params_with(*module, {"integrator=explicit_euler", "beside=backward_euler"}))
                          .image;
  const Image left =
      render_cpu(*module, scene, 48, 48, params_with(*module, {"integrator=explicit_euler"})).image;
  const Image right =
      render_cpu(*module, scene, 48, 48, params_with(*module, {"integrator=backward_euler"})).image;
  std::size_t differ = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      differ += same_pixel(split.at(x, y), left.at(x, y)) ? 0 : 1;
      if (x > 0) differ += same_pixel(split.at(48 + x, y), right.at(x, y)) ? 0 : 1;  // x = 0: the divider
    }
  EXPECT_EQ(differ, 0u);
  EXPECT_GT(compare_images(left, right, 0).differing_pixels, 10u) << "the two integrators differ visibly";
}

// The closed forms the sweep measures against, and the framework's RK4 at h / 64 (the cloth's truth),
// agree: each validates the other.
TEST(Particles, TheClosedFormTruthsAgreeWithTheFrameworksRk4AtASixtyFourthOfTheStep) {
  for (const char* name : {"harmonic_oscillator", "damped_oscillator", "projectile_drag"}) {
    const std::shared_ptr<const SimScene> sim = sim_scene(bundled(name));
    const std::optional<AnalyticMotion> motion = analytic_motion(sim->system, sim->start);
    ASSERT_TRUE(motion.has_value()) << name;
    const State exact = motion->at(sim->end_time);
    const State rk4 = reference_trajectory(sim->system, {}, sim->start, sim->h / 64, sim->end_time);
    double worst = 0;
    for (std::size_t i = 0; i < exact.x.size(); ++i)
      worst = std::max(worst, glm::length(exact.x[i] - rk4.x[i]));
    std::cout << name << " (" << motion->name << "): RK4 at h/64 is " << worst << " m from the closed form\n";
    EXPECT_LT(worst, 1e-9) << name;
  }
  EXPECT_FALSE(analytic_motion(sim_scene(bundled("spring_pendulum"))->system,
                               sim_scene(bundled("spring_pendulum"))->start))
      << "gravity on a spring has no closed form here";
}

// The sweep's convergence: each integrator's position error against the closed form falls with h
// at its order (the table in the README comes from `gfxlab sweep 10`). On the damped oscillator
// velocity Verlet is first order: its second half step evaluates the damping at v_half (the
// contract's rule), an O(h^2) error a step.
TEST(Particles, TheSweepsErrorFallsWithTheStepForEveryIntegrator) {
  const std::unique_ptr<Module> module = find_module("10");
  SweepOptions options;
  options.gl = false;
  options.runs = 1;
  options.values = {"0", "1", "2", "3"};
  for (const std::string scene : {"harmonic_oscillator", "damped_oscillator"}) {
    const SweepResult result =
        run_sweep(*module, find_truth("10").get(), bundled(scene), 32, 24, options, nullptr);
    ASSERT_EQ(result.points.size(), 20u);
    for (std::size_t s = 0; s < 5; ++s) {
      const SweepPoint& coarse = result.points[4 * s];
      const SweepPoint& fine = result.points[4 * s + 3];
      const Integrator integrator = *parse_integrator(coarse.series);
      ASSERT_TRUE(coarse.cpu_error && fine.cpu_error);
      const double order = std::log2(*coarse.cpu_error / *fine.cpu_error) / 3.0;
      std::cout << scene << " " << coarse.series << ": position error " << *coarse.cpu_error << " m at h, "
                << *fine.cpu_error << " m at h/8, order " << order << "\n";
      const bool damped_verlet = scene == "damped_oscillator" && integrator == Integrator::VelocityVerlet;
      const double expected = damped_verlet ? 1.0 : expected_order(integrator);
      EXPECT_GT(order, expected - 0.3) << scene << " " << coarse.series;
      EXPECT_LT(order, expected + 0.7) << scene << " " << coarse.series << ": the order, or a little more";
    }
  }
}

}  // namespace
}  // namespace gfxlab::particles
