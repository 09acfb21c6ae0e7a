// Module 11's ground truth (module_api/ground_truth.h): the limit surface of each scene object's
// Loop subdivision, made by the references of truth.h (their weld, their subdivision, their limit
// positions from the subdivision matrix's eigenvector), and the distance of each version's mesh to
// it. The sweep's error is that distance, not a picture's: the knob is the subdivision level.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "core/recent_cache.h"
#include "module_api/ground_truth.h"
#include "modules/11_meshes/cases.h"
#include "modules/11_meshes/pipeline.h"
#include "modules/11_meshes/truth.h"
#include "scene/objects.h"

namespace gfxlab {

namespace {

using namespace meshes;

/// The truth image's subdivision stops at this many faces an object (or at level 4): enough for a picture.
constexpr std::size_t kTruthImageFaces = 10000;

/// A mesh's edges as vertex pairs (the smaller first), sorted: the truth's own edge order (its
/// vertices are matched to the student's by position, so any order serves).
std::vector<std::pair<int, int>> sorted_edges(const IndexedMesh& mesh) {
  std::vector<std::pair<int, int>> edges;
  for (const std::vector<int>& f : mesh.faces)
    for (std::size_t k = 0; k < f.size(); ++k) {
      const int a = f[k], b = f[(k + 1) % f.size()];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

/// One Loop step's options for `mesh` with `edges` (its edge order): the settings' weights and
/// the creases by their angle, as the pipeline marks them (cases.h creases_by_angle).
LoopOptions options_for(const IndexedMesh& mesh, const std::vector<std::pair<int, int>>& edges,
                        const LabSettings& settings) {
  return {settings.weights, creases_by_angle(mesh, edges, settings.crease_angle)};
}

/// `levels` Loop steps of `mesh` by the reference, colours carried as the pipeline carries them
/// (an even vertex its own, an odd one its edge's mean) when `mesh` has them.
IndexedMesh refined(IndexedMesh mesh, int levels, const LabSettings& settings) {
  for (int level = 0; level < levels; ++level) {
    const std::vector<std::pair<int, int>> edges = sorted_edges(mesh);
    IndexedMesh finer = reference_loop_subdivide(mesh, edges, options_for(mesh, edges, settings));
    if (mesh.colors.size() == mesh.positions.size()) {
      finer.colors = mesh.colors;
      for (const auto& [a, b] : edges) finer.colors.push_back(0.5 * (mesh.colors[a] + mesh.colors[b]));
    }
    mesh = std::move(finer);
  }
  return mesh;
}

/// Each vertex's limit position (points on the limit surface), by the reference.
std::vector<Vec3> limit_points(const IndexedMesh& mesh, const LabSettings& settings) {
  const std::vector<std::pair<int, int>> edges = sorted_edges(mesh);
  return reference_limit_positions(mesh, edges, options_for(mesh, edges, settings));
}

/// A key for a mesh's numbers (FNV-1a over its positions' bits and its faces).
std::string mesh_key(const IndexedMesh& mesh) {
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&h](std::uint64_t v) { h = (h ^ v) * 1099511628211ull; };
  for (const Vec3& p : mesh.positions)
    for (int i = 0; i < 3; ++i) {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &p[i], sizeof bits);
      mix(bits);
    }
  for (const std::vector<int>& f : mesh.faces)
    for (const int v : f) mix(static_cast<std::uint64_t>(v));
  return std::to_string(mesh.positions.size()) + " " + std::to_string(mesh.faces.size()) + " " +
         std::to_string(h);
}

/// The reference's weld of a scene object (11.1's contract; with a tolerance, the reference's
/// O(n^2) weld only up to 20,000 corners, else none), or nothing when the reference finds a defect
/// or a face that is not a triangle: such an object has no limit surface here.
std::optional<IndexedMesh> truth_input(const SceneObject& object, const LabSettings& settings) {
  StageLog quiet;
  const std::vector<Corner> soup = object_soup(object);
  const double tolerance = allowed_tolerance(soup, settings.weld_tolerance, quiet);
  if (tolerance > 0 && soup.size() > 20000) return std::nullopt;
  IndexedMesh mesh = reference_weld(soup, tolerance);
  if (mesh.faces.empty() || reference_defect(mesh)) return std::nullopt;
  for (const std::vector<int>& f : mesh.faces)
    if (f.size() != 3) return std::nullopt;
  return mesh;
}

/// The sphere an object's welded mesh is inscribed in: every vertex at the same distance (within
/// 1e-6 of it) from the object's origin (a uv sphere, an icosphere, an inline icosahedron).
struct Sphere {
  Vec3 center{0.0};
  double radius = 1;
};
std::optional<Sphere> inscribing_sphere(const SceneObject& object, const IndexedMesh& mesh) {
  const Vec3 center(glm::dmat4(object.model)[3]);
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (const Vec3& p : mesh.positions) {
    const double r = glm::length(p - center);
    lo = std::min(lo, r), hi = std::max(hi, r);
  }
  if (mesh.positions.empty() || !(hi > 0) || hi - lo > 1e-6 * hi) return std::nullopt;
  return Sphere{center, 0.5 * (lo + hi)};
}

/// The distances of one version's meshes to the truth, summed over the objects measured.
struct Distances {
  double limit_max = 0, limit_sum = 0;
  std::size_t limit_count = 0;
  std::optional<double> sphere_max, hausdorff_max;
  std::size_t faces = 0;
};

/// Each of `positions`' distance to the limit point (`limit`) of the nearest vertex of the
/// reference's mesh at the same level (`level`): an upper bound on its distance to the limit
/// surface, and the vertex's own when its level is right.
void add_limit_distances(const std::vector<Vec3>& positions, const IndexedMesh& level,
                         const std::vector<Vec3>& limit, Distances& d) {
  IndexedMesh points;
  points.positions = level.positions;
  for (int v = 0; v < static_cast<int>(level.positions.size()); ++v) points.faces.push_back({v, v, v});
  const NearestTriangle nearest(points);
  for (const Vec3& p : positions) {
    const NearestTriangle::Hit hit = nearest.nearest(p);
    const double e = hit.triangle < 0 ? std::numeric_limits<double>::infinity()
                                      : glm::length(p - limit[static_cast<std::size_t>(hit.triangle)]);
    d.limit_max = std::max(d.limit_max, e);
    d.limit_sum += e;
    ++d.limit_count;
  }
}

class MeshesTruth final : public GroundTruth {
 public:
  /// The truth of the module named `name` (the GL version's Loop step reads the student's
  /// loop_step.vert from that module's folder).
  explicit MeshesTruth(const ModuleName& name) : folder_(name.folder()) {}

