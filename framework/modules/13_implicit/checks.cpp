// Module 13's graded checks: which task each tests, its points, what it runs (GFXLAB_RUNS: the
// check runner's side) and what it expects (GFXLAB_EXPECTS: the grader's side); see module_api/check.h.
//
// The grader never links student code, so what it expects comes from the references (truth.h):
// the rules written again in long double, analytic intersections, a march that cannot overstep,
// marching cubes written again. What a shortcut cannot pass:
//  - the march's evaluations are counted by the framework (the Sdf it hands sphere_trace), and
//    their total must be the sphere tracer's: a fixed-step or dense search takes hundreds of times
//    more; the steps it reports must be the ones counted;
//  - the marching-cubes meshes are compared with the rule's in vertex and triangle counts and
//    vertex positions, and every cube configuration and face-sharing pair must mesh closed: the
//    classic 15-case table without the decider leaves cracks in them;
//  - the hidden cases are other seeds of the same generators: a copied table of answers fails them.
#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "contracts/implicit.h"
#include "module_api/check_kinds.h"
#include "module_api/module.h"
#include "modules/13_implicit/cases.h"
#include "modules/13_implicit/gl.h"
#include "modules/13_implicit/pipeline.h"
#include "modules/13_implicit/scene.h"
#if !defined(GFXLAB_CHECK_RUNNER)
#include "modules/13_implicit/truth.h"
#endif

