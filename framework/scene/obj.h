#pragma once
// Wavefront OBJ meshes (read through tinyobjloader).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/mesh.h"
#include "scene/mesh_file.h"

namespace gfxlab {

/// Loads an OBJ file split by material: one part for each material its faces use (in the order of
/// first use), plus one for faces before any usemtl. Each part's mesh is built as load_obj builds the
/// whole file's. Materials come from the `mtllib` files, looked for beside the OBJ.
///
/// Besides load_obj's errors, throws InputError naming the OBJ line when an mtllib file is missing, a
/// usemtl names a material no mtllib defines, or a used material's map_Kd texture file is missing
/// (with the .mtl that names it and where it was looked for).
std::vector<MeshFilePart> load_obj_parts(const std::filesystem::path& path);

/// Loads the faces of an OBJ file as one triangle mesh.
///
/// All shapes (o/g groups) are merged; polygons are triangulated; materials are ignored (no .mtl file is
/// read: load_obj_parts reads them); a '#' starts a comment anywhere on a line. Each distinct
/// position/uv/normal triple a face corner names becomes one vertex, so corners that share all three share a
/// vertex. Coordinates are taken as written: no axis, winding or v flip, and normals are not renormalised.
/// The mesh has normals (uvs) only when every face corner names one; a file where some corners do and others
/// do not is rejected.
///
/// Throws InputError, with a message that starts with `path`, when the file is missing or unreadable, when
/// a v/vn/vt coordinate is not a finite number or is missing (with its line), when a face names a vertex,
/// uv or normal that does not exist or has fewer than three corners (with its line), when tinyobjloader
/// reports an error or a geometry warning (its text, which may carry a line), and when the file has no
/// faces.
Mesh load_obj(const std::filesystem::path& path);

}  // namespace gfxlab
