#pragma once
// A mesh file's parts: the faces that share one material, with what gfxlab reads of that material
// (scene/obj.h and scene/gltf.h make them; scene/objects.cpp turns each into a scene object).

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "scene/mesh.h"

namespace gfxlab {

/// What gfxlab reads of one material of a mesh file: an OBJ's .mtl (`mtllib` / `usemtl`) or a glTF
/// material (its base colour factor as kd, its base colour texture as map_kd).
struct MeshFileMaterial {
  std::string name;
  glm::vec3 kd{1, 1, 1};                ///< Kd, the diffuse colour (default white)
  glm::vec3 ks{0, 0, 0};                ///< Ks, the specular colour (default black)
  float ns = 32;                        ///< Ns, the specular exponent (default 32, as a scene's material)
  bool has_ks = false, has_ns = false;  ///< the file gave Ks / Ns
  std::filesystem::path map_kd;         ///< map_Kd (glTF: the base colour texture), resolved; empty: none
  /// An image the file holds itself (a .glb's buffer view, a data URI), still encoded (PNG, JPEG);
  /// map_kd then names it, "robot.glb#images[0]". Null: map_kd is a file.
  std::shared_ptr<const std::vector<unsigned char>> map_kd_bytes;
  std::string used_at;  ///< where it is used: "head.obj:12", "robot.gltf: materials[0]"
};

/// The faces of a mesh file that use one material (or none: `material` empty), as one triangle mesh.
struct MeshFilePart {
  Mesh mesh;
  std::optional<MeshFileMaterial> material;
  /// What the file holds that gfxlab does not use (extensions, skins, morph targets, cameras), one
  /// line each naming the file; on a file's first part only.
  std::vector<std::string> notes;
  /// A skinned glTF primitive's JOINTS_0 (whole numbers, as floats) and WEIGHTS_0, one a vertex;
  /// empty for every other part (module 08 reads them, load_gltf_scene).
  std::vector<glm::vec4> joints, weights;
};

/// ".obj", ".glb", ".ply", ...: the path's extension in lower case (the mesh readers' formats).
inline std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// A part's name in a scene: "(none)" for faces without a material, else the material's name.
inline std::string part_name(const MeshFilePart& part) {
  return part.material ? part.material->name : "(none)";
}

}  // namespace gfxlab
