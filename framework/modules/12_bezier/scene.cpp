// Module 12: the scene's `curves` and `patches` sections (see scene.h).
#include "modules/12_bezier/scene.h"

#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/recent_cache.h"
#include "scene/json_reader.h"
#include "scene/sections.h"

namespace gfxlab::bezier {

namespace {

const char* const kCurves = "curves";
const char* const kPatches = "patches";
[[maybe_unused]] const bool kCurvesDeclared = declare_module_section({kCurves, "Bezier curves (2D)", false});
[[maybe_unused]] const bool kPatchesDeclared = declare_module_section({kPatches, "Bezier patches", true});

/// A point [x, y] or [x, y, z] of finite numbers, in double precision.
Vec3 point_of(const JsonNode& node) {
  const std::size_t size = node.array_size();
  if (size != 2 && size != 3) node.fail("expected a point [x, y] or [x, y, z]");
  Vec3 p(0.0);
  for (std::size_t k = 0; k < size; ++k) p[static_cast<int>(k)] = node.at(k).number();
  return p;
}

ControlPolygon polygon_of(const JsonNode& list) {
  ControlPolygon control;
  for (std::size_t i = 0; i < list.array_size(); ++i) control.push_back(point_of(list.at(i)));
  return control;
}

void add_curves(BezierScene& out, const JsonNode& section) {
  section.check_keys({"list", "color"});
  const glm::vec3 color = section.has("color") ? glm::vec3(section["color"].color()) : glm::vec3(1.0f);
  const JsonNode list = section["list"];
  for (std::size_t c = 0; c < list.array_size(); ++c) {
    const JsonNode curve = list.at(c);
    curve.check_keys({"control", "color"});
    SceneCurve sc{polygon_of(curve["control"]),
                  curve.has("color") ? glm::vec3(curve["color"].color()) : color};
    if (sc.control.size() < 2 || sc.control.size() > kMaxDegree + 1)
      curve["control"].fail("a curve has 2 to " + std::to_string(kMaxDegree + 1) + " control points, not " +
                            std::to_string(sc.control.size()));
    out.curves.push_back(std::move(sc));
  }
}

Patch patch_of(const JsonNode& node) {
  node.check_keys({"degree", "control"});
  Patch p;
  p.m = node["degree"].at(0).integer(0, kMaxDegree);
  p.n = node["degree"].at(1).integer(0, kMaxDegree);
  p.control = polygon_of(node["control"]);
  const std::size_t expected = static_cast<std::size_t>((p.m + 1) * (p.n + 1));
  if (p.control.size() != expected)
    node["control"].fail("a " + std::to_string(p.m) + " x " + std::to_string(p.n) + " patch has " +
                         std::to_string(expected) + " control points, not " +
                         std::to_string(p.control.size()));
  return p;
}

std::vector<Patch> revolve_of(const JsonNode& node) {
  node.check_keys({"profile", "segments"});
  std::vector<Vec2> profile;
  const JsonNode list = node["profile"];
  for (std::size_t i = 0; i < list.array_size(); ++i) {
    const Vec3 p = point_of(list.at(i));
    profile.push_back(Vec2(p.x, p.y));
  }
  if (profile.size() < 4 || profile.size() % 3 != 1)
    list.fail("a profile has 3k + 1 points (k cubic pieces), not " + std::to_string(profile.size()));
  const int segments = node.has("segments") ? node["segments"].integer(3, 64) : 4;
  return revolve(profile, segments);
}

void transform(std::vector<Patch>& patches, const JsonNode& node) {
  node.check_keys({"scale", "translate"});
  const double scale = node.has("scale") ? node["scale"].number() : 1.0;
  const Vec3 translate = node.has("translate") ? point_of(node["translate"]) : Vec3(0.0);
  for (Patch& p : patches)
    for (Vec3& q : p.control) q = scale * q + translate;
}

void add_patches(BezierScene& out, const JsonNode& section, const Scene& scene) {
  section.check_keys({"list", "revolve", "file", "transpose", "transform", "color", "ks", "shininess"});
  std::vector<Patch> patches;
  if (section.has("list"))
    for (std::size_t i = 0; i < section["list"].array_size(); ++i)
      patches.push_back(patch_of(section["list"].at(i)));
  if (section.has("revolve")) {
    std::vector<Patch> more = revolve_of(section["revolve"]);
    patches.insert(patches.end(), more.begin(), more.end());
  }
  if (section.has("file")) {
    const std::filesystem::path relative = section["file"].string();
    std::filesystem::path path = std::filesystem::path(scene.file).parent_path() / relative;
    if (!std::filesystem::exists(path)) path = relative;
    if (!std::filesystem::exists(path))
      section["file"].fail("cannot read the patch file " + relative.string() + " (looked beside the scene, " +
                           (std::filesystem::path(scene.file).parent_path() / relative).string() +
                           ", and from the working directory)");
    std::vector<Patch> more = read_patch_file(path.string());
    patches.insert(patches.end(), more.begin(), more.end());
  }
  if (section.has("transpose") && section["transpose"].boolean())
    for (Patch& p : patches) p = transposed(p);
  if (section.has("transform")) transform(patches, section["transform"]);
  for (const Patch& p : patches)
    for (const Vec3& q : p.control)
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
        section.fail("a control point is not finite after the transform");
  if (section.has("color")) out.patch_color = glm::vec3(section["color"].color());
  if (section.has("ks")) out.ks = glm::vec3(section["ks"].color());
  if (section.has("shininess")) out.shininess = static_cast<float>(section["shininess"].number());
  out.patches = std::move(patches);
}

BezierScene build(const Scene& scene) {
  BezierScene out;
  if (!scene.section(kCurves)->is_null())
    add_curves(out, JsonNode(scene.section(kCurves), scene.file, kCurves));
  if (!scene.section(kPatches)->is_null())
    add_patches(out, JsonNode(scene.section(kPatches), scene.file, kPatches), scene);
  if (out.curves.empty() && out.patches.empty())
    throw InputError(scene.file +
                     ": module 12 needs a \"curves\" or a \"patches\" section with something in it");
  return out;
}

/// The next line of `in` that is not blank, split into numbers; InputError names the file and line.
std::vector<double> numbers_line(std::istream& in, const std::string& path, int& line_number) {
  std::string line;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r,") == std::string::npos) continue;
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream words(line);
    std::vector<double> numbers;
    std::string word;
    while (words >> word) {
      char* end = nullptr;
      const double v = std::strtod(word.c_str(), &end);
      if (end == word.c_str() || *end != '\0')
        throw InputError(path + ":" + std::to_string(line_number) + ": \"" + word + "\" is not a number");
      if (!std::isfinite(v))
        throw InputError(path + ":" + std::to_string(line_number) + ": a control point is not finite (" +
                         word + ")");
      numbers.push_back(v);
    }
    return numbers;
  }
  throw InputError(path + ":" + std::to_string(line_number) + ": the file ends inside a patch");
}

}  // namespace

