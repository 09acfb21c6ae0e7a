// Module 11's local operations (11.4, reference solutions) against the references' operations on the
// face list: each refusal case refused by the test it is meant for, refusals leaving every record as
// it was, flip four times the identity, and 10,000 random operations on four meshes, the solutions'
// half-edge mesh validating after each and walking as the references' face list says.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <random>
#include <string>

#include "modules/11_meshes/cases.h"
#include "modules/11_meshes/truth.h"

namespace gfxlab::meshes {
namespace {

/// The half-edge a -> b, made the edge's halfedge; the edge, or -1.
int aim(HalfEdgeMesh& m, int a, int b) {
  for (int h = 0; h < static_cast<int>(m.halfedges.size()); ++h)
    if (m.origin(h) == a && m.destination(h) == b) {
      m.edges[m.halfedges[h].edge].halfedge = h;
      return m.halfedges[h].edge;
    }
  return -1;
}

bool operate(HalfEdgeMesh& m, Operation op, int e) {
  switch (op) {
    case Operation::Flip:
      return flip_edge(m, e);
    case Operation::Split:
      return split_edge(m, e) >= 0;
    case Operation::Collapse:
      return collapse_edge(m, e) >= 0;
  }
  return false;
}

/// Each face's loop rotated to its smallest vertex (a removed face empty).
std::vector<std::vector<int>> loops_of(std::vector<std::vector<int>> loops) {
  for (std::vector<int>& l : loops)
    if (!l.empty()) std::rotate(l.begin(), std::min_element(l.begin(), l.end()), l.end());
  return loops;
}

std::vector<std::vector<int>> loops_of(const HalfEdgeMesh& m) {
  return loops_of(face_loops(m));
}

std::vector<std::vector<int>> loops_of(const IndexedMesh& m) {
  return loops_of(m.faces);
}

bool same_records(const HalfEdgeMesh& x, const HalfEdgeMesh& y) {
  if (x.vertices.size() != y.vertices.size() || x.edges.size() != y.edges.size() ||
      x.faces.size() != y.faces.size() || x.halfedges.size() != y.halfedges.size())
    return false;
  for (std::size_t i = 0; i < x.vertices.size(); ++i)
    if (x.vertices[i].halfedge != y.vertices[i].halfedge || x.vertices[i].position != y.vertices[i].position)
      return false;
  for (std::size_t i = 0; i < x.edges.size(); ++i)
    if (x.edges[i].halfedge != y.edges[i].halfedge) return false;
  for (std::size_t i = 0; i < x.faces.size(); ++i)
    if (x.faces[i].halfedge != y.faces[i].halfedge) return false;
  for (std::size_t i = 0; i < x.halfedges.size(); ++i) {
    const HalfEdge &p = x.halfedges[i], &q = y.halfedges[i];
    if (p.pair != q.pair || p.next != q.next || p.prev != q.prev || p.face != q.face ||
        p.origin != q.origin || p.edge != q.edge)
      return false;
  }
  return true;
}

struct RefusalCase {
  std::string name;
  IndexedMesh mesh;
  Operation op;
  int a, b;
  int test;  ///< the contract's test that refuses it
};

std::vector<RefusalCase> refusal_cases() {
  const IndexedMesh pillow = face_list({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 1}});
  const IndexedMesh holed = grid(4, 3, {{1, 1}}, false);
  return {
      {"flip a boundary edge", holed, Operation::Flip, 0, 1, 1},
      {"flip between quads", voxel_surface({{0, 0, 0}}), Operation::Flip, 0, 1, 2},
      {"flip at a valence-3 vertex", starred_icosahedron(), Operation::Flip, 11, 12, 3},
      {"flip a pillow's edge", pillow, Operation::Flip, 0, 1, 3},
      {"split between quads", voxel_surface({{0, 0, 0}}), Operation::Split, 0, 1, 1},
      {"collapse between quads", voxel_surface({{0, 0, 0}}), Operation::Collapse, 0, 1, 1},
      {"collapse a hanging triangle's edge", holed, Operation::Collapse, 9, 3, 2},
      {"collapse a lone triangle's edge", face_list({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}),
       Operation::Collapse, 0, 1, 2},
      {"collapse two triangles' diagonal (test 2 before 3)", grid(1, 1, {}, false), Operation::Collapse, 0, 3,
       2},
      {"collapse an interior edge between two boundaries", holed, Operation::Collapse, 1, 6, 3},
      {"collapse against the link condition", starred_icosahedron(), Operation::Collapse, 0, 11, 4},
      {"collapse a tetrahedron's edge", tetrahedron(), Operation::Collapse, 0, 1, 5},
      {"collapse a pillow's edge", pillow, Operation::Collapse, 0, 1, 5},
  };
}

TEST(MeshesOperations, EachRefusalCaseIsRefusedByItsTestAndLeavesEveryRecordAsItWas) {
  for (const RefusalCase& c : refusal_cases()) {
    IndexedMesh reference = c.mesh;
    EXPECT_EQ(reference_operation(reference, c.op, c.a, c.b), c.test) << c.name;
    EXPECT_EQ(reference.faces, c.mesh.faces) << c.name;
    HalfEdgeMesh m = given_half_edge(c.mesh, 3);
    const int e = aim(m, c.a, c.b);
    ASSERT_GE(e, 0) << c.name;
    const HalfEdgeMesh before = m;
    EXPECT_FALSE(operate(m, c.op, e)) << c.name;
    EXPECT_TRUE(same_records(before, m)) << c.name << ": a refusal changed the mesh";
  }
}

TEST(MeshesOperations, FlipFourTimesIsTheIdentityAndTwiceGivesBackTheFaceSet) {
  const IndexedMesh mesh = icosphere(1);
  HalfEdgeMesh m = given_half_edge(mesh, 5);
  const int e = aim(m, 0, 12);
  const std::vector<std::vector<int>> start = loops_of(m);
  ASSERT_TRUE(flip_edge(m, e));
  ASSERT_TRUE(flip_edge(m, e));
  std::vector<std::vector<int>> twice = loops_of(m), sorted_start = start;
  EXPECT_NE(twice, start) << "f0 and f1 swap";
  std::sort(twice.begin(), twice.end());
  std::sort(sorted_start.begin(), sorted_start.end());
  EXPECT_EQ(twice, sorted_start);
  ASSERT_TRUE(flip_edge(m, e));
  ASSERT_TRUE(flip_edge(m, e));
  EXPECT_EQ(loops_of(m), start);
  EXPECT_TRUE(validate(m).empty());
}

/// 10,000 random operations over four meshes (2,500 each; 600 each under the sanitizers, which run
/// several times slower: the full run is gfxlab_full_size_tests'), as the fuzz checks pick them (an
/// edge of the sorted edge list, a direction, an operation), on the solutions and on the references.
TEST(MeshesOperations, TenThousandRandomOperationsStayValidAndAgreeWithTheReferences) {
#if defined(GFXLAB_SANITIZER_BUILD)
  const int per_mesh = 600;
#else
  const int per_mesh = 2500;
#endif
  const std::vector<std::pair<std::string, IndexedMesh>> meshes = {
      {"icosphere", icosphere(1)},
      {"grid with holes", grid(6, 5, {{1, 1}, {4, 3}}, false)},
      {"torus", holed_slab(3, 3, {{1, 1}})},
      {"starred icosahedron", starred_icosahedron()},
  };
  int done[3] = {0, 0, 0}, refused[3] = {0, 0, 0};
  for (const auto& [name, start] : meshes) {
    // The torus's quads triangulated, so that every operation can run.
    IndexedMesh reference = triangulated(start);
    HalfEdgeMesh m = given_half_edge(reference, 17);
    std::mt19937 rng(29);
    for (int k = 0; k < per_mesh; ++k) {
      std::vector<std::pair<int, int>> edges;
      for (const std::vector<int>& f : reference.faces)
        for (std::size_t i = 0; i < f.size(); ++i) edges.push_back(std::minmax(f[i], f[(i + 1) % f.size()]));
      std::sort(edges.begin(), edges.end());
      edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
      const auto [u, v] = edges[rng() % edges.size()];
      const bool forward = rng() % 2 == 0;
      const int op = static_cast<int>(rng() % 3);
      const int a = forward ? u : v, b = forward ? v : u;
      const int outcome = reference_operation(reference, static_cast<Operation>(op), a, b);
      const int e = aim(m, a, b);
      ASSERT_GE(e, 0) << name << " op " << k;
      const bool solution_done = operate(m, static_cast<Operation>(op), e);
      ASSERT_EQ(solution_done, outcome == 0)
          << name << " op " << k << " (" << op << " " << a << " -> " << b << ")";
      (solution_done ? done : refused)[op] += 1;
      const std::vector<std::string> problems = validate(m);
      ASSERT_TRUE(problems.empty()) << name << " op " << k << ": " << problems.front();
      if (k % 25 == 24) {
        ASSERT_EQ(loops_of(m), loops_of(reference)) << name << " op " << k;
      }
    }
    for (std::size_t v = 0; v < reference.positions.size(); ++v) {
      if (m.vertices[v].halfedge < 0) continue;
      EXPECT_EQ(m.vertices[v].position, reference.positions[v]) << name << v;
    }
    const HalfEdgeMesh compacted = compact(m);
    EXPECT_TRUE(validate(compacted).empty()) << name;
  }
  // Every operation is done often, and flips and collapses refused often (a split refuses only
  // at a face that is not a triangle), so both sides of each are exercised.
  for (int op = 0; op < 3; ++op) EXPECT_GT(done[op], per_mesh / 5) << op;
  EXPECT_GT(refused[0], per_mesh / 25);
  EXPECT_GT(refused[2], per_mesh / 25);
  std::cout << "done (flip, split, collapse): " << done[0] << ", " << done[1] << ", " << done[2]
            << "; refused: " << refused[0] << ", " << refused[1] << ", " << refused[2] << "\n";
}

TEST(MeshesOperations, CompactDropsTheRemovedRecordsAndKeepsTheSurface) {
  HalfEdgeMesh m = given_half_edge(icosphere(1), 9);
  ASSERT_GE(collapse_edge(m, aim(m, 0, 12)), 0);
  const HalfEdgeMesh c = compact(m);
  EXPECT_TRUE(validate(c).empty());
  EXPECT_EQ(c.vertices.size(), 41u);
  EXPECT_EQ(c.faces.size(), 78u);
  EXPECT_EQ(c.edges.size(), 117u);
  EXPECT_EQ(c.halfedges.size(), 234u);
  const Topology t = topology(c);
  EXPECT_EQ(t.euler_characteristic, 2);
}

}  // namespace
}  // namespace gfxlab::meshes
