// Module 13's pipeline (see pipeline.h).
#include "modules/13_implicit/pipeline.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "contracts/shading.h"
#include "core/errors.h"
#include "core/timing.h"
#include "geometry/pipeline.h"
#include "module_api/buffers.h"
#include "modules/05_shading/pipeline.h"
#include "modules/software_pipeline/pipeline.h"
#include "scene/objects.h"

namespace gfxlab::implicit {

namespace {

/// The t where the ray enters and leaves the box (slab test); t_in > t_out: no crossing.
void box_range(const Vec3& origin, const Vec3& direction, const Vec3& lo, const Vec3& hi, double& t_in,
               double& t_out) {
  t_in = -1e300;
  t_out = 1e300;
  for (int k = 0; k < 3; ++k) {
    if (direction[k] == 0) {
      if (origin[k] < lo[k] || origin[k] > hi[k]) t_in = 1e300, t_out = -1e300;
      continue;
    }
    double a = (lo[k] - origin[k]) / direction[k], b = (hi[k] - origin[k]) / direction[k];
    if (a > b) std::swap(a, b);
    t_in = std::max(t_in, a);
    t_out = std::min(t_out, b);
  }
}

Color ramp(double t) {
  return ramp_colour(static_cast<float>(std::clamp(t, 0.0, 1.0)));
}

}  // namespace

ImplicitSettings implicit_settings(const ParameterValues& parameters, const ImplicitScene& scene) {
  ImplicitSettings s;
  s.method = parameters.text("method") == "marching_cubes" ? Method::MarchingCubes : Method::SphereTrace;
  s.march.tolerance = parameters.number("tolerance");
  s.march.max_steps = parameters.integer("max_steps");
  const double safety = parameters.number("safety");
  s.march.safety = safety > 0 ? safety : 1.0 / scene.lipschitz;
  s.shadows = parameters.flag("shadows");
  s.shadow_k = parameters.number("shadow_k");
  s.resolution = parameters.integer("resolution");
  s.slice = parameters.number("slice");
  return s;
}

const std::vector<std::string>& operation_choices() {
  static const std::vector<std::string> names = {"scene", "union", "intersection", "difference",
                                                 "smooth_union"};
  return names;
}

StagedScene staged_scene(const Scene& scene, const ParameterValues& parameters) {
  StagedScene out;
  out.scene = implicit_scene(scene);
  const std::string operation = parameters.text("operation");
  const double smoothness = parameters.number("smoothness");
  if (operation == "scene" && !(smoothness > 0)) {
    out.settings = implicit_settings(parameters, *out.scene);
    return out;
  }
  ImplicitScene edited = *out.scene;
  CsgTree& tree = edited.tree;
  if (smoothness > 0) {
    for (CsgNode& n : tree.nodes)
      if (n.op == Operation::SmoothUnion) n.smoothness = smoothness;
    out.edit = "every smooth union's k set to " + std::to_string(smoothness);
  }
  if (operation != "scene") {
    CsgNode* root = tree.root >= 0 ? &tree.nodes[static_cast<std::size_t>(tree.root)] : nullptr;
    if (!root || root->op == Operation::Primitive) {
      out.edit += std::string(out.edit.empty() ? "" : "; ") +
                  "the root is a primitive: no operation to make " + operation;
    } else {
      const auto at = std::find(operation_choices().begin(), operation_choices().end(), operation);
      root->op = static_cast<Operation>(at - operation_choices().begin());
      if (root->op == Operation::SmoothUnion && !(root->smoothness > 0))
        root->smoothness = smoothness > 0 ? smoothness : 0.2;
      out.edit += std::string(out.edit.empty() ? "" : "; ") + "the root's operation made " + operation;
    }
  }
  out.scene = std::make_shared<const ImplicitScene>(std::move(edited));
  out.settings = implicit_settings(parameters, *out.scene);
  return out;
}

CameraFrame camera_frame(const Camera& camera) {
  CameraFrame c;
  c.eye = Vec3(camera.eye);
  c.forward = glm::normalize(Vec3(camera.target) - c.eye);
  c.right = glm::normalize(glm::cross(c.forward, Vec3(camera.up)));
  c.up = glm::cross(c.right, c.forward);
  c.orthographic = camera.projection == Camera::Projection::Orthographic;
  c.tan_half_fov_y = std::tan(glm::radians(static_cast<double>(camera.fov_y_degrees)) / 2.0);
  c.half_height = camera.ortho_height / 2.0;
  c.near_plane = camera.near_plane;
  c.far_plane = camera.far_plane;
  return c;
}

Ray camera_ray(const CameraFrame& c, double x, double y, int width, int height, const Vec3& lo,
               const Vec3& hi) {
  const double s = 2.0 * x / width - 1.0, r = 2.0 * y / height - 1.0;
  const double aspect = static_cast<double>(width) / height;
  Ray ray;
  double along = 1;  // dot(direction, forward)
  if (c.orthographic) {
    ray.origin = c.eye + s * aspect * c.half_height * c.right + r * c.half_height * c.up;
    ray.direction = c.forward;
  } else {
    ray.origin = c.eye;
    ray.direction =
        glm::normalize(c.forward + s * aspect * c.tan_half_fov_y * c.right + r * c.tan_half_fov_y * c.up);
    along = glm::dot(ray.direction, c.forward);
  }
  ray.t_min = c.near_plane / along;
  ray.t_max = c.far_plane / along;
  double t_in = 0, t_out = 0;
  box_range(ray.origin, ray.direction, lo, hi, t_in, t_out);
  if (t_in > t_out) t_out = -1;  // misses the box
  ray.t_max = std::min(ray.t_max, t_out);
  return ray;
}

Sdf counted_tree(const CsgTree& tree, std::uint64_t& count) {
  return [&tree, &count](const Vec3& p) {
    ++count;
    return tree_distance(tree, tree.root, p);
  };
}

PixelMarches march_pixels(const ImplicitScene& scene, const ImplicitSettings& settings, const Camera& camera,
                          int width, int height) {
  PixelMarches out;
  out.width = width;
  out.height = height;
  const CameraFrame frame = camera_frame(camera);
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  out.results.resize(pixels);
  out.counted.resize(pixels);
  Stopwatch watch;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::size_t i =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
      const Ray ray = camera_ray(frame, x + 0.5, y + 0.5, width, height, scene.lo, scene.hi);
      if (ray.t_max < ray.t_min) {
        out.results[i] = {MarchStatus::Miss, ray.t_min, 0};
        continue;
      }
      std::uint64_t count = 0;
      out.results[i] = sphere_trace(counted_tree(scene.tree, count), ray, settings.march);  // 13.3
      out.counted[i] = static_cast<std::uint32_t>(std::min<std::uint64_t>(count, 0xffffffffu));
      out.evaluations += count;
    }
  out.ms = watch.elapsed_ms();
  return out;
}

