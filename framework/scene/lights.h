#pragma once
// The `lights` section of a scene and the `material` of an object, parsed for the lit modules
// (05 shading, 06 texturing, 07 shadow maps). Format: data/scenes/README.md.
//
// Conventions (world space, linear RGB):
//  - A light's radiance reaching a point is `color * intensity`, times 1 / d^2 for point and spot
//    lights at distance d, times the spot's cone factor. Ambient light reaches every point equally.
//  - `direction` is the way the light travels (from a directional light or a spot towards the
//    scene), a unit vector; the vector towards the light is L = -direction.
//  - A spot is fully on inside `inner_degrees` from its axis, off outside `outer_degrees`, and goes
//    smoothly between (smoothstep of the cosines, as the notes).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json_fwd.hpp>

#include "scene/scene.h"

namespace gfxlab {

/// The four light types of the notes.
enum class LightType { Ambient, Directional, Point, Spot };

/// "ambient", "directional", "point", "spot".
const char* light_type_name(LightType type);

/// One light source.
struct Light {
  std::string name;  ///< from the file, or "lights[i]"
  LightType type = LightType::Point;
  glm::vec3 color{1, 1, 1};       ///< linear RGB, >= 0
  float intensity = 1;            ///< >= 0; may be huge (the stability suite's overflow case)
  glm::vec3 position{0, 0, 0};    ///< point and spot lights
  glm::vec3 direction{0, -1, 0};  ///< directional and spot lights: unit, the way the light travels
  float inner_degrees = 20;       ///< spot: full strength inside this angle from the axis
  float outer_degrees = 30;       ///< spot: no light outside this angle (inner <= outer <= 90)
  bool casts_shadows = false;     ///< module 07: this light gets a shadow map
  float shadow_near = 0.1f;       ///< module 07, spot: the near plane of its shadow frustum (> 0)
  float shadow_far = 100.0f;      ///< module 07, spot: the far plane of its shadow frustum (> shadow_near)
};

/// Parses the scene's `lights`. Throws InputError naming the scene file, the JSON path and the bad
/// value (an unknown type, a zero direction, a negative intensity, inner > outer, ...).
std::vector<Light> scene_lights(const Scene& scene);

/// How an object gets texture coordinates (module 06.1).
enum class UvProjection { Mesh, Planar, Cylindrical, Spherical };

/// "mesh", "planar", "cylindrical", "spherical".
const char* uv_projection_name(UvProjection projection);

/// An object's surface for the lit and textured modules. The diffuse colour kd is the object's
/// vertex colour (`color`, `colors`, `color_by`); the material adds the rest.
struct Material {
  bool has_ambient = false;            ///< when false, ka = kd (the vertex colour)
  glm::vec3 ambient{0, 0, 0};          ///< ka, when has_ambient
  glm::vec3 specular{0, 0, 0};         ///< ks
  float shininess = 32;                ///< the Phong / Blinn-Phong exponent, >= 0
  std::string texture;                 ///< a name from the scene's `textures`, or empty for none
  std::filesystem::path texture_file;  ///< a mesh file material's base colour texture (map_Kd) for module 06,
                                       ///< when `texture` is empty
  /// texture_file's encoded bytes when the mesh file holds the image itself (MeshFileMaterial::map_kd_bytes).
  std::shared_ptr<const std::vector<unsigned char>> texture_bytes;
  UvProjection uv_projection = UvProjection::Mesh;
  glm::vec2 uv_scale{1, 1};  ///< texture coordinates are multiplied by this (tiling)
  std::string environment;   ///< a cube map name from `textures`, or empty (module 06.6)
  float reflectivity = 0;    ///< in [0, 1]: how much of the environment is mixed in
};

/// Parses one object's `material` (a JSON object; null gives `base`) over `base` (the defaults, or
/// what an OBJ's .mtl says): each key given replaces base's value. `file` and `path` name it in
/// messages. Throws InputError for unknown keys and bad values.
Material parse_material(const nlohmann::json& material, const std::string& file, const std::string& path,
                        const Material& base = {});

}  // namespace gfxlab
