// Module 13's cases and mesh measures (see cases.h).
#include "modules/13_implicit/cases.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include "core/paths.h"

namespace gfxlab::implicit {

CsgTree single(const Primitive& primitive) {
  CsgTree tree;
  tree.primitives = {primitive};
  tree.nodes = {{Operation::Primitive, 0, -1, -1, 0.0}};
  tree.root = 0;
  return tree;
}

Primitive sphere_at(const Vec3& center, double radius) {
  Primitive p;
  p.shape = Shape::Sphere;
  p.center = center;
  p.radius = radius;
  return p;
}

Primitive box_at(const Vec3& center, const Vec3& half_size) {
  Primitive p;
  p.shape = Shape::Box;
  p.center = center;
  p.half_size = half_size;
  return p;
}

Primitive torus_at(const Vec3& center, double major, double minor) {
  Primitive p;
  p.shape = Shape::Torus;
  p.center = center;
  p.radius = major;
  p.minor = minor;
  return p;
}

Primitive plane_of(const Vec3& normal, double offset) {
  Primitive p;
  p.shape = Shape::Plane;
  p.normal = glm::normalize(normal);
  p.radius = offset;
  return p;
}

Primitive capsule_at(const Vec3& center, const Vec3& a, const Vec3& b, double radius) {
  Primitive p;
  p.shape = Shape::Capsule;
  p.center = center;
  p.end_a = a;
  p.end_b = b;
  p.radius = radius;
  return p;
}

CsgTree csg_scene() {
  CsgTree t;
  t.primitives = {box_at(Vec3(0, 0.6, 0), Vec3(0.6)), sphere_at(Vec3(0.3, 0.9, 0.3), 0.55),
                  capsule_at(Vec3(0, 0.6, 0), Vec3(-1.1, -0.3, 0), Vec3(-0.4, 0.9, 0.5), 0.25),
                  plane_of(Vec3(0, 1, 0), -0.2)};
  t.nodes = {{Operation::Primitive, 0, -1, -1, 0},    {Operation::Primitive, 1, -1, -1, 0},
             {Operation::Difference, -1, 0, 1, 0},    {Operation::Primitive, 2, -1, -1, 0},
             {Operation::SmoothUnion, -1, 2, 3, 0.3}, {Operation::Primitive, 3, -1, -1, 0},
             {Operation::Union, -1, 4, 5, 0}};
  t.root = 6;
  return t;
}

CsgTree twisted_box(double rate) {
  Primitive p = box_at(Vec3(0.0), Vec3(0.35, 1.0, 0.35));
  p.twist = rate;
  return single(p);
}

CsgTree displaced_sphere(double amplitude, double frequency) {
  Primitive p = sphere_at(Vec3(0.0), 0.8);
  p.displace = amplitude;
  p.frequency = frequency;
  return single(p);
}

std::vector<Vec3> random_points(std::uint32_t seed, int count, const Vec3& lo, const Vec3& hi) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec3> out;
  for (int i = 0; i < count; ++i) {
    const double x = unit(rng);
    const double y = unit(rng);
    const double z = unit(rng);
    out.push_back(lo + Vec3(x, y, z) * (hi - lo));
  }
  return out;
}

std::vector<Ray> random_rays(std::uint32_t seed, int count, const Vec3& eye, const Vec3& lo, const Vec3& hi,
                             double t_max) {
  const std::vector<Vec3> from = random_points(seed, count, eye - Vec3(0.3), eye + Vec3(0.3));
  const std::vector<Vec3> to = random_points(seed + 1, count, lo, hi);
  std::vector<Ray> rays;
  for (int i = 0; i < count; ++i) {
    Ray r;
    r.origin = from[static_cast<std::size_t>(i)];
    r.direction = glm::normalize(to[static_cast<std::size_t>(i)] - r.origin);
    r.t_min = 0;
    r.t_max = t_max;
    rays.push_back(r);
  }
  return rays;
}

Grid configuration_grid(std::uint32_t inside_bits, int n, std::uint32_t seed, bool long_x) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> magnitude(0.1, 1.0);
  Grid g;
  g.nx = (long_x ? n + 1 : n) + 2;
  g.ny = g.nz = n + 2;
  g.values.assign(static_cast<std::size_t>(g.nx * g.ny * g.nz), 1.0);
  int bit = 0;
  for (int z = 1; z + 1 < g.nz; ++z)
    for (int y = 1; y + 1 < g.ny; ++y)
      for (int x = 1; x + 1 < g.nx; ++x, ++bit) {
        const double m = magnitude(rng);
        g.values[static_cast<std::size_t>(x + g.nx * (y + g.ny * z))] = (inside_bits >> bit) & 1u ? -m : m;
      }
  return g;
}

