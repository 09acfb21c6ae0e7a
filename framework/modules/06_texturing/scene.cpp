// Module 06: the `textures` section and the module's parameters (see texturing_scene.h).
#include "modules/06_texturing/scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <glm/geometric.hpp>

#include "core/errors.h"
#include "core/paths.h"
#include "modules/03_barycentrics/pipeline.h"
#include "scene/json_reader.h"

namespace gfxlab::texturing {

namespace {

Color quantized_color(Color c) {
  for (int k = 0; k < 4; ++k) c[k] = static_cast<float>(quantize_channel(c[k])) / 255.0f;
  return c;
}

glm::ivec2 size_of(const JsonNode& node, int lo, int hi) {
  if (node.array_size() != 2) node.fail("expected [width, height]");
  return {node.at(0).integer(lo, hi), node.at(1).integer(lo, hi)};
}

Image read_texture_file(const JsonNode& node, const Scene& scene) {
  const std::filesystem::path relative = node.string();
  std::filesystem::path path = std::filesystem::path(scene.file).parent_path() / relative;
  if (!std::filesystem::exists(path)) path = resolve_path(relative);
  if (!std::filesystem::exists(path))
    node.fail("texture file \"" + relative.string() + "\" not found (looked in the scene's folder and " +
              project_root().string() + ")");
  return quantized(read_png(path));
}

/// `checkerboard`: size, squares, colors.
Image procedural_checkerboard(const JsonNode& node) {
  node.check_keys({"size", "squares", "colors"});
  const glm::ivec2 size = node.has("size") ? size_of(node["size"], 1, 4096) : glm::ivec2(64, 64);
  const glm::ivec2 squares = node.has("squares") ? size_of(node["squares"], 1, 4096) : glm::ivec2(8, 8);
  Color a(1, 1, 1, 1), b(0, 0, 0, 1);
  if (node.has("colors")) {
    const JsonNode colors = node["colors"];
    if (colors.array_size() != 2) colors.fail("expected two colours");
    a = colors.at(0).color(), b = colors.at(1).color();
  }
  return checkerboard(size, squares, a, b);
}

/// `gradient`: red rising with u, green with v, over a 4 x 4 checker of blue (every texel different,
/// so that each wrap mode shows which way it runs).
Image procedural_gradient(const JsonNode& node) {
  node.check_keys({"size"});
  const glm::ivec2 size = node.has("size") ? size_of(node["size"], 1, 4096) : glm::ivec2(32, 32);
  Image image(size.x, size.y);
  for (int y = 0; y < size.y; ++y)
    for (int x = 0; x < size.x; ++x) {
      const float r = (static_cast<float>(x) + 0.5f) / static_cast<float>(size.x);
      const float g = (static_cast<float>(y) + 0.5f) / static_cast<float>(size.y);
      const bool odd = ((x * 4 / size.x) + (y * 4 / size.y)) % 2 == 1;
      image.at(x, y) = quantized_color(Color(r, g, odd ? 0.8f : 0.2f, 1));
    }
  return image;
}

/// `atlas`: columns x rows cells of distinct colours, each with a 4 x 4 checker and a bright
/// bottom-left corner square (so a face shows which way up it is).
Image procedural_atlas(const JsonNode& node, SceneTexture& texture) {
  node.check_keys({"cells", "cell_size"});
  const glm::ivec2 cells = node.has("cells") ? size_of(node["cells"], 1, 16) : glm::ivec2(3, 2);
  const int cell_size = node.has("cell_size") ? node["cell_size"].integer(4, 512) : 32;
  texture.atlas_columns = cells.x, texture.atlas_rows = cells.y;
  static const Color palette[] = {{0.9f, 0.2f, 0.2f, 1}, {0.2f, 0.8f, 0.2f, 1}, {0.2f, 0.3f, 0.9f, 1},
                                  {0.9f, 0.8f, 0.1f, 1}, {0.8f, 0.2f, 0.8f, 1}, {0.1f, 0.8f, 0.8f, 1}};
  Image image(cells.x * cell_size, cells.y * cell_size);
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const int cell = (y / cell_size) * cells.x + x / cell_size;
      const int cx = x % cell_size, cy = y % cell_size, square = cell_size / 4;
      Color c = palette[cell % 6];
      if (((cx / square) + (cy / square)) % 2 == 1) c *= 0.6f;
      if (cx < square && cy < square) c = Color(1, 1, 1, 1);
      c.a = 1;
      image.at(x, y) = quantized_color(c);
    }
  return image;
}

/// The direction through texel (i, j)'s centre of cube face `face` (the inverse of cube_coordinate).
glm::vec3 face_direction(int face, int i, int j, int size) {
  const float sc = 2.0f * (static_cast<float>(i) + 0.5f) / static_cast<float>(size) - 1.0f;
  const float tc = 2.0f * (static_cast<float>(j) + 0.5f) / static_cast<float>(size) - 1.0f;
  switch (face) {
    case 0:
      return {1, -tc, -sc};
    case 1:
      return {-1, -tc, sc};
    case 2:
      return {sc, 1, tc};
    case 3:
      return {sc, -1, -tc};
    case 4:
      return {sc, -tc, 1};
    default:
      return {-sc, -tc, -1};
  }
}

/// `cube.sky`: zenith, horizon, ground colours by direction, with 8 darker longitudinal bands above
/// the horizon so that reflections show their orientation.
void procedural_sky(const JsonNode& node, int size, SceneTexture& texture) {
  node.check_keys({"zenith", "horizon", "ground"});
  const Color zenith = node.has("zenith") ? node["zenith"].color() : Color(0.2f, 0.4f, 0.9f, 1);
  const Color horizon = node.has("horizon") ? node["horizon"].color() : Color(0.9f, 0.9f, 1.0f, 1);
  const Color ground = node.has("ground") ? node["ground"].color() : Color(0.35f, 0.25f, 0.15f, 1);
  for (int f = 0; f < 6; ++f) {
    Image face(size, size);
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) {
        const glm::vec3 d = glm::normalize(face_direction(f, i, j, size));
        Color c;
        if (d.y >= 0) {
          c = horizon + (zenith - horizon) * std::sqrt(d.y);
          const float longitude = std::atan2(-d.z, d.x);
          if (std::sin(8.0f * longitude) > 0.0f && d.y < 0.6f) c *= 0.8f;
        } else {
          c = horizon + (ground - horizon) * std::min(1.0f, -4.0f * d.y);
        }
        c.a = 1;
        face.at(i, j) = quantized_color(c);
      }
    texture.faces[static_cast<std::size_t>(f)] = face;
  }
}

