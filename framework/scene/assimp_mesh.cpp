// PLY and STL through Assimp (see assimp_mesh.h).
#include "scene/assimp_mesh.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <string>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "core/errors.h"

namespace gfxlab {

namespace {

namespace fs = std::filesystem;

/// One Assimp mesh as a part (its triangles only); counts what is left out.
MeshFilePart part_of(const aiMesh& in, std::size_t& other_faces, bool& colours) {
  MeshFilePart part;
  Mesh& mesh = part.mesh;
  for (unsigned i = 0; i < in.mNumVertices; ++i)
    mesh.positions.emplace_back(in.mVertices[i].x, in.mVertices[i].y, in.mVertices[i].z);
  if (in.HasNormals())
    for (unsigned i = 0; i < in.mNumVertices; ++i)
      mesh.normals.emplace_back(in.mNormals[i].x, in.mNormals[i].y, in.mNormals[i].z);
  if (in.HasTextureCoords(0))
    for (unsigned i = 0; i < in.mNumVertices; ++i)
      mesh.uvs.emplace_back(in.mTextureCoords[0][i].x, in.mTextureCoords[0][i].y);
  colours = colours || in.HasVertexColors(0);
  for (unsigned f = 0; f < in.mNumFaces; ++f) {
    const aiFace& face = in.mFaces[f];
    if (face.mNumIndices != 3) {
      ++other_faces;
      continue;
    }
    for (unsigned k = 0; k < 3; ++k) mesh.indices.push_back(face.mIndices[k]);
  }
  return part;
}

/// Assimp 5.2's PLY reader loops for ever on a header without `end_header` (a file cut short, or
/// no PLY at all): such a file is refused before it is read.
void check_ply_header(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.rfind("ply", 0) != 0)
    throw InputError(path.string() + ": not a PLY file (it does not start with \"ply\")");
  if (head.find("\nend_header") == std::string::npos)
    throw InputError(path.string() + ": the PLY header has no end_header line (a file cut short?)");
}

}  // namespace

bool is_assimp_path(const fs::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".ply" || ext == ".stl";
}

std::vector<MeshFilePart> load_assimp_parts(const fs::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(file + ": mesh file not found");
  Assimp::Importer importer;
  // An STL's facet normals would keep every triangle's corners apart: drop them, then join the
  // corners that coincide. A PLY's vertex normals are kept (joining then leaves them apart).
  const bool stl = lower_extension(path) == ".stl";
  if (!stl) check_ply_header(path);
  unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType;
  if (stl) flags |= aiProcess_DropNormals;
  const aiScene* scene = importer.ReadFile(file, flags);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw InputError(file + ": Assimp: " + std::string(importer.GetErrorString()));
  std::vector<MeshFilePart> parts;
  std::size_t other_faces = 0;
  bool colours = false;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    MeshFilePart part = part_of(*scene->mMeshes[m], other_faces, colours);
    if (!part.mesh.indices.empty()) parts.push_back(std::move(part));
  }
  if (parts.empty()) throw InputError(file + ": no triangles (the file holds no faces)");
  if (colours)
    parts.front().notes.push_back(file +
                                  ": vertex colours ignored (the scene's `color` or `color_by` colours it)");
  if (other_faces > 0)
    parts.front().notes.push_back(file + ": " + std::to_string(other_faces) +
                                  " point and line primitive(s) ignored (triangles only)");
  return parts;
}

}  // namespace gfxlab
