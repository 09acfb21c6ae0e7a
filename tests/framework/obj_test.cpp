#include "scene/obj.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <glm/geometric.hpp>

#include "core/errors.h"
#include "support/build_paths.h"

namespace gfxlab {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// Writes `text` to testing::test_tmp()/obj/<name> and returns the path.
std::filesystem::path write_obj(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::path(testing::test_tmp()) / "obj";
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The message load_obj throws for `path` (the test fails when it loads).
std::string load_error(const std::filesystem::path& path) {
  try {
    load_obj(path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << path << " loaded, but should have been rejected";
  return "";
}

// A cube of edge 2 with per-face normals and one uv square per face, quads CCW seen from outside.
const char* const kCubeObj = R"(# a cube with normals and uvs
o cube
v -1 -1 -1
v  1 -1 -1
v  1  1 -1
v -1  1 -1
v -1 -1  1
v  1 -1  1
v  1  1  1
v -1  1  1
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn  0  0  1
vn  0  0 -1
vn  1  0  0
vn -1  0  0
vn  0  1  0
vn  0 -1  0
f 5/1/1 6/2/1 7/3/1 8/4/1
f 2/1/2 1/2/2 4/3/2 3/4/2
f 6/1/3 2/2/3 3/3/3 7/4/3
f 1/1/4 5/2/4 8/3/4 4/4/4
f 8/1/5 7/2/5 3/3/5 4/4/5
f 1/1/6 2/2/6 6/3/6 5/4/6
)";

TEST(Obj, LoadsACubeWithNormalsAndUvs) {
  const Mesh mesh = load_obj(write_obj("cube.obj", kCubeObj));
  // Every corner names a distinct (position, uv, normal) triple: 6 faces x 4 corners.
  EXPECT_EQ(mesh.positions.size(), 24u);
  EXPECT_EQ(mesh.triangle_count(), 12u);
  ASSERT_TRUE(mesh.has_normals());
  ASSERT_TRUE(mesh.has_uvs());
  EXPECT_EQ(bounds(mesh).min, glm::vec3(-1.0f));
  EXPECT_EQ(bounds(mesh).max, glm::vec3(1.0f));
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t a = mesh.indices[3 * t], b = mesh.indices[3 * t + 1], c = mesh.indices[3 * t + 2];
    const glm::vec3 face =
        glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
    // Nothing is flipped: the file's CCW faces agree with its outward normals.
    EXPECT_GT(glm::dot(face, mesh.normals[a]), 0.0f) << "triangle " << t;
    EXPECT_GT(glm::dot(mesh.positions[a], mesh.normals[a]), 0.0f) << "triangle " << t;
  }
  for (const glm::vec2& uv : mesh.uvs) {
    EXPECT_TRUE(uv == glm::vec2(0, 0) || uv == glm::vec2(1, 0) || uv == glm::vec2(1, 1) ||
                uv == glm::vec2(0, 1));
  }
}

TEST(Obj, SharesVerticesAndMergesShapes) {
  const Mesh mesh = load_obj(write_obj("two_shapes.obj",
                                       "o first\r\nv 0 0 0\r\nv 1 0 0\r\nv 1 1 0\r\nv 0 1 0\r\nf 1 2 3 4\r\n"
                                       "o second\r\nv 0 0 1 # a comment\r\nf -1 1 2 # relative index\r\n"
                                       "mtllib missing.mtl\r\nusemtl nothing\r\n"));
  EXPECT_EQ(mesh.positions.size(), 5u);  // the quad's four corners, shared by its two triangles, plus one
  EXPECT_EQ(mesh.triangle_count(), 3u);
  EXPECT_FALSE(mesh.has_normals());
  EXPECT_FALSE(mesh.has_uvs());
}

TEST(Obj, AFileCutShortIsNotedByItsMissingLineEndOrItsOwnCounts) {
  const std::string square = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n";
  // As MeshLab writes them; a cut at a line end leaves only the counts to tell.
  const auto cut = write_obj("cut.obj", "# Vertices: 4\n# Faces: 3\n" + square);
  const std::vector<MeshFilePart> parts = load_obj_parts(cut);
  ASSERT_EQ(parts[0].notes.size(), 1u);
  EXPECT_THAT(parts[0].notes[0], HasSubstr("cut.obj: a comment says 3 faces, the file has 2: cut short?"));
  const auto no_end =
      write_obj("no_line_end.obj", "# 4 vertices, 2 faces\n" + square.substr(0, square.size() - 1));
  const std::vector<MeshFilePart> ended = load_obj_parts(no_end);
  ASSERT_EQ(ended[0].notes.size(), 1u);
  EXPECT_THAT(ended[0].notes[0], HasSubstr("no_line_end.obj:7: the last line has no line end"));
  EXPECT_TRUE(load_obj_parts(write_obj("whole.obj", "# 4 vertices, 2 faces\n" + square))[0].notes.empty());
}

TEST(Obj, MissingFileNamesThePath) {
  const std::filesystem::path path = std::filesystem::path(testing::test_tmp()) / "obj" / "no_such_mesh.obj";
  const std::string message = load_error(path);
  EXPECT_THAT(message, StartsWith(path.string()));
  EXPECT_THAT(message, HasSubstr("not found"));
}

TEST(Obj, FaceIndexPastTheLastVertexIsRejected) {
  const auto path = write_obj("bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  const std::string message = load_error(path);
  EXPECT_THAT(message, StartsWith(path.string() + ":4:"));
  EXPECT_THAT(message, HasSubstr("vertex 9"));
  EXPECT_THAT(message, HasSubstr("3 vertices"));
}

TEST(Obj, OtherBadIndicesAreRejected) {
  EXPECT_THAT(load_error(write_obj("relative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -9\n")),
              HasSubstr(":4: face corner '-9' names vertex -9"));
  EXPECT_THAT(load_error(write_obj("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")),
              HasSubstr("OBJ indices start at 1"));
  EXPECT_THAT(load_error(write_obj("bad_uv.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n")),
              HasSubstr(":5: face corner '2/2' names uv 2"));
  EXPECT_THAT(load_error(write_obj("bad_normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n")),
              HasSubstr("names normal 1, but the file has 0 normals"));
  EXPECT_THAT(load_error(write_obj("word.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 three\n")),
              HasSubstr("not an integer"));
  EXPECT_THAT(load_error(write_obj("two_corners.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n")),
              HasSubstr(":3: a face needs at least 3 corners"));
}

TEST(Obj, GarbageNumberIsRejectedWithItsLine) {
  const auto path = write_obj("garbage.obj", "v 0 0 0\nv 1 abc 0\nv 0 1 0\nf 1 2 3\n");
  const std::string message = load_error(path);
  EXPECT_THAT(message, StartsWith(path.string() + ":2:"));
  EXPECT_THAT(message, HasSubstr("'abc' is not a number"));
  EXPECT_THAT(load_error(write_obj("trailing.obj", "v 0 0 0\nv 1 0 0\nv 0 1.5x 0\nf 1 2 3\n")),
              HasSubstr(":3: '1.5x' is not a number"));
  EXPECT_THAT(load_error(write_obj("short.obj", "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")),
              HasSubstr(":1: a v line needs 3 to 6 numbers, this one has 2"));
  EXPECT_THAT(load_error(write_obj("bad_vt.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt u v\nf 1/1 2/1 3/1\n")),
              HasSubstr(":4: 'u' is not a number (in a vt line)"));
}

TEST(Obj, NonFiniteVertexIsRejected) {
  const auto path = write_obj("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  const std::string message = load_error(path);
  EXPECT_THAT(message, StartsWith(path.string() + ":3:"));
  EXPECT_THAT(message, HasSubstr("'nan' is not finite"));
  EXPECT_THAT(load_error(write_obj("inf.obj", "v 0 0 0\nv 1 0 inf\nv 0 1 0\nf 1 2 3\n")),
              HasSubstr("not finite"));
  EXPECT_THAT(load_error(write_obj("huge.obj", "v 0 0 0\nv 1 0 1e999\nv 0 1 0\nf 1 2 3\n")),
              HasSubstr("'1e999' is out of range"));
  EXPECT_THAT(load_error(write_obj("too_big.obj", "v 0 0 0\nv 1 0 -1e300\nv 0 1 0\nf 1 2 3\n")),
              HasSubstr(":2: coordinate '-1e300' is out of range"));
}

TEST(Obj, FileWithoutFacesIsRejected) {
  const auto path = write_obj("no_faces.obj", "# just points\nv 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n");
  const std::string message = load_error(path);
  EXPECT_THAT(message, StartsWith(path.string()));
  EXPECT_THAT(message, HasSubstr("no faces"));
  EXPECT_THAT(load_error(write_obj("empty.obj", "")), HasSubstr("no faces"));
}

TEST(Obj, TinyobjloaderErrorsArePassedOnWithTheirLine) {
  // "1/" passes our corner check but tinyobjloader rejects the empty uv index.
  const auto path = write_obj("empty_uv.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/ 2/ 3/\n");
  const std::string message = load_error(path);
  EXPECT_THAT(message, StartsWith(path.string() + ": tinyobjloader:"));
  EXPECT_THAT(message, HasSubstr("line 4"));
}

TEST(Obj, CornersWithAndWithoutNormalsAreRejected) {
  const std::string message =
      load_error(write_obj("mixed.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1 3 2\n"));
  EXPECT_THAT(message, HasSubstr("some face corners name a normal and others do not"));
}

}  // namespace
}  // namespace gfxlab
