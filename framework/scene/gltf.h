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
#include <vector>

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

/// True for a path ending in .gltf or .glb (any case).
bool is_gltf_path(const std::filesystem::path& path);

}  // namespace gfxlab