Patch transposed(const Patch& p) {
  Patch t;
  t.m = p.n;
  t.n = p.m;
  for (int i = 0; i <= t.m; ++i)
    for (int j = 0; j <= t.n; ++j) t.control.push_back(p.at(j, i));
  return t;
}

std::vector<Patch> read_patch_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the patch file");
  int line_number = 0;
  const std::vector<double> head = numbers_line(in, path, line_number);
  if (head.size() != 1 || head[0] < 1 || head[0] > 100000 || head[0] != std::floor(head[0]))
    throw InputError(path + ":" + std::to_string(line_number) + ": expected the number of patches");
  std::vector<Patch> patches(static_cast<std::size_t>(head[0]));
  for (Patch& p : patches) {
    const std::vector<double> degrees = numbers_line(in, path, line_number);
    if (degrees.size() != 2 || degrees[0] < 0 || degrees[1] < 0 || degrees[0] > kMaxDegree ||
        degrees[1] > kMaxDegree || degrees[0] != std::floor(degrees[0]) ||
        degrees[1] != std::floor(degrees[1]))
      throw InputError(path + ":" + std::to_string(line_number) +
                       ": expected a patch's degrees \"m n\" (0 to " + std::to_string(kMaxDegree) + ")");
    p.m = static_cast<int>(degrees[0]);
    p.n = static_cast<int>(degrees[1]);
    for (int k = 0; k < (p.m + 1) * (p.n + 1); ++k) {
      const std::vector<double> xyz = numbers_line(in, path, line_number);
      if (xyz.size() != 3)
        throw InputError(path + ":" + std::to_string(line_number) + ": expected a point \"x y z\"");
      p.control.push_back(Vec3(xyz[0], xyz[1], xyz[2]));
    }
  }
  return patches;
}

std::vector<Patch> revolve(const std::vector<Vec2>& profile, int segments) {
  std::vector<Patch> patches;
  const double step = 2.0 * M_PI / segments, k = 4.0 / 3.0 * std::tan(step / 4.0);
  for (std::size_t piece = 0; piece + 3 < profile.size(); piece += 3)
    for (int s = 0; s < segments; ++s) {
      const double a0 = s * step, a1 = (s + 1) * step;
      // q[a][b]: profile point a swept to arc control point b. The patch's u runs around (i = b)
      // and v along the profile (j = a), so du x dv points out of the surface.
      Vec3 q[4][4];
      for (int a = 0; a < 4; ++a) {
        const double r = profile[piece + static_cast<std::size_t>(a)].x,
                     z = profile[piece + static_cast<std::size_t>(a)].y;
        const Vec3 c0(r * std::cos(a0), r * std::sin(a0), z), c3(r * std::cos(a1), r * std::sin(a1), z);
        const Vec3 t0(-std::sin(a0), std::cos(a0), 0.0), t1(-std::sin(a1), std::cos(a1), 0.0);
        q[a][0] = c0;
        q[a][1] = c0 + k * r * t0;
        q[a][2] = c3 - k * r * t1;
        q[a][3] = c3;
      }
      Patch p;
      p.m = p.n = 3;
      for (int i = 0; i < 4; ++i)
        for (int a = 0; a < 4; ++a) p.control.push_back(q[a][i]);
      patches.push_back(std::move(p));
    }
  return patches;
}

std::shared_ptr<const BezierScene> bezier_scene(const Scene& scene) {
  static RecentCache<BezierScene> cache(8);
  const nlohmann::json& curves = scene.section(kCurves);
  const nlohmann::json& patches = scene.section(kPatches);
  const std::string key = scene.file + "\n" + curves.dump() + "\n" + patches.dump();
  return cache.get(key, [&] { return build(scene); });
}

}  // namespace gfxlab::bezier
