#include "scene/shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "core/errors.h"

namespace gfxlab {
namespace {

// ---- argument checks --------------------------------------------------------------------------------

void require_positive(float value, const char* shape, const char* argument) {
  if (!(value > 0.0f) || !std::isfinite(value)) {
    throw InputError(std::string(shape) + ": " + argument + " must be positive and finite, got " +
                     std::to_string(value));
  }
}

void require_at_least(int value, int minimum, const char* shape, const char* argument) {
  if (value < minimum) {
    throw InputError(std::string(shape) + ": " + argument + " must be at least " + std::to_string(minimum) +
                     ", got " + std::to_string(value));
  }
}

void require_vertex_budget(long long vertex_count, const char* shape) {
  if (vertex_count > kMaxShapeVertices) {
    throw InputError(std::string(shape) + ": " + std::to_string(vertex_count) +
                     " vertices requested, more than " + std::to_string(kMaxShapeVertices));
  }
}

// ---- shared pieces ------------------------------------------------------------------------------------

constexpr float kTwoPi = glm::two_pi<float>();
constexpr float kPi = glm::pi<float>();

float ratio(int numerator, int denominator) {
  return static_cast<float>(numerator) / static_cast<float>(denominator);
}

std::uint32_t add_vertex(Mesh& mesh, glm::vec3 position, glm::vec3 normal, glm::vec2 uv) {
  mesh.positions.push_back(position);
  mesh.normals.push_back(normal);
  mesh.uvs.push_back(uv);
  return static_cast<std::uint32_t>(mesh.positions.size() - 1);
}

void add_triangle(Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// The point of a parametric surface at grid column c and row r: its position and unit normal.
struct SurfacePoint {
  glm::vec3 position;
  glm::vec3 normal;
};

// A (columns + 1) x (rows + 1) grid of vertices at u = c / columns, v = r / rows, two triangles per cell.
// The triangles are CCW in the (u, v) plane, which is CCW seen from the normal's side when
// d(position)/du x d(position)/dv points along the normal.
Mesh make_grid(int columns, int rows, const std::function<SurfacePoint(int c, int r)>& surface) {
  Mesh mesh;
  const auto width = static_cast<std::uint32_t>(columns + 1);
  for (int r = 0; r <= rows; ++r) {
    for (int c = 0; c <= columns; ++c) {
      const SurfacePoint p = surface(c, r);
      add_vertex(mesh, p.position, p.normal, glm::vec2(ratio(c, columns), ratio(r, rows)));
    }
  }
  for (std::uint32_t r = 0; r < static_cast<std::uint32_t>(rows); ++r) {
    for (std::uint32_t c = 0; c < static_cast<std::uint32_t>(columns); ++c) {
      const std::uint32_t v00 = r * width + c, v10 = v00 + 1, v01 = v00 + width, v11 = v01 + 1;
      add_triangle(mesh, v00, v10, v11);
      add_triangle(mesh, v00, v11, v01);
    }
  }
  return mesh;
}

// The unit vector at a latitude and longitude (radians): +Y is north, longitude 0 is +X and grows towards
// -Z, so that east x north = outward and uv triangles CCW are CCW from outside.
glm::vec3 direction_at(float latitude, float longitude) {
  return glm::vec3(std::cos(latitude) * std::cos(longitude), std::sin(latitude),
                   -std::cos(latitude) * std::sin(longitude));
}

}  // namespace

Mesh make_plane(float size, int subdivisions) {
  require_positive(size, "plane", "size");
  require_at_least(subdivisions, 1, "plane", "subdivisions");
  require_vertex_budget((subdivisions + 1LL) * (subdivisions + 1LL), "plane");
  // u runs along +X and v along -Z: +X x -Z = +Y, the normal.
  return make_grid(subdivisions, subdivisions, [&](int c, int r) {
    const float x = size * (ratio(c, subdivisions) - 0.5f);
    const float z = size * (0.5f - ratio(r, subdivisions));
    return SurfacePoint{glm::vec3(x, 0.0f, z), glm::vec3(0.0f, 1.0f, 0.0f)};
  });
}

Mesh make_cube(float size) {
  require_positive(size, "cube", "size");
  struct Face {
    glm::vec3 normal, u_axis, v_axis;  // u_axis x v_axis = normal
  };
  const std::array<Face, 6> faces{{
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
      {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
      {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
      {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  }};
  const float half = 0.5f * size;
  Mesh mesh;
  for (const Face& f : faces) {
    const glm::vec3 centre = half * f.normal, u = half * f.u_axis, v = half * f.v_axis;
    const std::uint32_t a = add_vertex(mesh, centre - u - v, f.normal, {0, 0});
    const std::uint32_t b = add_vertex(mesh, centre + u - v, f.normal, {1, 0});
    const std::uint32_t c = add_vertex(mesh, centre + u + v, f.normal, {1, 1});
    const std::uint32_t d = add_vertex(mesh, centre - u + v, f.normal, {0, 1});
    add_triangle(mesh, a, b, c);
    add_triangle(mesh, a, c, d);
  }
  return mesh;
}

Mesh make_uv_sphere(float radius, int slices, int stacks) {
  require_positive(radius, "uv sphere", "radius");
  require_at_least(slices, 3, "uv sphere", "slices");
  require_at_least(stacks, 2, "uv sphere", "stacks");
  require_vertex_budget((stacks - 1LL) * (slices + 1LL) + 2LL * slices, "uv sphere");

  Mesh mesh;
  // Rings of latitude 1 .. stacks-1 from the north, slices + 1 vertices each (u = 0 and u = 1 both).
  const auto ring_size = static_cast<std::uint32_t>(slices + 1);
  for (int i = 1; i < stacks; ++i) {
    const float latitude = kPi * (0.5f - ratio(i, stacks));
    for (int j = 0; j <= slices; ++j) {
      const glm::vec3 n = direction_at(latitude, kTwoPi * ratio(j % slices, slices));
      add_vertex(mesh, radius * n, n, glm::vec2(ratio(j, slices), 1.0f - ratio(i, stacks)));
    }
  }
  const auto ring_vertex = [&](int i, int j) {
    return static_cast<std::uint32_t>(i - 1) * ring_size + static_cast<std::uint32_t>(j);
  };
  for (int i = 1; i + 1 < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = ring_vertex(i, j), b = ring_vertex(i + 1, j);
      const std::uint32_t c = ring_vertex(i + 1, j + 1), d = ring_vertex(i, j + 1);
      add_triangle(mesh, a, b, c);
      add_triangle(mesh, a, c, d);
    }
  }
  // Each pole has a vertex per slice, at the middle of the slice's u range, so each pole triangle
  // samples the texture column it covers.
  const glm::vec3 north(0, 1, 0), south(0, -1, 0);
  for (int j = 0; j < slices; ++j) {
    const float u = (static_cast<float>(j) + 0.5f) / static_cast<float>(slices);
    const std::uint32_t top = add_vertex(mesh, radius * north, north, glm::vec2(u, 1.0f));
    add_triangle(mesh, top, ring_vertex(1, j), ring_vertex(1, j + 1));
    const std::uint32_t bottom = add_vertex(mesh, radius * south, south, glm::vec2(u, 0.0f));
    add_triangle(mesh, ring_vertex(stacks - 1, j), bottom, ring_vertex(stacks - 1, j + 1));
  }
  return mesh;
}

namespace {

// The icosphere before uvs: unit directions, and which of them lie on the u = 0 seam meridian.
struct Geodesic {
  std::vector<glm::vec3> directions;
  std::vector<bool> on_seam;  // on the half meridian through +X, poles included
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

// The icosahedron standing on its north pole (vertex 0; the south pole is vertex 1): an upper ring of five
// vertices at latitude atan(1/2) from longitude 0, a lower ring at -atan(1/2) offset by 36 degrees. The two
// faces below upper[0] straddle the seam meridian; they are halved along it at the midpoint of
// lower[4]-lower[0], so that the seam runs on edges: north - upper[0] - midpoint - south.
Geodesic base_icosahedron() {
  Geodesic g;
  const float ring_latitude = std::atan(0.5f);
  const float step = kTwoPi / 5.0f;
  g.directions = {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0)};
  for (int k = 0; k < 5; ++k) {
    g.directions.push_back(direction_at(ring_latitude, step * static_cast<float>(k)));
  }
  for (int k = 0; k < 5; ++k) {
    g.directions.push_back(direction_at(-ring_latitude, step * (static_cast<float>(k) + 0.5f)));
  }
  const std::uint32_t north = 0, south = 1;
  const auto upper = [](int k) { return static_cast<std::uint32_t>(2 + (k % 5)); };
  const auto lower = [](int k) { return static_cast<std::uint32_t>(7 + (k % 5)); };
  g.directions.push_back(glm::normalize(g.directions[lower(4)] + g.directions[lower(0)]));
  const std::uint32_t seam_middle = 12;
  g.on_seam.assign(g.directions.size(), false);
  g.on_seam[north] = g.on_seam[south] = g.on_seam[upper(0)] = g.on_seam[seam_middle] = true;

  for (int k = 0; k < 5; ++k) {
    g.triangles.push_back({north, upper(k), upper(k + 1)});
    g.triangles.push_back({upper(k), lower(k), upper(k + 1)});
    if (k == 4) break;  // the next two faces of k = 4 straddle the seam
    g.triangles.push_back({lower(k), lower(k + 1), upper(k + 1)});
    g.triangles.push_back({lower(k), south, lower(k + 1)});
  }
  // (lower[4], lower[0], upper[0]) and (lower[4], south, lower[0]), halved along the seam.
  g.triangles.push_back({lower(4), seam_middle, upper(0)});
  g.triangles.push_back({seam_middle, lower(0), upper(0)});
  g.triangles.push_back({lower(4), south, seam_middle});
  g.triangles.push_back({seam_middle, south, lower(0)});
  return g;
}

// Splits every triangle into four at its edge midpoints, pushed onto the unit sphere. A midpoint of two
// seam vertices is on the seam too.
void subdivide(Geodesic& g) {
  std::unordered_map<std::uint64_t, std::uint32_t> midpoint_of_edge;
  const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
    const auto [it, is_new] =
        midpoint_of_edge.try_emplace(key, static_cast<std::uint32_t>(g.directions.size()));
    if (is_new) {
      g.directions.push_back(glm::normalize(g.directions[a] + g.directions[b]));
      g.on_seam.push_back(g.on_seam[a] && g.on_seam[b]);
    }
    return it->second;
  };
  std::vector<std::array<std::uint32_t, 3>> finer;
  finer.reserve(4 * g.triangles.size());
  for (const auto& [a, b, c] : g.triangles) {
    const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    finer.push_back({a, ab, ca});
    finer.push_back({ab, b, bc});
    finer.push_back({ca, bc, c});
    finer.push_back({ab, bc, ca});
  }
  g.triangles = std::move(finer);
}

}  // namespace

Mesh make_icosphere(float radius, int subdivisions) {
  require_positive(radius, "icosphere", "radius");
  require_at_least(subdivisions, 0, "icosphere", "subdivisions");
  require_vertex_budget(subdivisions > 12
                            ? kMaxShapeVertices + 1
                            : 11LL * (1LL << (2 * subdivisions)) + 3LL * (1LL << subdivisions) + 10,
                        "icosphere");
  Geodesic g = base_icosahedron();
  for (int s = 0; s < subdivisions; ++s) subdivide(g);

  // Spherical uvs: u = longitude / 2 pi, v = latitude / pi + 1/2. A vertex on the seam is u = 0 for the
  // triangles east of it and gets a copy with u = 1 for those west of it (whose other corners have u > 1/2).
  // A pole gets a copy per triangle, at the mean u of the triangle's other two corners.
  Mesh mesh;
  const auto uv_of = [&](std::uint32_t i) {
    const glm::vec3 d = g.directions[i];
    float longitude = g.on_seam[i] ? 0.0f : std::atan2(-d.z, d.x);
    if (longitude < 0.0f) longitude += kTwoPi;
    const float latitude = std::asin(glm::clamp(d.y, -1.0f, 1.0f));
    return glm::vec2(longitude / kTwoPi, latitude / kPi + 0.5f);
  };
  const auto is_pole = [](std::uint32_t i) { return i < 2; };
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> east_copy(g.directions.size(), kNone), west_copy(g.directions.size(), kNone);
  const auto vertex = [&](std::uint32_t i, bool west) {
    const bool seam_copy = west && g.on_seam[i];
    std::uint32_t& copy = seam_copy ? west_copy[i] : east_copy[i];
    if (copy == kNone) {
      glm::vec2 uv = uv_of(i);
      if (seam_copy) uv.x = 1.0f;
      copy = add_vertex(mesh, radius * g.directions[i], g.directions[i], uv);
    }
    return copy;
  };
  for (const auto& corners : g.triangles) {
    bool west = false;
    for (std::uint32_t i : corners) west = west || (!g.on_seam[i] && uv_of(i).x > 0.5f);
    std::array<std::uint32_t, 3> out{};
    int pole_corner = -1;
    for (int k = 0; k < 3; ++k) {
      if (is_pole(corners[k])) {
        pole_corner = k;
      } else {
        out[k] = vertex(corners[k], west);
      }
    }
    if (pole_corner >= 0) {
      const auto k = static_cast<std::size_t>(pole_corner);
      const std::uint32_t pole = corners[k];
      const float u = 0.5f * (mesh.uvs[out[(k + 1) % 3]].x + mesh.uvs[out[(k + 2) % 3]].x);
      out[k] = add_vertex(mesh, radius * g.directions[pole], g.directions[pole],
                          glm::vec2(u, pole == 0 ? 1.0f : 0.0f));
    }
    add_triangle(mesh, out[0], out[1], out[2]);
  }
  return mesh;
}

Mesh make_torus(float major_radius, float minor_radius, int major_segments, int minor_segments) {
  require_positive(major_radius, "torus", "major_radius");
  require_positive(minor_radius, "torus", "minor_radius");
  if (!(minor_radius < major_radius)) {
    throw InputError("torus: minor_radius (" + std::to_string(minor_radius) +
                     ") must be less than major_radius (" + std::to_string(major_radius) + ")");
  }
  require_at_least(major_segments, 3, "torus", "major_segments");
  require_at_least(minor_segments, 3, "torus", "minor_segments");
  require_vertex_budget((major_segments + 1LL) * (minor_segments + 1LL), "torus");
  // Column c goes around y (as longitude), row r around the tube (as latitude on the tube): east x north
  // is outward, as on the sphere. Angles wrap (c % segments) so the seam copies share exact positions.
  return make_grid(major_segments, minor_segments, [&](int c, int r) {
    const float around_y = kTwoPi * ratio(c % major_segments, major_segments);
    const float around_tube = kTwoPi * ratio(r % minor_segments, minor_segments);
    const glm::vec3 normal = direction_at(around_tube, around_y);
    const glm::vec3 tube_centre = major_radius * direction_at(0.0f, around_y);
    return SurfacePoint{tube_centre + minor_radius * normal, normal};
  });
}

Mesh make_tube(float radius, float length, int segments, int rings) {
  require_positive(radius, "tube", "radius");
  require_positive(length, "tube", "length");
  require_at_least(segments, 3, "tube", "segments");
  require_at_least(rings, 1, "tube", "rings");
  require_vertex_budget((segments + 1LL) * (rings + 1LL), "tube");
  // Column c goes around y (as longitude), row r up the tube (north): east x north is outward.
  return make_grid(segments, rings, [&](int c, int r) {
    const glm::vec3 normal = direction_at(0.0f, kTwoPi * ratio(c % segments, segments));
    const float y = length * (ratio(r, rings) - 0.5f);
    return SurfacePoint{radius * normal + glm::vec3(0.0f, y, 0.0f), normal};
  });
}

}  // namespace gfxlab