void shade_marches_cpu(const Scene& scene, const ImplicitScene& implicit, const ImplicitSettings& settings,
                       const PixelMarches& marches, Framebuffer& framebuffer, StageLog& log) {
  const CameraFrame frame = camera_frame(scene_camera(scene));
  const std::vector<Light> lights = shading::checked_lights(scene);
  const Sdf f = [&implicit](const Vec3& p) { return tree_distance(implicit.tree, implicit.tree.root, p); };
  const double far = glm::length(implicit.hi - implicit.lo);
  std::size_t hits = 0, inside = 0, limit = 0;
  for (int y = 0; y < marches.height; ++y)
    for (int x = 0; x < marches.width; ++x) {
      const std::size_t i =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(marches.width) + static_cast<std::size_t>(x);
      const MarchResult& m = marches.results[i];
      if (m.status == MarchStatus::Inside) ++inside;
      if (m.status == MarchStatus::StepLimit) ++limit;
      if (m.status != MarchStatus::Hit) continue;
      ++hits;
      const Ray ray =
          camera_ray(frame, x + 0.5, y + 0.5, marches.width, marches.height, implicit.lo, implicit.hi);
      const Vec3 p = ray.origin + m.t * ray.direction;
      const Vec3 n = central_difference_gradient(f, p, settings.gradient_h);  // 13.1
      std::vector<Light> seen = lights;
      if (settings.shadows)
        for (Light& light : seen) {
          if (light.type == LightType::Ambient) continue;
          // The shadow ray's direction and length: the framework's, from the light's own fields (as
          // trace.frag computes them), so module 05's 05.4 is not a second place for them.
          const bool directional = light.type == LightType::Directional;
          const Vec3 towards = directional ? -Vec3(light.direction) : Vec3(light.position) - p;
          const double reach = directional ? far : glm::length(towards);
          if (!(reach > 0)) continue;
          light.intensity *=
              static_cast<float>(soft_shadow(f, p, glm::normalize(towards), settings.shadow_t_min, reach,
                                             settings.shadow_k, settings.shadow_steps));  // 13.3
        }
      shading::SurfacePoint s;
      s.position = glm::vec3(p);
      s.normal = glm::vec3(n);
      s.kd = s.ka = implicit.color;
      s.ks = implicit.ks;
      s.shininess = implicit.shininess;
      framebuffer.set_pixel(
          x, y,
          Color(shading::shade_point(s, glm::vec3(frame.eye), seen, shading::SpecularModel::BlinnPhong),
                1.0f));
    }
  log.stage("cpu shading: " + std::to_string(hits) + " hits, normals by central differences (13.1, h " +
            std::to_string(settings.gradient_h) + "), module 05's shade_point (Blinn-Phong), " +
            (settings.shadows ? "soft shadows (13.3, k " + std::to_string(settings.shadow_k) + ")"
                              : std::string("no shadows")));
  if (inside > 0)
    log.stage(std::to_string(inside) + " pixels' rays start inside a shape (drawn as background)");
  if (limit > 0)
    log.warn(std::to_string(limit) + " pixels reached the step limit (" +
             std::to_string(settings.march.max_steps) + "): the steps view shows them magenta");
}