MeshMeasures measure_mesh(const TriangleMesh& mesh) {
  MeshMeasures m;
  m.vertices = mesh.vertices.size();
  m.triangles = mesh.triangles.size();
  std::map<std::pair<int, int>, std::pair<int, int>>
      edges;  // (low, high) -> (uses low->high, uses high->low)
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const std::array<int, 3>& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      if (a < 0 || b < 0 || a >= static_cast<int>(m.vertices) || b >= static_cast<int>(m.vertices)) continue;
      used[static_cast<std::size_t>(a)] = true;
      auto& e = edges[{std::min(a, b), std::max(a, b)}];
      (a < b ? e.first : e.second) += 1;
    }
    if (t[0] < 0 || t[1] < 0 || t[2] < 0 || t[0] >= static_cast<int>(m.vertices) ||
        t[1] >= static_cast<int>(m.vertices) || t[2] >= static_cast<int>(m.vertices))
      continue;
    const Vec3 a = mesh.vertices[static_cast<std::size_t>(t[0])],
               b = mesh.vertices[static_cast<std::size_t>(t[1])],
               c = mesh.vertices[static_cast<std::size_t>(t[2])];
    m.area += glm::length(glm::cross(b - a, c - a)) / 2.0;
    m.volume += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  m.edges = edges.size();
  for (const auto& [key, uses] : edges) {
    const int total = uses.first + uses.second;
    if (total == 1) ++m.open_edges;
    if (total > 2) ++m.overfull_edges;
    if (total == 2 && uses.first != 1) ++m.misoriented_edges;
  }
  std::map<std::array<double, 3>, int> positions;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vec3& p = mesh.vertices[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) ++m.non_finite;
    if (!used[v]) ++m.unused_vertices;
    if (!positions.emplace(std::array<double, 3>{p.x, p.y, p.z}, 1).second) ++m.repeated_vertices;
  }
  m.euler = static_cast<long>(m.vertices) - static_cast<long>(m.edges) + static_cast<long>(m.triangles);
  return m;
}

}  // namespace gfxlab::implicit

namespace gfxlab::implicit {

AnchorMesh lewiner_anchor(const Grid& grid, double iso, int runs) {
  const std::filesystem::path raw =
      std::filesystem::temp_directory_path() / ("gfxlab-anchor-" + std::to_string(::getpid()) + ".raw");
  {
    std::ofstream out(raw, std::ios::binary);
    out.write(reinterpret_cast<const char*>(grid.values.data()),
              static_cast<std::streamsize>(grid.values.size() * sizeof(double)));
    if (!out) throw std::runtime_error("cannot write " + raw.string());
  }
  char spacing[160];
  std::snprintf(spacing, sizeof spacing, "%.17g %.17g %.17g %.17g", grid.spacing.x, grid.spacing.y,
                grid.spacing.z, iso);
  // Debian's own python3 (its python3-skimage is installed for it), not another one first on PATH.
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string command = python + " " + (project_root() / "bench/marching_cubes_anchor.py").string() +
                              " " + raw.string() + " " + std::to_string(grid.nx) + " " +
                              std::to_string(grid.ny) + " " + std::to_string(grid.nz) + " " + spacing + " " +
                              std::to_string(runs) + " 2>&1";
  std::string text;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[512];
    while (std::fgets(buffer, sizeof buffer, pipe)) text += buffer;
    const int status = pclose(pipe);
    std::filesystem::remove(raw);
    if (status != 0)
      throw std::runtime_error("the anchor (python3 with scikit-image, Debian's python3-skimage) failed: " +
                               text);
  } else {
    std::filesystem::remove(raw);
    throw std::runtime_error("cannot run " + command);
  }
  const nlohmann::json j = nlohmann::json::parse(text);
  AnchorMesh out;
  out.ms = j["ms"];
  out.vertices = j["vertices"];
  out.triangles = j["triangles"];
  out.edge_vertices = j["edge_vertices"];
  out.cube_vertices = j["cube_vertices"];
  out.area = j["area"];
  return out;
}

std::size_t crossed_edges(const Grid& g, double iso) {
  std::size_t count = 0;
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const bool in = g.at(x, y, z) < iso;
        if (x + 1 < g.nx && in != (g.at(x + 1, y, z) < iso)) ++count;
        if (y + 1 < g.ny && in != (g.at(x, y + 1, z) < iso)) ++count;
        if (z + 1 < g.nz && in != (g.at(x, y, z + 1) < iso)) ++count;
      }
  return count;
}

std::pair<std::size_t, std::size_t> edge_and_cube_vertices(const TriangleMesh& mesh, const Grid& grid) {
  std::size_t on_edge = 0;
  for (const Vec3& v : mesh.vertices) {
    int on_lines = 0;
    for (int k = 0; k < 3; ++k) {
      const double u = (v[k] - grid.origin[k]) / grid.spacing[k];
      if (std::abs(u - std::round(u)) < 1e-9) ++on_lines;
    }
    if (on_lines >= 2) ++on_edge;
  }
  return {on_edge, mesh.vertices.size() - on_edge};
}

}  // namespace gfxlab::implicit
