#pragma once
// glTF 2.0 meshes (`.gltf` with its buffers, or `.glb`), read through tinygltf (Debian's
// libtinygltf-dev).
//
// The default scene's node tree is walked from its roots; every node with a mesh gives one part per
// primitive, its positions and normals taken to the node's world transform (parent * T R S, or the
// node's matrix), so a static file renders as its author placed it. A primitive brings POSITION,
// NORMAL and TEXCOORD_0 where present (FLOAT), its indices (unsigned byte, short or int) or none
// (then 0, 1, 2, ...), and its material's base colour factor (kd) and base colour texture (an image
// file next to the glTF) as the part's material. A mirroring transform flips the winding back.

#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "scene/mesh_file.h"

namespace gfxlab {

/// Loads a .gltf or .glb file's meshes as parts, one per node mesh primitive (see the file comment),
/// named "mesh name[.primitive k]" (or "meshes[i]"). Throws InputError naming the file and the
/// element (`meshes[0].primitives[1]`, `accessors[3]`, ...) for: what tinygltf cannot read (a missing
/// buffer or image file, bad JSON), an accessor, buffer view or buffer index out of range, an accessor
/// reaching past its buffer, a component type or type an attribute cannot have, a primitive that is
/// not triangles, sparse accessors, an embedded (buffer view or data URI) image, an extension the file
/// requires, and a file with no triangles.
std::vector<MeshFilePart> load_gltf_parts(const std::filesystem::path& path);

/// A node of a glTF file's default scene, as a rest pose (T, R, S; a node's matrix is split into
/// them). In GltfScene::nodes parents come before their children.
struct GltfNode {
  std::string name;  ///< the file's name, or "nodes[i]"
  int index = 0;     ///< the file's node index (for messages)
  int parent = -1;   ///< into GltfScene::nodes, -1 for a root
  glm::vec3 translation{0.0f};
  glm::vec4 rotation{0, 0, 0, 1};  ///< unit (x, y, z, w)
  glm::vec3 scale{1.0f};
  int mesh = -1;  ///< into GltfScene::meshes, or -1
  int skin = -1;  ///< into GltfScene::skins (its mesh is skinned), or -1
};

/// A skin: its joints (into GltfScene::nodes) and their inverse bind matrices (the identity where the
/// file gives none, as glTF says).
struct GltfSkin {
  std::string name;  ///< the file's name, or "skins[i]"
  std::vector<int> joints;
  std::vector<glm::mat4> inverse_binds;
};

/// One animation channel with its sampler's keys: a node's translation, rotation or scale.
struct GltfChannel {
  std::string element;                               ///< "animations[0].channels[2]"
  int node = 0;                                      ///< into GltfScene::nodes
  std::string path;                                  ///< "translation", "rotation" or "scale"
  std::string interpolation;                         ///< "STEP", "LINEAR" or "CUBICSPLINE"
  std::vector<float> times;                          ///< the sampler's input (not yet checked to increase)
  std::vector<glm::vec4> values;                     ///< one per key (rotations x, y, z, w)
  std::vector<glm::vec4> in_tangents, out_tangents;  ///< CUBICSPLINE only: one per key, per second
};

/// One of the file's animations.
struct GltfAnimation {
  std::string name;  ///< the file's name, or "animations[i]"
  std::vector<GltfChannel> channels;
};

/// A glTF file as a scene graph: its nodes unbaked, each mesh once in its own space (one part per
/// primitive, with its base colour factor and its JOINTS_0 / WEIGHTS_0; textures are not read), its
/// animations and its skins.
struct GltfScene {
  std::vector<GltfNode> nodes;
  std::vector<std::vector<MeshFilePart>> meshes;  ///< meshes[m]: mesh m's primitives (only those drawn)
  std::vector<std::string> mesh_names;            ///< the file's name of each, or "meshes[i]"
  std::vector<GltfAnimation> animations;
  std::vector<GltfSkin> skins;
  /// What the file holds that gfxlab does not use (extensions, morph targets, cameras), one line each
  /// naming the file.
  std::vector<std::string> notes;
};

/// Loads a .gltf or .glb file's default scene as a node tree with its meshes and animations. Throws
/// InputError naming the file and the element for everything load_gltf_parts rejects (textures
/// aside), and for: a node matrix that is no translation * rotation * scale, a channel whose node is
/// not in the default scene or has a matrix, a sampler or node index out of range, morph target
/// weights, an interpolation other than STEP, LINEAR and CUBICSPLINE, key times that are not SCALAR
/// FLOAT, values that are not VEC3 (VEC4 for rotations) FLOAT, value counts that do not fit the
/// key count (three a key for CUBICSPLINE: in-tangent, value, out-tangent), a skin's joint outside the
/// default scene, inverse bind matrices that are not MAT4 FLOAT or not one a joint, JOINTS_0 that is
/// not VEC4 of unsigned byte or short, WEIGHTS_0 that is not VEC4 of FLOAT or normalised unsigned byte or
/// short, and either without the other or with another count than POSITION.
GltfScene load_gltf_scene(const std::filesystem::path& path);

/// True for a path ending in .gltf or .glb (any case).
bool is_gltf_path(const std::filesystem::path& path);

}  // namespace gfxlab