namespace gfxlab::implicit {

namespace {

using Values = NamedValues;

constexpr ValueTolerance kClose{1e-12, 1e-12};
constexpr ValueTolerance kExact{0.0, 0.0};

std::string at(const std::string& name, std::size_t i) {
  return name + "[" + std::to_string(i) + "]";
}

void add_vec(Values& out, const std::string& name, const Vec3& v) {
  out.push_back({name + ".x", v.x});
  out.push_back({name + ".y", v.y});
  out.push_back({name + ".z", v.z});
}

const Vec3 kLo(-2.0), kHi(2.0);

// ---- 13.1: distance functions ------------------------------------------------------------------

/// The shape's value at 40 points, inside and outside, by the student's function or the reference.
Values shape_values(const Primitive& p, std::uint32_t seed, bool reference) {
  Values out;
  const std::vector<Vec3> points = random_points(seed, 40, kLo, kHi);
  for (std::size_t i = 0; i < points.size(); ++i) {
    [[maybe_unused]] const Vec3 q = points[i] - p.center;
    double d = 0;
    if (reference) {
      GFXLAB_EXPECTS(d = reference_primitive(p, points[i]));
    } else {
      GFXLAB_RUNS(switch (p.shape) {
        case Shape::Sphere:
          d = sphere_distance(q, p.radius);
          break;
        case Shape::Box:
          d = box_distance(q, p.half_size);
          break;
        case Shape::Torus:
          d = torus_distance(q, p.radius, p.minor);
          break;
        case Shape::Plane:
          d = plane_distance(q, p.normal, p.radius);
          break;
        case Shape::Capsule:
          d = capsule_distance(q, p.end_a, p.end_b, p.radius);
          break;
      });
    }
    out.push_back({at("f", i), d});
  }
  return out;
}

Check shape_check(const std::string& what, const Primitive& p, std::uint32_t seed, double points = 1.25,
                  Visibility visibility = Visibility::Visible) {
  return named_values_check(check_header("13.1", points, what, visibility),
                            GFXLAB_RUNS([p, seed] { return shape_values(p, seed, false); }),
                            GFXLAB_EXPECTS(shape_values(p, seed, true)), kClose);
}

std::vector<Primitive> placed_primitives() {
  Primitive twisted = box_at(Vec3(0.2, 0, -0.1), Vec3(0.3, 0.9, 0.4));
  twisted.twist = 1.3;
  Primitive displaced = sphere_at(Vec3(-0.3, 0.1, 0.2), 0.9);
  displaced.displace = 0.08;
  displaced.frequency = 7;
  Primitive both = torus_at(Vec3(0.1, -0.2, 0.3), 0.8, 0.2);
  both.twist = -0.7;
  both.displace = 0.05;
  both.frequency = 5;
  return {twisted, displaced, both, capsule_at(Vec3(0.5, 0.5, 0), Vec3(-1, 0, 0), Vec3(0, 1, 1), 0.3),
          plane_of(Vec3(0.3, 1, -0.2), 0.4)};
}

Values placed_values(bool reference) {
  Values out;
  const std::vector<Primitive> prims = placed_primitives();
  const std::vector<Vec3> points = random_points(31, 30, kLo, kHi);
  for (std::size_t k = 0; k < prims.size(); ++k)
    for (std::size_t i = 0; i < points.size(); ++i) {
      double d = 0;
      if (reference) {
        GFXLAB_EXPECTS(d = reference_primitive(prims[k], points[i]));
      } else {
        GFXLAB_RUNS(d = primitive_distance(prims[k], points[i]));
      }
      out.push_back({at(at("primitive", k), i), d});
    }
  return out;
}

/// The gradients at random points and at each shape's awkward points (centre, axis, ties).
Values gradient_values(bool reference) {
  const std::vector<Primitive> prims = {sphere_at(Vec3(0.1, 0.2, 0.3), 0.7),
                                        box_at(Vec3(0.0), Vec3(0.5, 0.3, 0.4)), torus_at(Vec3(0.0), 0.9, 0.3),
                                        plane_of(Vec3(1, 2, 2), 0.1),
                                        capsule_at(Vec3(0.0), Vec3(-0.5, 0, 0), Vec3(0.5, 0.2, 0), 0.25)};
  std::vector<std::vector<Vec3>> points;
  for (std::size_t k = 0; k < prims.size(); ++k)
    points.push_back(random_points(40 + static_cast<std::uint32_t>(k), 12, kLo, kHi));
  points[0].push_back(Vec3(0.1, 0.2, 0.3));  // the sphere's centre
  points[1].insert(points[1].end(),
                   {Vec3(0.0), Vec3(0.1, 0.0, 0.0), Vec3(-0.4, 0.2, 0.1), Vec3(0.7, -0.5, 0.6)});
  points[2].insert(points[2].end(), {Vec3(0.0, 0.5, 0.0), Vec3(0.9, 0.0, 0.0)});  // the axis, the ring
  points[4].push_back(Vec3(0.0, 0.1, 0.0));                                       // on the segment
  Values out;
  for (std::size_t k = 0; k < prims.size(); ++k)
    for (std::size_t i = 0; i < points[k].size(); ++i) {
      Vec3 g(0.0);
      if (reference) {
        GFXLAB_EXPECTS(g = reference_gradient(prims[k], points[k][i]));
      } else {
        GFXLAB_RUNS(g = primitive_gradient(prims[k], points[k][i]));
      }
      add_vec(out, at(at("shape", k), i), g);
    }
  return out;
}

/// Central differences of a tree: the values, and the evaluations made (6).
Values difference_values(bool reference) {
  const CsgTree tree = csg_scene();
  Values out;
  const std::vector<Vec3> points = random_points(50, 20, kLo, kHi);
  for (std::size_t i = 0; i < points.size(); ++i)
    for (const double h : {1e-3, 1e-5}) {
      Vec3 g(0.0);
      double evaluations = 6;
      if (reference) {
        GFXLAB_EXPECTS({
          for (int k = 0; k < 3; ++k) {
            Vec3 step(0.0);
            step[k] = h;
            g[k] = (reference_distance(tree, points[i] + step) - reference_distance(tree, points[i] - step)) /
                   (2 * h);
          }
        });
      } else {
        GFXLAB_RUNS({
          std::uint64_t count = 0;
          g = central_difference_gradient(counted_tree(tree, count), points[i], h);
          evaluations = static_cast<double>(count);
        });
      }
      add_vec(out, at("gradient", i) + " h " + std::to_string(h), g);
      out.push_back({at("evaluations", i) + " h " + std::to_string(h), evaluations});
    }
  return out;
}

std::vector<Check> distance_checks() {
  std::vector<Check> checks;
  checks.push_back(
      shape_check("the sphere's distance at 40 points", sphere_at(Vec3(0.2, -0.1, 0.3), 1.1), 11));
  checks.push_back(shape_check("the box's distance, inside (the nearest face) and outside",
                               box_at(Vec3(0.0), Vec3(0.9, 0.5, 1.2)), 12));
  checks.push_back(shape_check("the torus' distance", torus_at(Vec3(0.0), 1.0, 0.35), 13));
  checks.push_back(shape_check("the plane's distance", plane_of(Vec3(0.2, 1, 0.1), -0.3), 14));
  checks.push_back(shape_check("the capsule's distance, both caps and the side",
                               capsule_at(Vec3(0.0), Vec3(-0.8, -0.2, 0), Vec3(0.6, 0.7, -0.3), 0.4), 15));
  checks.push_back(shape_check("the five shapes at other points: a box",
                               box_at(Vec3(0.3, -0.2, 0.1), Vec3(0.2, 1.4, 0.7)), 16, 0.25,
                               Visibility::Hidden));
  checks.push_back(shape_check("the five shapes at other points: a torus",
                               torus_at(Vec3(-0.2, 0.3, 0.0), 0.7, 0.5), 17, 0.25, Visibility::Hidden));
  checks.push_back(shape_check("the five shapes at other points: a capsule",
                               capsule_at(Vec3(0.1), Vec3(0.0), Vec3(0.0, 0.0, 1.3), 0.15), 18, 0.25,
                               Visibility::Hidden));
  checks.push_back(shape_check("the five shapes at other points: a sphere",
                               sphere_at(Vec3(-0.7, 0.4, 0.9), 0.35), 19, 0.25, Visibility::Hidden));
  checks.push_back(shape_check("the five shapes at other points: a plane", plane_of(Vec3(-1, 0.2, 0.4), 0.6),
                               20, 0.25, Visibility::Hidden));
  checks.push_back(named_values_check(check_header("13.1", 2.5, "placed, twisted and displaced primitives"),
                                      GFXLAB_RUNS([] { return placed_values(false); }),
                                      GFXLAB_EXPECTS(placed_values(true)), kClose));
  checks.push_back(
      named_values_check(check_header("13.1", 3, "analytic gradients, at centres, axes and ties too"),
                         GFXLAB_RUNS([] { return gradient_values(false); }),
                         GFXLAB_EXPECTS(gradient_values(true)), ValueTolerance{1e-9, 0}));
  checks.push_back(
      named_values_check(check_header("13.1", 2, "central differences: six evaluations, h 1e-3 and 1e-5"),
                         GFXLAB_RUNS([] { return difference_values(false); }),
                         GFXLAB_EXPECTS(difference_values(true)), ValueTolerance{1e-9, 1e-9}));
  return checks;
}

// ---- 13.2: CSG ---------------------------------------------------------------------------------

/// Value pairs of both signs, equal ones and zeros.
std::vector<std::pair<double, double>> value_pairs() {
  std::vector<std::pair<double, double>> pairs = {
      {0, 0}, {0.5, 0.5}, {-0.2, -0.2}, {0, -0.3}, {1e-300, -1e-300}};
  const std::vector<Vec3> r = random_points(60, 36, Vec3(-1.0), Vec3(1.0));
  for (const Vec3& p : r) pairs.push_back({p.x, p.y});
  return pairs;
}

Values combine_values(bool reference) {
  Values out;
  const auto pairs = value_pairs();
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto [a, b] = pairs[i];
    double u = 0, n = 0, d = 0;
    if (reference) {
      GFXLAB_EXPECTS(u = std::min(a, b); n = std::max(a, b); d = std::max(a, -b));
    } else {
      GFXLAB_RUNS(u = csg_union(a, b); n = csg_intersection(a, b); d = csg_difference(a, b));
    }
    out.push_back({at("union", i), u});
    out.push_back({at("intersection", i), n});
    out.push_back({at("difference", i), d});
  }
  return out;
}

Values smooth_values(bool reference) {
  Values out;
  const auto pairs = value_pairs();
  std::size_t i = 0;
  for (const double k : {0.0, -1.0, 0.1, 0.5, 2.0})
    for (const auto& [a, b] : pairs) {
      double s = 0;
      if (reference) {
        GFXLAB_EXPECTS(s = reference_smooth_union(a, b, k));
      } else {
        GFXLAB_RUNS(s = smooth_union(a, b, k));
      }
      out.push_back({at("smooth_union k " + std::to_string(k), i++ % pairs.size()), s});
    }
  return out;
}

Values kind_values(bool reference) {
  Values out;
  const auto pairs = value_pairs();
  for (const Operation op :
       {Operation::Union, Operation::Intersection, Operation::Difference, Operation::SmoothUnion})
    for (std::size_t i = 0; i < 14; ++i) {
      const auto [a, b] = pairs[i];
      DistanceKind kind = DistanceKind::Exact;
      if (reference) {
        GFXLAB_EXPECTS(kind = reference_distance_kind(op, a, b, 0.3));
      } else {
        GFXLAB_RUNS(kind = distance_kind(op, a, b, 0.3));
      }
      out.push_back({"op " + std::to_string(static_cast<int>(op)) + " " + at("kind (0 exact, 1 bound)", i),
                     static_cast<double>(kind)});
    }
  return out;
}

/// A deep tree: nine primitives, every operation, right-leaning.
CsgTree deep_tree() {
  CsgTree t;
  const std::vector<Vec3> centres = random_points(70, 9, Vec3(-1.0), Vec3(1.0));
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const Vec3 c = centres[i];
    switch (i % 5) {
      case 0:
        t.primitives.push_back(sphere_at(c, 0.5));
        break;
      case 1:
        t.primitives.push_back(box_at(c, Vec3(0.3, 0.4, 0.2)));
        break;
      case 2:
        t.primitives.push_back(torus_at(c, 0.5, 0.15));
        break;
      case 3:
        t.primitives.push_back(capsule_at(c, Vec3(-0.3, 0, 0), Vec3(0.3, 0.3, 0), 0.2));
        break;
      default:
        t.primitives.push_back(plane_of(Vec3(0, 1, 0.2), -1.2));
        break;
    }
  }
  const Operation ops[] = {Operation::Union, Operation::SmoothUnion, Operation::Difference,
                           Operation::Intersection};
  t.nodes.push_back({Operation::Primitive, 8, -1, -1, 0});
  int top = 0;
  for (int i = 7; i >= 0; --i) {
    t.nodes.push_back({Operation::Primitive, i, -1, -1, 0});
    const int leaf = static_cast<int>(t.nodes.size()) - 1;
    t.nodes.push_back({ops[i % 4], -1, leaf, top, 0.25});
    top = static_cast<int>(t.nodes.size()) - 1;
  }
  t.root = top;
  return t;
}

