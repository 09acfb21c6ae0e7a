#pragma once
// Module 11's meshes and soups made in code: the cases its checks and tests run the student's
// functions on (closed and open surfaces of known topology, polygons, extreme valences, each kind of
// defect), and the check's own half-edge builder that the traversal checks (11.3) hand the
// student's functions, so that a wrong 11.2 does not cost 11.3.

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "contracts/meshes.h"

namespace gfxlab::meshes {

/// A face list with positions only (the attribute arrays left empty).
IndexedMesh face_list(std::vector<Vec3> positions, std::vector<std::vector<int>> faces);

/// A tetrahedron (closed: chi 2, genus 0), faces CCW from outside.
IndexedMesh tetrahedron();

/// The surface of a union of unit cubes at integer cells (x, y, z): one quad per cube face that
/// meets empty space, CCW from outside, vertices shared. Cells must not touch along an edge or at a
/// corner only (the surface would not be a manifold). One cube is a sphere; a 3 x 3 ring a torus;
/// a 3 x 5 slab with two holes a two-holed torus.
IndexedMesh voxel_surface(const std::vector<std::array<int, 3>>& cells);

/// A slab of w x h unit cubes, one layer thick, with the cubes at `holes` (x, y) left out: a
/// surface of genus holes.size() when the holes are apart and off the rim.
IndexedMesh holed_slab(int w, int h, const std::vector<std::array<int, 2>>& holes);

/// An icosahedron of radius 1, its faces split `subdivisions` times into four, pushed onto the
/// sphere (closed, genus 0; valence 5 at the 12 first vertices, 6 elsewhere).
IndexedMesh icosphere(int subdivisions);

/// A disk: a centre vertex (0) and `spokes` rim vertices, one triangle per spoke (valence `spokes`
/// at the centre; one boundary loop).
IndexedMesh fan_disk(int spokes);

/// An open grid of (w + 1) x (h + 1) vertices in the z = 0 plane, each cell two triangles (or one
/// quad when `quads`), with the cells at `holes` (x, y) left out: one boundary loop plus one a hole
/// (holes apart and off the rim).
IndexedMesh grid(int w, int h, const std::vector<std::array<int, 2>>& holes, bool quads);

/// 11.4's three local operations (the checks' and the references' name for them).
enum class Operation { Flip, Split, Collapse };

/// `a` and `b` as one mesh (b's vertices numbered after a's).
IndexedMesh disjoint_union(const IndexedMesh& a, const IndexedMesh& b);

/// A face list that breaks one rule of build_half_edge; `defect` is what it must report, at `face`,
/// `vertex_a` and `vertex_b`.
struct DefectCase {
  std::string name;
  IndexedMesh mesh;
  Defect defect;
  int face = -1, vertex_a = -1, vertex_b = -1;
};

/// One case of each defect, some of them with a later defect too (the order of the contract's
/// steps decides which is reported).
std::vector<DefectCase> defect_cases();

/// `mesh`'s faces as a soup (triangle fans of its faces), with attributes made from the position,
/// the triangles shuffled by `seed` (0: in order) and each triangle's corners rotated.
std::vector<Corner> soup_of(const IndexedMesh& mesh, std::uint32_t seed);

/// The check's own half-edge mesh of a face list with no defect, made without the student's 11.2
/// (sorted edges, not the reference's method), its half-edges and edges numbered in an order shuffled
/// by `seed`, each interior vertex's halfedge a shuffled one of its outgoing ones: a traversal that
/// assumes an order (pair = h ^ 1, boundary half-edges last) fails on it.
HalfEdgeMesh given_half_edge(const IndexedMesh& mesh, std::uint32_t seed);

/// An open grid of n x n cells (two triangles each) over [0, 1]^2, lifted into the bump
/// z = 0.15 sin(2 pi x) cos(2 pi y): a curved surface with a boundary, for the simplification checks.
IndexedMesh bumpy_grid(int n);

/// Each face's loop by next from its halfedge, by face number (a removed face's empty); the mesh
/// must validate (the walks end).
std::vector<std::vector<int>> face_loops(const HalfEdgeMesh& mesh);

/// Each face of `mesh` fanned into triangles from its first vertex (triangles kept as they are).
IndexedMesh triangulated(const IndexedMesh& mesh);

/// An icosahedron whose face 0 is three triangles around a new vertex 12 (valence 3).
IndexedMesh starred_icosahedron();

/// The live faces of a half-edge mesh as a face list (each face's loop by next; removed faces and
/// records left out, the positions as they are, vertices in no face included).
IndexedMesh live_face_list(const HalfEdgeMesh& mesh);

/// Newell's normal of the loop of `positions` named by `loop`: the sum of cross(p_k, p_k+1), twice
/// the loop's vector area (zero for a degenerate loop; the caller normalises it).
Vec3 newell_normal(const std::vector<Vec3>& positions, const std::vector<int>& loop);

/// The creases of a mesh by its dihedral angles: for each of `edges` (vertex pairs, in the order
/// LoopOptions::creases takes), 1 when exactly two faces meet there and their unit normals (Newell's)
/// are more than `degrees` apart, else 0 (a boundary edge is sharp anyway). All 0 for degrees 0 or
/// less.
std::vector<char> creases_by_angle(const IndexedMesh& mesh, const std::vector<std::pair<int, int>>& edges,
                                   double degrees);

/// The triangles of a mesh (each face fanned from its first vertex) in a uniform grid, for the
/// nearest one to a point: exact point-triangle distances, the grid only skipping the cells that
/// cannot hold a nearer one. About cbrt(T) cells along the longest side; a query searches shells
/// of cells around the point's until the nearest found is closer than any cell left.
class NearestTriangle {
 public:
  /// The grid of `mesh`'s triangles (a face of n vertices is n - 2 triangles; a point as a face
  /// {v, v, v} is a triangle too, whose distance is the point's).
  explicit NearestTriangle(const IndexedMesh& mesh);

  /// The nearest triangle to `p`: its distance, and its number in fan order (faces in order,
  /// triangles (f0, fk, fk+1) within each). Distance infinity and number -1 for a mesh of no faces.
  struct Hit {
    double distance;
    long triangle;
  };
  Hit nearest(const Vec3& p) const;

 private:
  std::vector<std::array<Vec3, 3>> triangles_;
  Vec3 origin_{0.0};
  double cell_ = 1;
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<std::uint32_t> first_, members_;  ///< cell c's triangles: members_[first_[c] .. first_[c + 1])
  std::array<int, 3> cell_of(const Vec3& p) const;
};

/// The symmetric Hausdorff distance between two triangle meshes, sampled both ways: the points of
/// a barycentric grid of `samples` steps a side on every triangle of each (its corners included), each
/// point's distance to the nearest triangle of the other (exact point-triangle distances, found
/// through NearestTriangle), the largest of them all. 0 when both are empty; infinity when only one is.
double hausdorff_distance(const IndexedMesh& a, const IndexedMesh& b, int samples);

}  // namespace gfxlab::meshes
