#pragma once
// PLY (ASCII and binary, as the Stanford scans come) and STL (ASCII and binary) meshes, read with
// Assimp (Debian's libassimp-dev: a well-kept reader of both, where a hand-written one would have to
// learn every header variant real scans use). Each of the file's meshes becomes one part, in the
// file's coordinates; faces are triangulated.

#include <filesystem>
#include <vector>

#include "scene/mesh_file.h"

namespace gfxlab {

/// True for a path ending in .ply or .stl (any case): the formats load_assimp_parts reads.
bool is_assimp_path(const std::filesystem::path& path);

/// The file's meshes as parts without materials (PLY and STL have none): positions, normals where
/// the file gives them at every vertex (a PLY's nx ny nz; an STL's facet normals are dropped, so its
/// triangles share their corners and the framework computes smooth normals), texture coordinates
/// where a PLY has them, and the triangles. What the file holds that gfxlab does not read (vertex
/// colours, points and lines) is a note on the first part. Throws InputError naming the file:
/// missing, unreadable (Assimp's own message), or without triangles.
std::vector<MeshFilePart> load_assimp_parts(const std::filesystem::path& path);

}  // namespace gfxlab