void parse_cube(const JsonNode& node, const Scene& scene, SceneTexture& texture) {
  node.check_keys({"size", "sky", "files"});
  texture.cube = true;
  if (node.has("files")) {
    const JsonNode files = node["files"];
    if (files.array_size() != 6) files.fail("expected six face files: +X, -X, +Y, -Y, +Z, -Z");
    for (std::size_t f = 0; f < 6; ++f) {
      texture.faces[f] = read_texture_file(files.at(f), scene);
      if (texture.faces[f].width() != texture.faces[f].height() ||
          texture.faces[f].width() != texture.faces[0].width())
        files.at(f).fail("cube faces must be square and all the same size");
    }
    return;
  }
  const int size = node.has("size") ? node["size"].integer(1, 1024) : 32;
  static const nlohmann::json defaults = nlohmann::json::object();
  procedural_sky(node.has("sky") ? node["sky"] : JsonNode(defaults, scene.file, node.path() + ".sky"), size,
                 texture);
}

}  // namespace

const SceneTexture* SceneTextures::find(const std::string& name) const {
  for (const SceneTexture& t : entries)
    if (t.name == name) return &t;
  return nullptr;
}

Image quantized(const Image& image) {
  Image out = image;
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x) out.at(x, y) = quantized_color(out.at(x, y));
  return out;
}

Image checkerboard(glm::ivec2 size, glm::ivec2 squares, Color first, Color second) {
  Image image(size.x, size.y);
  const Color a = quantized_color(first), b = quantized_color(second);
  for (int y = 0; y < size.y; ++y)
    for (int x = 0; x < size.x; ++x) {
      const int sx = x * squares.x / size.x, sy = y * squares.y / size.y;
      image.at(x, y) = (sx + sy) % 2 == 0 ? a : b;
    }
  return image;
}

SceneTextures scene_textures(const Scene& scene) {
  SceneTextures out;
  const JsonNode list(scene.textures, scene.file, "textures");
  for (std::size_t i = 0; i < list.array_size(); ++i) {
    const JsonNode node = list.at(i);
    node.check_keys({"name", "file", "checkerboard", "gradient", "atlas", "cube"});
    SceneTexture texture;
    texture.name = node["name"].string();
    if (out.find(texture.name)) node["name"].fail("a second texture called \"" + texture.name + "\"");
    const int kinds = node.has("file") + node.has("checkerboard") + node.has("gradient") + node.has("atlas") +
                      node.has("cube");
    if (kinds != 1) node.fail("expected exactly one of file, checkerboard, gradient, atlas, cube");
    if (node.has("file")) texture.image = read_texture_file(node["file"], scene);
    if (node.has("checkerboard")) texture.image = procedural_checkerboard(node["checkerboard"]);
    if (node.has("gradient")) texture.image = procedural_gradient(node["gradient"]);
    if (node.has("atlas")) texture.image = procedural_atlas(node["atlas"], texture);
    if (node.has("cube")) parse_cube(node["cube"], scene, texture);
    out.entries.push_back(std::move(texture));
  }
  return out;
}

TexturingSetup texturing_setup(const ParameterValues& parameters) {
  TexturingSetup setup;
  setup.filter = parse_name(kFilterNames, parameters.text("filter")).value_or(Filter::Trilinear);
  setup.wrap = parse_name(kWrapNames, parameters.text("wrap")).value_or(WrapMode::Repeat);
  setup.interpolation = parse_name(barycentrics::kInterpolationNames, parameters.text("interpolation"))
                            .value_or(barycentrics::Interpolation::Perspective);
  setup.supersampling = std::stoi(parameters.text("supersampling"));
  return setup;
}

ChannelAgreement channel_agreement(const Image& a, const Image& b) {
  ChannelAgreement out;
  if (a.width() != b.width() || a.height() != b.height() || a.empty()) return out;
  double over1 = 0, over4 = 0, sum = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      int m = 0;
      for (int k = 0; k < 3; ++k) {
        const int d = std::abs(int{quantize_channel(a.at(x, y)[k])} - int{quantize_channel(b.at(x, y)[k])});
        m = std::max(m, d);
        sum += d;
      }
      out.max_steps = std::max(out.max_steps, m);
      over1 += m > 1;
      over4 += m > 4;
    }
  const double n = static_cast<double>(a.width()) * a.height();
  out.over_one = over1 / n;
  out.over_four = over4 / n;
  out.mean = sum / (3 * n);
  return out;
}

}  // namespace gfxlab::texturing