Values tree_values(const CsgTree& tree, std::uint32_t seed, bool reference) {
  Values out;
  const std::vector<Vec3> points = random_points(seed, 60, kLo, kHi);
  for (std::size_t i = 0; i < points.size(); ++i) {
    double d = 0;
    if (reference) {
      GFXLAB_EXPECTS(d = reference_distance(tree, points[i]));
    } else {
      GFXLAB_RUNS(d = tree_distance(tree, tree.root, points[i]));
    }
    out.push_back({at("f", i), d});
  }
  double empty = 1e30;
  GFXLAB_RUNS(if (!reference) empty = tree_distance(CsgTree{}, -1, Vec3(0.0)));
  out.push_back({"empty tree", empty});
  return out;
}

std::vector<Check> csg_checks() {
  std::vector<Check> checks;
  checks.push_back(named_values_check(
      check_header("13.2", 3, "union, intersection and difference at 41 pairs"),
      GFXLAB_RUNS([] { return combine_values(false); }), GFXLAB_EXPECTS(combine_values(true)), kExact));
  checks.push_back(named_values_check(
      check_header("13.2", 3, "smooth union: the blend, |a - b| >= k, k <= 0"),
      GFXLAB_RUNS([] { return smooth_values(false); }), GFXLAB_EXPECTS(smooth_values(true)), kClose));
  checks.push_back(named_values_check(
      check_header("13.2", 3, "exact or only a bound: the rule for each operation"),
      GFXLAB_RUNS([] { return kind_values(false); }), GFXLAB_EXPECTS(kind_values(true)), kExact));
  checks.push_back(
      named_values_check(check_header("13.2", 4, "the tree: the CSG scene at 60 points, and empty"),
                         GFXLAB_RUNS([] { return tree_values(csg_scene(), 80, false); }),
                         GFXLAB_EXPECTS(tree_values(csg_scene(), 80, true)), kClose));
  checks.push_back(named_values_check(
      check_header("13.2", 2, "the tree: nine primitives, every operation", Visibility::Hidden),
      GFXLAB_RUNS([] { return tree_values(deep_tree(), 81, false); }),
      GFXLAB_EXPECTS(tree_values(deep_tree(), 81, true)), kClose));
  return checks;
}

// ---- 13.3: sphere tracing ----------------------------------------------------------------------