Image steps_picture(const std::vector<std::uint32_t>& steps, int width, int height, int max_steps,
                    const std::vector<MarchResult>* results) {
  Image picture(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::size_t i =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
      const bool limit = results && (*results)[i].status == MarchStatus::StepLimit;
      picture.at(x, y) = limit           ? Color(1, 0, 1, 1)
                         : steps[i] == 0 ? Color(0, 0, 0, 1)
                                         : ramp(static_cast<double>(steps[i]) / std::max(max_steps, 1));
    }
  return picture;
}

Image slice_picture(const ImplicitScene& scene, const ImplicitSettings& settings, int width, int height) {
  Image picture(width, height);
  const Vec3 size = scene.hi - scene.lo;
  // The bounds' x-y rectangle fitted into the picture, its aspect kept.
  const double scale = std::max(size.x / width, size.y / height);
  const Vec3 centre = (scene.lo + scene.hi) / 2.0;
  const double z = scene.lo.z + settings.slice * size.z, spacing = size.y / 10.0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Vec3 p(centre.x + (x + 0.5 - width / 2.0) * scale, centre.y + (y + 0.5 - height / 2.0) * scale,
                   z);
      const double d = tree_distance(scene.tree, scene.tree.root, p);  // 13.2
      const double shade = std::exp(-std::abs(d) / (0.5 * size.y));
      glm::vec3 c = d < 0 ? glm::vec3(1.0f, 0.55f, 0.2f) : glm::vec3(0.25f, 0.5f, 1.0f);
      c *= static_cast<float>(0.25 + 0.75 * shade);
      const double to_line = std::abs(d / spacing - std::round(d / spacing)) * spacing;
      if (to_line < 0.75 * scale) c *= 0.35f;
      if (std::abs(d) < 1.0 * scale) c = glm::vec3(1.0f);
      picture.at(x, y) = Color(c, 1.0f);
    }
  return picture;
}

