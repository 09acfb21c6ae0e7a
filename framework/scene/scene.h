#pragma once
// Scenes: what a module renders, read from a JSON file (format: data/scenes/README.md).
//
// A scene asks only for what it uses. SceneNeeds is derived from its contents, and the framework
// sets up only those buffers and stages (no depth buffer for a 2D line scene, and so on).

#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <nlohmann/json_fwd.hpp>

#include "image/image.h"

namespace gfxlab {

/// A line endpoint in window coordinates (pixels, bottom-left origin) with its colour.
struct LineVertex {
  glm::vec2 position;
  Color color;
};

/// A 2D line segment from `start` to `end`; colours are interpolated along it.
struct Line {
  LineVertex start;
  LineVertex end;
};

/// A corner of a 2D triangle: window coordinates (pixels, bottom-left origin) and a colour.
struct Vertex2D {
  glm::vec2 position;
  Color color;
};

/// A triangle given in window coordinates (modules 02-04's 2D scenes), corners in either winding.
struct Triangle2D {
  std::array<Vertex2D, 3> corners;
};

/// What a scene uses, derived from its contents; the framework sets up only these.
struct SceneNeeds {
  bool lines = false;      ///< 2D line primitives
  bool triangles = false;  ///< 2D triangles (window coordinates)
  bool depth =
      false;  ///< 3D objects (a glTF animation's meshes, a module section's): a depth buffer and test
  bool normals = false;    ///< lit 3D objects: vertex normals
  bool uvs = false;        ///< textured objects: texture coordinates
  bool textures = false;   ///< texture images to decode and upload
  bool lights = false;     ///< light sources
  bool shadows = false;    ///< a light with `casts_shadows`: a shadow map per such light (module 07)
  bool animation = false;  ///< keyframed animation
  /// What the module sections present need (scene/sections.h ModuleSection::need), in key order.
  std::vector<std::string> sections;

  /// "lines" / "depth, normals, lights" ..., or "nothing" — for --verbose.
  std::string describe() const;
};

/// A section of a scene file kept as JSON until the module that reads it parses it (objects, lights,
/// ...). It holds its value behind a pointer, so that this header, which nearly every unit includes,
/// needs only <nlohmann/json_fwd.hpp>: the full <nlohmann/json.hpp> costs each unit that includes it
/// about two seconds of compile time. A unit that reads a section includes <nlohmann/json.hpp> and
/// uses it as a `const nlohmann::json&` (it converts) or through `->` and `*`.
class JsonSection {
 public:
  /// A null value (a section the file does not have).
  JsonSection();
  /// The given value (implicit, so that `scene.camera = json` reads as an assignment of JSON).
  JsonSection(nlohmann::json value);  // NOLINT(google-explicit-constructor)
  /// An empty array.
  static JsonSection array();

  JsonSection(const JsonSection& other);
  JsonSection& operator=(const JsonSection& other);
  JsonSection(JsonSection&& other);  ///< leaves `other` null JSON
  JsonSection& operator=(JsonSection&& other);
  ~JsonSection();

  const nlohmann::json& operator*() const { return *value_; }
  nlohmann::json& operator*() { return *value_; }
  const nlohmann::json* operator->() const { return value_.get(); }
  nlohmann::json* operator->() { return value_.get(); }
  operator const nlohmann::json&() const { return *value_; }  // NOLINT(google-explicit-constructor)

 private:
  std::unique_ptr<nlohmann::json> value_;  // never null
};

/// A loaded scene.
struct Scene {
  std::string name;         ///< file stem, e.g. "star"
  std::string file;         ///< the path it was loaded from (for messages)
  std::string description;  ///< one line from the file
  int width = 256;          ///< default image size; `--size` overrides
  int height = 256;
  Color background = Color(0, 0, 0, 1);
  std::vector<Line> lines;
  std::vector<Triangle2D> triangles;  ///< the `triangles` section, fans and grids expanded
  // Sections used by the 3D modules; kept as validated JSON until the module that reads them parses them.
  JsonSection objects = JsonSection::array();
  JsonSection lights = JsonSection::array();
  JsonSection textures = JsonSection::array();
  JsonSection camera;
  JsonSection animation;
  /// The module sections the file holds (scene/sections.h: each declared by the module that reads
  /// it, e.g. 09's `ray_tracing`, 10's `simulation`), by key, each a JSON object.
  std::map<std::string, JsonSection> sections;
  /// Named cameras beside `camera` (`views`: name -> camera keys that replace the file's), for
  /// `--view NAME` and the viewer's view list; null when the file names none.
  JsonSection views;
  /// How the camera and lights were moved from the file's (ViewOverride::describe), for --verbose;
  /// empty for the scene as loaded.
  std::string staging;

  /// What this scene uses.
  SceneNeeds needs() const;
  /// The module section `key` (a declared one), or null JSON when the file has none.
  const JsonSection& section(const std::string& key) const;
};

/// Loads a scene file. Throws InputError naming the file and the JSON path of the first bad value.
Scene load_scene(const std::filesystem::path& file);

/// Parses a scene from JSON; `file` is used in messages.
Scene parse_scene(const nlohmann::json& document, const std::string& file);

}  // namespace gfxlab