  /// The scene's limit surfaces, drawn without the wireframe (the truth's level of subdivision
  /// before the limit step: 4, or fewer so as to stay within 10,000 faces an object), or nothing
  /// when no object has one (every object refused, or not all triangles).
  std::optional<Image> image(const RenderRequest& request) const override {
    LabSettings settings = lab_settings(request.parameters);
    settings.wireframe = false;
    std::vector<LabObject> drawn;
    for (const SceneObject& object : *cached_scene_objects(request.scene)) {
      std::optional<IndexedMesh> input = truth_input(object, settings);
      if (!input) continue;
      int levels = 0;
      while (levels < 4 && (input->faces.size() << (2 * (levels + 1))) <= kTruthImageFaces) ++levels;
      LabObject o;
      o.name = object.name;
      o.welded = refined(std::move(*input), levels, settings);
      o.welded.positions = limit_points(o.welded, settings);
      o.normals = reference_vertex_normals(o.welded);
      drawn.push_back(std::move(o));
    }
    if (drawn.empty()) return std::nullopt;
    Lab lab;
    lab.draw = draw_list(drawn, settings, lab.log);  // no half-edge meshes here: no arrows
    Framebuffer framebuffer(request.width, request.height, true, request.scene.background);
    draw_lab_cpu(lab, scene_camera(request.scene), settings, framebuffer, lab.log);
    return framebuffer.color;
  }

