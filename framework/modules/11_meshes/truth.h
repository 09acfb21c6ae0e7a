#pragma once
// Module 11's own references, in double precision, for the grader, the sweep and the tests. They use
// none of the student's code (the grader links none) and none of the solutions' approach: no hash map
// and no half-edge walk. Each works from the indexed mesh's face list directly, by sorting, std::map
// and union-find, so that a bug in one way of thinking about the mesh does not hide in both.
//
// The words are the lecture's. A face's corner at vertex v has two neighbours in the face: n, the
// vertex after v (the face runs v -> n), and p, the one before it (the face runs p -> v). The faces
// around v are its corners; two of them share an edge when one's n is the other's p.

#include <optional>
#include <utility>
#include <vector>

#include "contracts/meshes.h"
#include "modules/11_meshes/cases.h"

namespace gfxlab::meshes {

/// 11.1's weld, by the contract's rule (corners in soup order, each joining the lowest-numbered
/// vertex within `tolerance`, degenerate triangles left out).
///  - tolerance 0: the corners sorted by position (-0.0 read as 0.0), equal positions grouped, the
///    groups numbered in the order of their first corner (the vertex takes that corner's attributes).
///  - tolerance > 0: each corner compared with every vertex made so far, O(n^2): only for small
///    soups (up to about 20,000 corners).
IndexedMesh reference_weld(const std::vector<Corner>& soup, double tolerance);

/// A defect build_half_edge must throw for, with the fields MeshError carries.
struct ReferenceDefect {
  Defect defect;
  int face = -1, vertex_a = -1, vertex_b = -1;
};

/// The first defect of `mesh` in the contract's order (11.2: each face alone, then each face's edges,
/// then each vertex's fans), or nothing when it has a half-edge mesh. The edges are counted in a
/// std::map; a vertex's fans are the groups of its corners linked through shared neighbours.
std::optional<ReferenceDefect> reference_defect(const IndexedMesh& mesh);

/// 11.3's one-ring of v in a mesh with no defect, in the walk's order h = next(pair(h)) (clockwise
/// seen from the front): from neighbour x to the n of the corner whose p is x.
///  - On a boundary: from the destination of v's outgoing boundary half-edge (the p no corner has as
///    its n) to the n no corner has as its p, as the contract's walk from vertices[v].halfedge goes.
///  - Inside: from v's smallest neighbour (the contract lets the walk start at any outgoing
///    half-edge; the caller rotates the other ring to start at its smallest vertex to compare).
/// Empty for an isolated vertex. One pass over the face list per call.
std::vector<int> reference_one_ring(const IndexedMesh& mesh, int v);

/// 11.3's boundary loops of a mesh with no defect: the boundary half-edge b -> a of each face edge
/// a -> b that no face runs back, linked by next (u -> v to the one out of v), each loop as its
/// origins. Canonical order (the contract allows any): each loop from its smallest vertex, the loops
/// by that vertex.
std::vector<std::vector<int>> reference_boundary_loops(const IndexedMesh& mesh);

/// 11.3's topology of a mesh with no defect: V and the isolated vertices from the face list, E the
/// undirected edges, F, B from reference_boundary_loops, C by union-find over each face's vertices
/// (the same pieces as through shared edges, since no vertex is an hourglass), chi and the genus.
Topology reference_topology(const IndexedMesh& mesh);

/// 11.3's vertex normals of a mesh with no defect, face by face: each corner (v, n, p) adds the unit
/// vector along cross(n - v, p - v) weighted by atan2(|cross|, dot) to v (a zero cross adds nothing).
/// Then (0, 0, 1) where nothing was added, the largest-angle corner's unit normal where the sum is no
/// longer than 1e-12 (on a tie, the corner of the lowest-numbered face, as the contract says), else
/// the normalised sum.
std::vector<Vec3> reference_vertex_normals(const IndexedMesh& mesh);

/// 11.4's operation `op` on the edge whose half-edge h runs a -> b (or b -> a, when no face runs
/// a -> b: the contract takes the pair of a boundary half-edge), by the contract's rules, on the
/// face list itself: f0 is the face with a -> b, f1 the one with b -> a; a removed face becomes
/// empty and a removed vertex is one in no face (its position stays). Neighbours, boundary edges
/// and faces are found by scanning the face list (a std::map of its directed edges, made afresh).
/// Returns 0 when it was done, else the number of the contract's test that refused it: flip 1 (a
/// boundary edge), 2 (not triangles), 3 (c and d the same or joined); split 1 (not triangles);
/// collapse 1-5 in the contract's order. An edge that is not in the mesh is refused with -1.
int reference_operation(IndexedMesh& mesh, Operation op, int a, int b);

/// 11.5's one step of Loop subdivision of a triangle mesh, from the face list: `edges` names each
/// edge's two vertices in the half-edge mesh's edge order (the odd vertex of edges[e] is number
/// V + e), `options.creases` is by that order; face f's loop is mesh.faces[f] as listed. Neighbours,
/// the third vertices and the boundary come from a std::map of the directed edges.
IndexedMesh reference_loop_subdivide(const IndexedMesh& mesh, const std::vector<std::pair<int, int>>& edges,
                                     const LoopOptions& options);

/// 11.5's limit positions, each from the left eigenvector for eigenvalue 1 of its vertex's own
/// subdivision matrix, found numerically (power iteration, not the closed form): for a smooth vertex
/// of valence n the (n + 1) x (n + 1) matrix of its even rule and its ring's odd rules; along a
/// crease or the boundary the 3 x 3 matrix of the B-spline rules; a corner and an isolated vertex
/// stay. A dart (one sharp edge) is given the smooth matrix's answer, as the contract's formula.
std::vector<Vec3> reference_limit_positions(const IndexedMesh& mesh,
                                            const std::vector<std::pair<int, int>>& edges,
                                            const LoopOptions& options);

/// 11.6's simplification by the contract's rule, on the face list: each vertex's quadric summed from
/// its faces' planes and its boundary edges' perpendicular planes (as 4 x 4 sums of p p^T); then
/// round after round every edge's best point and cost computed afresh (no queue), the edges tried
/// cheapest first (ties by their vertex pair) with reference_operation's collapse until one is done,
/// the kept vertex moved to that edge's point and given the two quadrics' sum; until at most
/// `target_faces` faces are left or none can be collapsed. O(F^2 log F): for the checks' small meshes.
IndexedMesh reference_simplify(const IndexedMesh& mesh, int target_faces);

}  // namespace gfxlab::meshes