ExtractedMesh extract_mesh(const ImplicitScene& scene, const ImplicitSettings& settings, StageLog& log) {
  ExtractedMesh out;
  const Sdf f = [&scene](const Vec3& p) { return tree_distance(scene.tree, scene.tree.root, p); };
  Stopwatch watch;
  const Grid grid = sample_grid(f, scene.lo, scene.hi, settings.resolution);  // 13.4
  out.sample_ms = watch.elapsed_ms();
  for (std::size_t i = 0; i < grid.values.size(); ++i)
    if (!std::isfinite(grid.values[i]))
      throw InputError("module 13: the scene's function is not finite at grid sample " + std::to_string(i) +
                       " (13.2's tree_distance or 13.1's functions gave " + std::to_string(grid.values[i]) +
                       ")");
  watch.restart();
  out.mesh = marching_cubes(grid, 0.0);  // 13.4
  out.extract_ms = watch.elapsed_ms();
  for (const Vec3& v : out.mesh.vertices) {
    const Vec3 g = central_difference_gradient(f, v, settings.gradient_h);  // 13.1
    const double length = glm::length(g);
    out.normals.push_back(length > 0 && std::isfinite(length) ? g / length : Vec3(0.0));
  }
  log.stage("13.4 marching cubes: " + std::to_string(settings.resolution) + "^3 samples (" +
            std::to_string(out.sample_ms) + " ms), " + std::to_string(out.mesh.vertices.size()) +
            " vertices, " + std::to_string(out.mesh.triangles.size()) + " triangles (" +
            std::to_string(out.extract_ms) + " ms), normals by 13.1's central differences");
  return out;
}

void draw_mesh_cpu(const Scene& scene, const ImplicitScene& implicit, const ExtractedMesh& mesh,
                   Framebuffer& framebuffer, StageLog& log) {
  const int width = framebuffer.width(), height = framebuffer.height();
  if (!framebuffer.depth) framebuffer.depth.emplace(width, height);
  framebuffer.depth->clear(1.0f);
  const PipelineViewport viewport = pipeline_viewport(width, height);
  const glm::mat4 to_clip =
      scene_camera(scene).view_projection(static_cast<float>(width) / static_cast<float>(height));
  std::vector<software::Vertex> vertices;
  for (std::size_t v = 0; v < mesh.mesh.vertices.size(); ++v) {
    const glm::vec3 p(mesh.mesh.vertices[v]), n(mesh.normals[v]);
    software::Vertex vertex;
    vertex.clip = to_pipeline_clip(to_clip * glm::vec4(p, 1.0f), viewport);
    vertex.varyings[0] = glm::vec4(p, 1.0f);
    vertex.varyings[1] = glm::vec4(n, 0.0f);
    vertices.push_back(vertex);
  }
  std::vector<std::uint32_t> indices;
  for (const std::array<int, 3>& t : mesh.mesh.triangles)
    for (const int k : t) indices.push_back(static_cast<std::uint32_t>(k));
  const std::vector<Light> lights = shading::checked_lights(scene);
  const glm::vec3 eye = scene_camera(scene).eye;
  const software::FragmentShader shader = [&](const software::Fragment& f) {
    shading::SurfacePoint s;
    s.position = glm::vec3(f.varyings[0]);
    s.normal = glm::vec3(f.varyings[1]);
    s.kd = s.ka = implicit.color;
    s.ks = implicit.ks;
    s.shininess = implicit.shininess;
    return Color(shading::shade_point(s, eye, lights, shading::SpecularModel::BlinnPhong), 1.0f);
  };
  software::DrawSettings settings;
  software::DrawStats stats;
  software::draw(vertices, indices, viewport, settings, shader, framebuffer, &stats);
  log.stage("cpu picture: the mesh through the software pipeline, module 05's shade_point (Blinn-Phong): " +
            stats.describe());
}

}  // namespace gfxlab::implicit