/// The march on `rays` over `tree`: t, status and steps each (the steps counted), and how many
/// rays report other steps than were counted.
Values march_values(const CsgTree& tree, const std::vector<Ray>& rays, const MarchSettings& s,
                    bool reference) {
  Values out;
  double misreported = 0, total = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    MarchResult m;
    if (reference) {
      GFXLAB_EXPECTS(m = reference_sphere_trace(
                         [&tree](const Vec3& p) { return reference_distance(tree, p); }, rays[i], s));
    } else {
      GFXLAB_RUNS({
        std::uint64_t count = 0;
        m = sphere_trace(counted_tree(tree, count), rays[i], s);
        if (static_cast<std::uint64_t>(m.steps) != count) ++misreported;
        m.steps = static_cast<int>(count);
      });
    }
    out.push_back({at("t", i), m.t});
    out.push_back({at("status (0 hit, 1 miss, 2 inside, 3 limit)", i), static_cast<double>(m.status)});
    out.push_back({at("evaluations", i), static_cast<double>(m.steps)});
    total += m.steps;
  }
  out.push_back({"evaluations in all", total});
  out.push_back({"rays whose reported steps are not the evaluations counted", misreported});
  return out;
}

Check march_check(const std::string& what, double points, CsgTree tree, std::vector<Ray> rays,
                  MarchSettings s, Visibility visibility = Visibility::Visible) {
  return named_values_check(check_header("13.3", points, what, visibility),
                            GFXLAB_RUNS([tree, rays, s] { return march_values(tree, rays, s, false); }),
                            GFXLAB_EXPECTS(march_values(tree, rays, s, true)), ValueTolerance{1e-9, 1e-9});
}

/// Rays at a single primitive, aimed inside it (no grazing entry): the march's t where it hits
/// (-1 where it does not), against the analytic intersection (-1 for a miss).
Values analytic_values(bool reference) {
  Values out;
  MarchSettings s;
  s.tolerance = 1e-7;
  s.max_steps = 4000;
  const Primitive sphere = sphere_at(Vec3(0.2, 0.1, -0.1), 0.8),
                  box = box_at(Vec3(-0.1, 0.2, 0.1), Vec3(0.5, 0.7, 0.4)),
                  plane = plane_of(Vec3(0.1, 1, 0.2), -0.5);
  const std::pair<const char*, Primitive> cases[] = {{"sphere", sphere}, {"box", box}, {"plane", plane}};
  std::uint32_t seed = 90;
  for (const auto& [name, prim] : cases) {
    const Vec3 reach = prim.shape == Shape::Sphere ? Vec3(0.35)
                       : prim.shape == Shape::Box  ? 0.5 * prim.half_size
                                                   : Vec3(1.0);
    const std::vector<Ray> rays =
        random_rays(seed++, 30, Vec3(0.5, 2.5, 3.0), prim.center - reach, prim.center + reach, 20);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      double t = -1;
      if (reference) {
        GFXLAB_EXPECTS(
            std::optional<double> hit;
            if (prim.shape == Shape::Sphere) hit = analytic_sphere_hit(rays[i], prim.center, prim.radius);
            else if (prim.shape == Shape::Box) hit = analytic_box_hit(rays[i], prim.center, prim.half_size);
            else hit = analytic_plane_hit(rays[i], prim.normal, prim.radius); t = hit ? *hit : -1.0);
      } else {
        GFXLAB_RUNS(std::uint64_t count = 0; const CsgTree tree = single(prim);
                    const MarchResult m = sphere_trace(counted_tree(tree, count), rays[i], s);
                    t = m.status == MarchStatus::Hit ? m.t : -1.0);
      }
      out.push_back({at(std::string(name) + " t", i), t});
    }
  }
  return out;
}

/// Rays from inside the CSG scene's block (away from its hole), every way.
std::vector<Ray> inside_rays() {
  const std::vector<Vec3> from = random_points(95, 8, Vec3(-0.5, 0.1, -0.5), Vec3(-0.2, 0.4, -0.2));
  const std::vector<Vec3> towards = random_points(96, 8, Vec3(-1.0), Vec3(1.0));
  std::vector<Ray> rays;
  for (std::size_t i = 0; i < from.size(); ++i) {
    Ray r;
    r.origin = from[i];
    r.direction = glm::normalize(towards[i] - from[i]);
    r.t_max = 10;
    rays.push_back(r);
  }
  return rays;
}

/// Grazing rays along a plane: they creep and run out of steps.
std::vector<Ray> grazing_rays() {
  std::vector<Ray> rays;
  for (int i = 0; i < 6; ++i) {
    Ray r;
    r.origin = Vec3(-3.0 + 0.1 * i, 1e-3 * (i + 1), 0.2 * i);
    r.direction = glm::normalize(Vec3(1.0, -1e-4, 0.05));
    r.t_max = 50;
    rays.push_back(r);
  }
  return rays;
}

