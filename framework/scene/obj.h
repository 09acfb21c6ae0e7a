#pragma once
// Wavefront OBJ meshes (read through tinyobjloader).

#include <filesystem>

#include "scene/mesh.h"

namespace gfxlab {

/// Loads the faces of an OBJ file as one triangle mesh.
///
/// All shapes (o/g groups) are merged; polygons are triangulated; materials are ignored (no .mtl file is
/// read); a '#' starts a comment anywhere on a line. Each distinct position/uv/normal triple a face corner
/// names becomes one vertex, so corners that share all three share a vertex. Coordinates are taken as
/// written: no axis, winding or v flip, and normals are not renormalised. The mesh has normals (uvs) only
/// when every face corner names one; a file where some corners do and others do not is rejected.
///
/// Throws InputError, with a message that starts with `path`, when the file is missing or unreadable, when
/// a v/vn/vt coordinate is not a finite number or is missing (with its line), when a face names a vertex,
/// uv or normal that does not exist or has fewer than three corners (with its line), when tinyobjloader
/// reports an error or a geometry warning (its text, which may carry a line), and when the file has no
/// faces.
Mesh load_obj(const std::filesystem::path& path);

}  // namespace gfxlab