  /// The distance of the version's meshes (the student's functions run again: the CPU's
  /// loop_subdivide, or with `gl` the GL version's loop_step.vert) to the limit surface of the same
  /// mesh subdivided by the reference, over every object that has one:
  ///  - limit_point_distance_max and _mean: each vertex's distance to the limit point of the
  ///    reference's matching vertex at the same level (the nearest one; with keep_faces under 1,
  ///    the reference subdivides the student's simplified mesh);
  ///  - sphere_distance_max, for an object whose input is inscribed in a sphere: each vertex's
  ///    distance to that sphere (the limit surface is not the sphere);
  ///  - hausdorff_to_input, with keep_faces under 1: the simplified mesh against the welded input
  ///    (hausdorff_distance, 4 samples a side);
  ///  - faces, every object's.
  std::vector<Metric> details(const RenderRequest& request, const Image& image, const Image& truth,
                              GlSession* gl) const override {
    (void)image, (void)truth;
    const LabSettings settings = lab_settings(request.parameters);
    const std::vector<SceneObject>& objects = *cached_scene_objects(request.scene);
    const std::shared_ptr<const Lab> lab = prepare_lab(request.scene, settings, request.log);
    const std::shared_ptr<const Lab> shown =
        subdivide_lab(lab, request.scene, settings, gl, folder_, request.log);
    std::shared_ptr<const Lab> simplified = lab;
    if (settings.keep_faces < 1) {
      LabSettings unsubdivided = settings;
      unsubdivided.subdivision_levels = 0;
      simplified = subdivide_lab(lab, request.scene, unsubdivided, gl, folder_, request.log);
    }
    Distances d;
    for (std::size_t i = 0; i < objects.size() && i < shown->objects.size(); ++i) {
      const std::optional<IndexedMesh> input = truth_input(objects[i], settings);
      if (!input) continue;
      const LabObject& final_object = shown->objects[i];
      const LabObject& kept = simplified->objects[i];
      const IndexedMesh& base = settings.keep_faces < 1 && kept.mesh ? kept.welded : *input;
      const std::shared_ptr<const Reference> reference = reference_of(settings, base);
      add_limit_distances(final_object.welded.positions, reference->level, reference->limit, d);
      d.faces += final_object.welded.faces.size();
      if (const std::optional<Sphere> sphere = inscribing_sphere(objects[i], *input)) {
        double worst = d.sphere_max.value_or(0);
        for (const Vec3& p : final_object.welded.positions)
          worst = std::max(worst, std::abs(glm::length(p - sphere->center) - sphere->radius));
        d.sphere_max = worst;
      }
      if (settings.keep_faces < 1)
        d.hausdorff_max = std::max(d.hausdorff_max.value_or(0), hausdorff_distance(*input, kept.welded, 4));
    }
    std::vector<Metric> out = {
        {"limit_point_distance_max", d.limit_count ? d.limit_max : 0, "world units"},
        {"limit_point_distance_mean", d.limit_count ? d.limit_sum / static_cast<double>(d.limit_count) : 0,
         "world units"}};
    if (d.sphere_max) out.push_back({"sphere_distance_max", *d.sphere_max, "world units"});
    if (d.hausdorff_max) out.push_back({"hausdorff_to_input", *d.hausdorff_max, "world units"});
    out.push_back({"faces", static_cast<double>(d.faces), "faces"});
    return out;
  }

  std::string sweep_error() const override { return "limit_point_distance_max"; }

 private:
  /// `base` subdivided by the reference to the settings' level, and that level's limit points.
  struct Reference {
    IndexedMesh level;
    std::vector<Vec3> limit;
  };

  /// The Reference of `base`, remembered (both versions and every run of a sweep point ask for it).
  std::shared_ptr<const Reference> reference_of(const LabSettings& settings, const IndexedMesh& base) const {
    const std::string key = mesh_key(base) + " " + std::to_string(settings.subdivision_levels) + " " +
                            std::to_string(static_cast<int>(settings.weights)) + " " +
                            std::to_string(settings.crease_angle);
    return cache_.get(key, [&] {
      Reference r;
      r.level = refined(base, settings.subdivision_levels, settings);
      r.limit = limit_points(r.level, settings);
      return r;
    });
  }

  std::string folder_;  ///< its module's folder, where the GL version finds loop_step.vert
  mutable RecentCache<Reference> cache_{8};
};

}  // namespace

std::unique_ptr<GroundTruth> make_meshes_truth(const ModuleName& name) {
  return std::make_unique<MeshesTruth>(name);
}

}  // namespace gfxlab