/// The twisted box at safety 1 / L over 300 rays: the rays that cross the surface (found by a dense
/// scan of the function, counting only points clearly inside, f < -1e-3, so a ray that only grazes a
/// corner is not held against the march) and those of them that tunnel (a miss, or a hit past the
/// first crossing). The rule never tunnels. The runner's side scans the student's own function, the
/// grader's the reference's.
Values overstep_values(bool reference) {
  const CsgTree tree = twisted_box(2.5);
  MarchSettings s;
  s.tolerance = 1e-5;
  s.max_steps = 4000;
  // The bound over all the rays cross, their origins included.
  s.safety = 1.0 / lipschitz_bound(tree, Vec3(-3.5), Vec3(3.5));
  double crossing = 0, tunnelled = 0;
  for (const Ray& r :
       random_rays(97, 300, Vec3(0.3, 0.8, 3.0), Vec3(-0.4, -1.0, -0.4), Vec3(0.4, 1.0, 0.4), 8)) {
    double first = -1;
    for (int k = 1; k <= 4000 && first < 0; ++k) {
      const double t = r.t_max * k / 4000.0;
      const Vec3 p = r.origin + t * r.direction;
      double f = 0;
      if (reference) {
        GFXLAB_EXPECTS(f = reference_primitive(tree.primitives[0], p));
      } else {
        GFXLAB_RUNS(f = primitive_distance(tree.primitives[0], p));
      }
      if (f < -1e-3) first = t;
    }
    if (first < 0) continue;
    ++crossing;
    GFXLAB_RUNS(if (!reference) {
      std::uint64_t count = 0;
      const MarchResult m = sphere_trace(counted_tree(tree, count), r, s);
      if (m.status == MarchStatus::Miss || (m.status == MarchStatus::Hit && m.t > first + 0.01)) ++tunnelled;
    });
  }
  return {{"rays that cross the surface", crossing}, {"of them, rays that tunnel through it", tunnelled}};
}

Values shadow_values(std::uint32_t seed, bool reference) {
  const CsgTree tree = csg_scene();
  const std::vector<Vec3> points = random_points(seed, 30, Vec3(-1.5, -0.2, -1.5), Vec3(1.5, 0.0, 1.5));
  const Vec3 to_light = glm::normalize(Vec3(-0.4, 1.0, 0.3));
  Values out;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (const double k : {2.0, 16.0}) {
      double v = 0;
      if (reference) {
        GFXLAB_EXPECTS(
            v = reference_soft_shadow([&tree](const Vec3& p) { return reference_distance(tree, p); },
                                      points[i], to_light, 0.02, 6.0, k, 64));
      } else {
        GFXLAB_RUNS(std::uint64_t count = 0;
                    v = soft_shadow(counted_tree(tree, count), points[i], to_light, 0.02, 6.0, k, 64));
      }
      out.push_back({at("shadow k " + std::to_string(static_cast<int>(k)), i), v});
    }
  return out;
}

std::vector<Check> march_checks() {
  std::vector<Check> checks;
  MarchSettings s;
  checks.push_back(march_check(
      "sphere tracing: the CSG scene, 40 rays (t, status, evaluations)", 5, csg_scene(),
      random_rays(100, 40, Vec3(1.5, 2.0, 3.5), Vec3(-1.2, -0.2, -1.2), Vec3(1.2, 1.4, 1.2), 12), s));
  checks.push_back(named_values_check(
      check_header("13.3", 4, "the sphere, box and plane: t as the analytic hit's, to 1e-5"),
      GFXLAB_RUNS([] { return analytic_values(false); }), GFXLAB_EXPECTS(analytic_values(true)),
      ValueTolerance{1e-5, 0}));
  checks.push_back(march_check("rays starting inside a shape: Inside at t_min, one evaluation", 2,
                               csg_scene(), inside_rays(), s));
  MarchSettings few = s;
  few.max_steps = 40;
  checks.push_back(march_check("grazing rays reach the step limit and stop there", 2,
                               single(plane_of(Vec3(0, 1, 0), 0.0)), grazing_rays(), few));
  checks.push_back(named_values_check(
      check_header("13.3", 3, "a twisted box: safety 1 / L never tunnels (300 rays)"),
      GFXLAB_RUNS([] { return overstep_values(false); }), GFXLAB_EXPECTS(overstep_values(true)), kExact));
  MarchSettings coarse = s;
  coarse.tolerance = 1e-3;
  checks.push_back(march_check(
      "the evaluations counted: a sphere tracer's, no more (a fixed-step search fails)", 3, csg_scene(),
      random_rays(101, 60, Vec3(-2.0, 1.5, 3.0), Vec3(-1.2, -0.2, -1.2), Vec3(1.2, 1.4, 1.2), 12), coarse));
  checks.push_back(
      named_values_check(check_header("13.3", 3, "soft shadows: 30 points of the floor, k 2 and 16"),
                         GFXLAB_RUNS([] { return shadow_values(110, false); }),
                         GFXLAB_EXPECTS(shadow_values(110, true)), ValueTolerance{1e-9, 1e-9}));
  checks.push_back(march_check(
      "sphere tracing: the CSG scene, other rays", 1, csg_scene(),
      random_rays(102, 40, Vec3(-1.5, 2.5, -3.0), Vec3(-1.2, -0.2, -1.2), Vec3(1.2, 1.4, 1.2), 12), s,
      Visibility::Hidden));
  return checks;
}

// ---- 13.4: marching cubes ----------------------------------------------------------------------

/// A mesh's measures and (up to 300 vertices) its vertices, sorted; beyond, their weighted sums.
Values mesh_values(const TriangleMesh& mesh, bool with_geometry = true) {
  const MeshMeasures m = measure_mesh(mesh);
  Values out = {{"vertices", double(m.vertices)},
                {"triangles", double(m.triangles)},
                {"edges in one triangle only (cracks)", double(m.open_edges)},
                {"edges in three or more triangles", double(m.overfull_edges)},
                {"edges two triangles run the same way", double(m.misoriented_edges)},
                {"vertices in no triangle", double(m.unused_vertices)},
                {"Euler characteristic V - E + F", double(m.euler)},
                {"non-finite vertices", double(m.non_finite)}};
  if (!with_geometry) return out;
  out.push_back({"area", m.area});
  out.push_back({"volume", m.volume});
  // Order-free sums of the vertices (their first three power sums): a rule's vertices in any order.
  Vec3 sum(0.0), squares(0.0), cubes(0.0);
  for (const Vec3& v : mesh.vertices) {
    sum += v;
    squares += v * v;
    cubes += v * v * v;
  }
  add_vec(out, "sum of vertices", sum);
  add_vec(out, "sum of squared vertices", squares);
  add_vec(out, "sum of cubed vertices", cubes);
  return out;
}

Values grid_values(bool reference) {
  const CsgTree tree = csg_scene();
  Grid g;
  if (reference) {
    GFXLAB_EXPECTS(g = reference_grid(tree, Vec3(-1.5, -0.5, -1.2), Vec3(1.3, 1.6, 1.4), 9));
  } else {
    GFXLAB_RUNS(std::uint64_t count = 0;
                g = sample_grid(counted_tree(tree, count), Vec3(-1.5, -0.5, -1.2), Vec3(1.3, 1.6, 1.4), 9));
  }
  Values out = {
      {"nx", double(g.nx)}, {"ny", double(g.ny)}, {"nz", double(g.nz)}, {"values", double(g.values.size())}};
  add_vec(out, "origin", g.origin);
  add_vec(out, "spacing", g.spacing);
  for (std::size_t i = 0; i < g.values.size(); i += 7) out.push_back({at("value", i), g.values[i]});
  return out;
}

Values crossing_values(bool reference) {
  const std::vector<Vec3> ends = random_points(120, 24, kLo, kHi);
  const double f[][2] = {{-1, 1},    {0.3, -0.1},  {2, 2},     {-0.5, -0.5}, {0, 1},  {1, 0},
                         {-1e-9, 1}, {5, -1e-300}, {0.2, 0.7}, {-0.7, -0.2}, {1, -1}, {-3, 1}};
  Values out;
  for (std::size_t i = 0; i < 12; ++i) {
    Vec3 p(0.0);
    const Vec3 a = ends[2 * i], b = ends[2 * i + 1];
    const double iso = i == 8 ? 0.5 : 0.0;
    if (reference) {
      GFXLAB_EXPECTS(const double s = f[i][0] == f[i][1]
                                          ? 0.5
                                          : std::clamp((iso - f[i][0]) / (f[i][1] - f[i][0]), 0.0, 1.0);
                     p = a + s * (b - a));
    } else {
      GFXLAB_RUNS(p = edge_crossing(a, b, f[i][0], f[i][1], iso));
    }
    add_vec(out, at("crossing", i), p);
  }
  return out;
}

/// Every sign pattern of a face, the ambiguous ones both ways, as segments.
Values contour_values(bool reference) {
  Values out;
  const double magnitudes[][4] = {{0.5, 0.5, 0.5, 0.5}, {0.9, 0.2, 0.8, 0.3}, {0.2, 0.9, 0.3, 0.8}};
  for (int pattern = 0; pattern < 16; ++pattern)
    for (std::size_t m = 0; m < 3; ++m) {
      std::array<double, 4> v{};
      for (std::size_t k = 0; k < 4; ++k)
        v[k] = ((pattern >> k) & 1 ? -1.0 : 1.0) * magnitudes[m][k] + (m == 0 ? 0 : 0.05);
      std::vector<FaceSegment> segments;
      const double iso = m == 0 ? 0.0 : 0.05;
      if (reference) {
        GFXLAB_EXPECTS(segments = reference_face_contour(v, iso));
      } else {
        GFXLAB_RUNS(segments = face_contour(v, iso));
      }
      const std::string name = "pattern " + std::to_string(pattern) + " magnitudes " + std::to_string(m);
      out.push_back({name + " segments", double(segments.size())});
      for (std::size_t s = 0; s < segments.size() && s < 2; ++s) {
        out.push_back({at(name + " from", s), double(segments[s].from)});
        out.push_back({at(name + " to", s), double(segments[s].to)});
      }
    }
  return out;
}

/// Every configuration of one cube (n = 2) or of two cubes sharing a face (long_x), meshed: the
/// totals of the measures over all of them.
Values configuration_values(bool pairs, std::uint32_t seed, bool reference) {
  Values out;
  double vertices = 0, triangles = 0, open = 0, overfull = 0, misoriented = 0, euler_off = 0;
  const std::uint32_t count = pairs ? 4096u : 256u;
  for (std::uint32_t bits = 0; bits < count; ++bits) {
    const Grid g = configuration_grid(bits, 2, seed + bits, pairs);
    TriangleMesh mesh;
    if (reference) {
      GFXLAB_EXPECTS(mesh = reference_marching_cubes(g, 0.0));
    } else {
      GFXLAB_RUNS(mesh = marching_cubes(g, 0.0));
    }
    const MeshMeasures m = measure_mesh(mesh);
    vertices += double(m.vertices);
    triangles += double(m.triangles);
    open += double(m.open_edges);
    overfull += double(m.overfull_edges);
    misoriented += double(m.misoriented_edges);
    if (bits == 0) continue;
    // Each closed piece has an even Euler characteristic; never odd.
    if (m.euler % 2 != 0) ++euler_off;
  }
  out = {{"vertices in all", vertices},
         {"triangles in all", triangles},
         {"edges in one triangle only (cracks)", open},
         {"edges in three or more triangles", overfull},
         {"edges two triangles run the same way", misoriented},
         {"meshes of odd Euler characteristic", euler_off}};
  if (reference) {
    // Closed and consistent by the rule: the grader expects no cracks whatever the counts.
    out[2].second = out[3].second = out[4].second = out[5].second = 0;
  }
  return out;
}

Values surface_values(const CsgTree& tree, const Vec3& lo, const Vec3& hi, int n, bool reference) {
  TriangleMesh mesh;
  if (reference) {
    GFXLAB_EXPECTS(mesh = reference_marching_cubes(reference_grid(tree, lo, hi, n), 0.0));
  } else {
    GFXLAB_RUNS(std::uint64_t count = 0;
                mesh = marching_cubes(sample_grid(counted_tree(tree, count), lo, hi, n), 0.0));
  }
  return mesh_values(mesh);
}

Check surface_check(const std::string& what, double points, CsgTree tree, Vec3 lo, Vec3 hi, int n,
                    Visibility visibility = Visibility::Visible) {
  return named_values_check(check_header("13.4", points, what, visibility),
                            GFXLAB_RUNS([tree, lo, hi, n] { return surface_values(tree, lo, hi, n, false); }),
                            GFXLAB_EXPECTS(surface_values(tree, lo, hi, n, true)),
                            ValueTolerance{1e-9, 1e-9});
}

/// A grid whose samples are often exactly the iso-level: the sphere's squared radius on integers.
Values exact_iso_values(bool reference) {
  Grid g;
  g.nx = g.ny = g.nz = 9;
  g.origin = Vec3(-4.0);
  for (int z = -4; z <= 4; ++z)
    for (int y = -4; y <= 4; ++y)
      for (int x = -4; x <= 4; ++x) g.values.push_back(double(x * x + y * y + z * z));
  TriangleMesh mesh;
  if (reference) {
    GFXLAB_EXPECTS(mesh = reference_marching_cubes(g, 9.0));
  } else {
    GFXLAB_RUNS(mesh = marching_cubes(g, 9.0));
  }
  return mesh_values(mesh);
}

std::vector<Check> marching_checks() {
  std::vector<Check> checks;
  checks.push_back(named_values_check(check_header("13.4", 2, "sample_grid: 9^3 samples of the CSG scene"),
                                      GFXLAB_RUNS([] { return grid_values(false); }),
                                      GFXLAB_EXPECTS(grid_values(true)), kClose));
  checks.push_back(named_values_check(
      check_header("13.4", 2, "edge_crossing: 12 edges, the clamp, equal values"),
      GFXLAB_RUNS([] { return crossing_values(false); }), GFXLAB_EXPECTS(crossing_values(true)), kClose));
  checks.push_back(named_values_check(
      check_header("13.4", 4, "face_contour: all 16 sign patterns, the ambiguous ones both ways"),
      GFXLAB_RUNS([] { return contour_values(false); }), GFXLAB_EXPECTS(contour_values(true)), kExact));
  checks.push_back(named_values_check(
      check_header("13.4", 4.5, "every cube configuration (256): closed, consistently wound"),
      GFXLAB_RUNS([] { return configuration_values(false, 130, false); }),
      GFXLAB_EXPECTS(configuration_values(false, 130, true)), kExact));
  checks.push_back(
      named_values_check(check_header("13.4", 4.5, "every pair of cubes sharing a face (4096): no crack"),
                         GFXLAB_RUNS([] { return configuration_values(true, 130, false); }),
                         GFXLAB_EXPECTS(configuration_values(true, 130, true)), kExact));
  checks.push_back(named_values_check(
      check_header("13.4", 1, "every pair of cubes sharing a face, other magnitudes", Visibility::Hidden),
      GFXLAB_RUNS([] { return configuration_values(true, 9001, false); }),
      GFXLAB_EXPECTS(configuration_values(true, 9001, true)), kExact));
  checks.push_back(surface_check("a sphere at 24^3: the stated vertices and triangles, Euler 2, closed", 3,
                                 single(sphere_at(Vec3(0.05, -0.03, 0.02), 1.0)), Vec3(-1.3), Vec3(1.3), 24));
  checks.push_back(surface_check("a torus at 32^3: Euler 0, closed", 2, single(torus_at(Vec3(0.0), 1.0, 0.4)),
                                 Vec3(-1.6), Vec3(1.6), 32));
  checks.push_back(surface_check("a sphere at 64^3: area and volume as the rule's", 2,
                                 single(sphere_at(Vec3(0.0), 1.0)), Vec3(-1.2), Vec3(1.2), 64));
  checks.push_back(named_values_check(check_header("13.4", 2, "the iso-level exactly a sample value"),
                                      GFXLAB_RUNS([] { return exact_iso_values(false); }),
                                      GFXLAB_EXPECTS(exact_iso_values(true)), kClose));
  checks.push_back(surface_check("the CSG scene at 20^3", 2, csg_scene(), Vec3(-1.6, -0.5, -1.6),
                                 Vec3(1.6, 1.6, 1.6), 20, Visibility::Hidden));
  return checks;
}

// ---- 13.5: the GL version ----------------------------------------------------------------------

std::vector<Ray> gl_probes(std::uint32_t seed = 140) {
  std::vector<Ray> probes;
  const std::vector<Vec3> points = random_points(seed, 120, Vec3(-1.6, -0.3, -1.6), Vec3(1.6, 1.6, 1.6));
  const std::vector<Ray> rays =
      random_rays(141, 120, Vec3(1.5, 2.0, 3.5), Vec3(-1.0, 0.0, -1.0), Vec3(1.0, 1.2, 1.0), 12);
  for (std::size_t i = 0; i < points.size(); ++i) {
    Ray p = rays[i];
    p.origin = points[i];
    p.direction = i % 2 ? rays[i].direction : glm::normalize(Vec3(-0.4, 1.0, 0.3));
    p.t_min = 0.02;
    p.t_max = 6;
    probes.push_back(p);
  }
  return probes;
}

std::vector<Ray> gl_march_probes() {
  return random_rays(142, 64, Vec3(1.5, 2.0, 3.5), Vec3(-0.8, 0.0, -0.8), Vec3(0.8, 1.0, 0.8), 12);
}

enum class GlPart { Distances, OtherDistances, Marches, Counts, GradientsAndShadows };

Values gl_values(GlPart part, const std::vector<double>& d, const std::vector<Vec3>& g,
                 const std::vector<double>& shadow, const std::vector<MarchResult>& m) {
  Values out;
  if (part == GlPart::Distances || part == GlPart::OtherDistances)
    for (std::size_t i = 0; i < d.size(); ++i) out.push_back({at("f", i), d[i]});
  if (part == GlPart::GradientsAndShadows) {
    for (std::size_t i = 0; i < g.size(); ++i) add_vec(out, at("gradient", i), g[i]);
    for (std::size_t i = 0; i < shadow.size(); ++i) out.push_back({at("shadow", i), shadow[i]});
  }
  if (part == GlPart::Marches)
    for (std::size_t i = 0; i < m.size(); ++i) {
      out.push_back({at("t", i), m[i].status == MarchStatus::Hit ? m[i].t : -1.0});
      out.push_back({at("hit", i), m[i].status == MarchStatus::Hit ? 1.0 : 0.0});
    }
  if (part == GlPart::Counts) {
    double total = 0;
    for (const MarchResult& r : m) total += r.steps;
    out.push_back({"evaluations counted in all (to 10%)", total});
  }
  return out;
}

ImplicitSettings gl_settings() {
  ImplicitSettings s;
  s.march.tolerance = 1e-4;
  s.march.max_steps = 512;
  return s;
}

Check gl_check(const std::string& what, double points, GlPart part,
               [[maybe_unused]] const std::string& module_folder, ValueTolerance tolerance,
               Visibility visibility = Visibility::Visible) {
  return named_values_check(
      check_header("13.5", points, what, visibility), "gl",
      GFXLAB_RUNS([part, module_folder](ProduceContext& context) {
        const std::vector<Ray> probes = part == GlPart::Marches || part == GlPart::Counts
                                            ? gl_march_probes()
                                            : gl_probes(part == GlPart::OtherDistances ? 150 : 140);
        const std::vector<ProbeResult> r =
            probe_gl(csg_scene(), gl_settings(), probes, context.gl(), module_folder);
        std::vector<double> d, shadow;
        std::vector<Vec3> g;
        std::vector<MarchResult> m;
        for (const ProbeResult& p : r) {
          d.push_back(p.distance);
          shadow.push_back(p.shadow);
          g.push_back(Vec3(p.gradient));
          m.push_back({static_cast<MarchStatus>(static_cast<int>(std::lround(p.march.z))), p.march.x,
                       static_cast<int>(p.march.w)});
        }
        return gl_values(part, d, g, shadow, m);
      }),
      GFXLAB_EXPECTS([part] {
        const CsgTree tree = csg_scene();
        const ImplicitSettings s = gl_settings();
        const auto f = [&tree](const Vec3& p) { return reference_distance(tree, p); };
        const std::vector<Ray> probes = part == GlPart::Marches || part == GlPart::Counts
                                            ? gl_march_probes()
                                            : gl_probes(part == GlPart::OtherDistances ? 150 : 140);
        std::vector<double> d, shadow;
        std::vector<Vec3> g;
        std::vector<MarchResult> m;
        for (const Ray& p : probes) {
          d.push_back(f(p.origin));
          shadow.push_back(reference_soft_shadow(f, p.origin, p.direction, s.shadow_t_min, p.t_max,
                                                 s.shadow_k, s.shadow_steps));
          Vec3 grad(0.0);
          for (int k = 0; k < 3; ++k) {
            Vec3 step(0.0);
            step[k] = s.gradient_h;
            grad[k] = (f(p.origin + step) - f(p.origin - step)) / (2 * s.gradient_h);
          }
          g.push_back(grad);
          m.push_back(reference_sphere_trace(f, p, s.march));
        }
        return gl_values(part, d, g, shadow, m);
      }()),
      tolerance);
}

std::vector<Check> gl_checks(const std::string& folder) {
  return {gl_check("GL version: the CSG scene's values at 120 points within 2e-5", 2.5, GlPart::Distances,
                   folder, ValueTolerance{2e-5, 0}),
          gl_check("GL version: the CSG scene's values at other points", 0.5, GlPart::OtherDistances, folder,
                   ValueTolerance{2e-5, 0}, Visibility::Hidden),
          gl_check("GL version: 64 marches, hit or miss, t within 2e-3", 3, GlPart::Marches, folder,
                   ValueTolerance{2e-3, 0}),
          gl_check("GL version: the evaluations counted, a sphere tracer's (to 10%)", 1, GlPart::Counts,
                   folder, ValueTolerance{0, 0.1}),
          gl_check("GL version: gradients and soft shadows at 120 points", 3, GlPart::GradientsAndShadows,
                   folder, ValueTolerance{0.05, 0})};
}

// ---- images ------------------------------------------------------------------------------------

ImageCheckTable image_table(const std::string& folder) {
  return {scenes_folder(folder),
          {2, 0.002},
          {3, 0.01},
          {
              {"13.3", 2, "the CSG scene, soft shadows (cpu)", "cpu", "csg", {}, "csg-cpu"},
              {"13.4",
               1,
               "marching cubes: the mesh drawn (cpu)",
               "cpu",
               "marching",
               {"method=marching_cubes"},
               "marching-cpu"},
              {"13.5", 2.5, "the CSG scene, soft shadows (gl)", "gl", "csg", {}, "csg-gl"},
              {"13.5", 2.5, "a twisted box at the safe step (gl)", "gl", "twisted", {}, "twisted-gl"},
          }};
}

std::vector<Check> all_checks(const std::string& folder) {
  std::vector<Check> checks = distance_checks();
  append(checks, csg_checks());
  append(checks, march_checks());
  append(checks, marching_checks());
  append(checks, gl_checks(folder));
  append(checks, image_checks(image_table(folder)));
  return in_task_order(std::move(checks));
}

}  // namespace

}  // namespace gfxlab::implicit

namespace gfxlab {

std::vector<Check> implicit_checks(const ModuleName& name) {
  return implicit::all_checks(name.folder());
}

}  // namespace gfxlab
