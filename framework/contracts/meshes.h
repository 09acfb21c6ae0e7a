#pragma once
// Module 11 — Polygon meshes. The student's contract: the functions declared here are the ones you
// write, in assignments/11_meshes/ (C++). Do not change this file.
//
// The CPU version draws with your rasterizer of modules 02-04
// (framework/modules/software_pipeline/pipeline.h); the GL version draws the same mesh on the GL
// pipeline. Both draw what your functions made of the scene's meshes: your welded vertices, your
// half-edges (each edge one line of the wireframe, boundaries in red), your vertex normals.
//
// The lecture's path: a triangle soup (three corners per triangle, each with its own copy of the
// position), then an indexed mesh (a vertex list and a face list: the topology apart from the
// geometry), then the half-edge mesh, where each edge is two half-edges running opposite ways and
// every question about neighbours is a short walk:
//   around a face:    h = next(h)        the face's half-edges, counter-clockwise seen from the front
//   around a vertex:  h = next(pair(h))  the vertex's outgoing half-edges, clockwise seen from the front
//
// Conventions (every function below):
//  - Indices, not pointers: a vertex, edge, face or half-edge is its position in its array; -1 is
//    "none". Positions are double precision and finite (the framework refuses a soup or a mesh with a
//    NaN or infinite coordinate before it calls you, naming the file and the vertex).
//  - A face lists its vertices counter-clockwise seen from its front (GL's glFrontFace(GL_CCW)); for
//    a closed surface the front is the outside.
//  - Half-edge h of face f runs from origin(h) to origin(next(h)) along f's loop; pair(h) runs back
//    along the same edge. Where an edge has one face only (a boundary edge), its other half-edge is a
//    boundary half-edge: face -1. The boundary half-edges of one hole form a loop by next, as a face's
//    do (next of a boundary half-edge u->v is the boundary half-edge that starts at v).
//  - A vertex's halfedge is one of its outgoing half-edges; for a vertex on a boundary it is its
//    outgoing boundary half-edge (then the walk around it starts at the boundary and ends there). An
//    isolated vertex (in no face) has halfedge -1.
//  - The half-edge mesh keeps the indexed mesh's numbering of vertices and faces (vertex i is
//    positions[i], face f is faces[f]), and face f's halfedge runs from faces[f][0] to faces[f][1].
//    Half-edges and edges may be numbered in any order.

#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace gfxlab::meshes {

using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;

// ---- 11.1: soup to indexed mesh -------------------------------------------------------------------

/// One corner of a soup triangle, with its own copy of every attribute.
struct Corner {
  Vec3 position{0.0};
  Vec3 normal{0.0};  ///< (0, 0, 0) when the mesh had none
  Vec2 uv{0.0};
  Vec3 color{1.0};
};

/// A vertex list and a face list. The attribute arrays are parallel to positions (one entry each).
struct IndexedMesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<Vec2> uvs;
  std::vector<Vec3> colors;
  std::vector<std::vector<int>> faces;  ///< each a loop of at least 3 vertex indices, CCW from the front
};

/// 11.1: welds a triangle soup (corners 3t, 3t + 1, 3t + 2 make triangle t) into an indexed mesh.
///  - Corners are taken in soup order. A corner joins the lowest-numbered vertex made so far whose
///    position is within `tolerance` of the corner's (Euclidean distance <= tolerance; tolerance 0:
///    coordinates exactly equal, so -0.0 and 0.0 are the same); when there is none it becomes a new
///    vertex, numbered next. A vertex keeps the position and the attributes of its first corner.
///  - Triangle t becomes the face {v0, v1, v2} of its corners' vertices, in soup order, except a
///    triangle two of whose corners joined one vertex: it is left out (a degenerate).
///  - tolerance is 0 or at least 1e-9 times the soup's largest absolute coordinate (the framework
///    holds this), and the soup's size is a multiple of 3.
///  - It must take about linear time: a 300,000-corner soup welds in well under a second (a spatial
///    hash, or a grid of cells 2 tolerance wide, so that a vertex within the tolerance is in the corner's
///    cell or a neighbour even after rounding); comparing every corner with every vertex does not.
IndexedMesh weld(const std::vector<Corner>& soup, double tolerance);

// ---- 11.2: the half-edge mesh ---------------------------------------------------------------------

/// The lecture's half-edge, as indices.
struct HalfEdge {
  int pair = -1;    ///< the half-edge running the other way along the same edge
  int next = -1;    ///< the next half-edge of the same face (or boundary loop)
  int prev = -1;    ///< the previous one: next(prev(h)) == h
  int face = -1;    ///< the face it bounds, -1 for a boundary half-edge
  int origin = -1;  ///< the vertex it starts at
  int edge = -1;    ///< the edge it is half of
};

struct Vertex {
  Vec3 position{0.0};
  int halfedge = -1;  ///< outgoing; the boundary one on a boundary; -1 when isolated
};

struct Edge {
  int halfedge = -1;  ///< either of its two half-edges
};

struct Face {
  int halfedge = -1;  ///< the half-edge from faces[f][0] to faces[f][1]
};

/// A half-edge mesh. Its next, pair and origin walks are the helpers below.
struct HalfEdgeMesh {
  std::vector<Vertex> vertices;
  std::vector<Edge> edges;
  std::vector<Face> faces;
  std::vector<HalfEdge> halfedges;

  int next(int h) const { return halfedges[h].next; }
  int prev(int h) const { return halfedges[h].prev; }
  int pair(int h) const { return halfedges[h].pair; }
  int origin(int h) const { return halfedges[h].origin; }
  /// The vertex h points to: origin(next(h)).
  int destination(int h) const { return halfedges[halfedges[h].next].origin; }
  bool is_boundary(int h) const { return halfedges[h].face < 0; }
};

/// Why a face list has no half-edge mesh (MeshError::defect).
enum class Defect {
  FaceTooSmall,         ///< face: fewer than 3 vertices
  VertexOutOfRange,     ///< face, vertex_a: an index < 0 or >= the number of positions
  RepeatedVertex,       ///< face, vertex_a: the face names a vertex twice
  EdgeWithManyFaces,    ///< face, vertex_a -> vertex_b: the third face on one edge
  OppositeOrientation,  ///< face, vertex_a -> vertex_b: a second face running the same way along it
  HourglassVertex,      ///< vertex_a: its faces form more than one fan (two cones touching at a tip)
};

/// What build_half_edge throws for a face list that is not a manifold surface: the defect and the
/// element it is at. The message (what()) is yours; the grader reads the fields.
struct MeshError : std::runtime_error {
  MeshError(Defect what, int at_face, int a, int b, const std::string& message)
      : std::runtime_error(message), defect(what), face(at_face), vertex_a(a), vertex_b(b) {}
  Defect defect;
  int face = -1;      ///< the face where it is found (-1 for an hourglass vertex)
  int vertex_a = -1;  ///< the vertex (or the edge's first vertex, in the face's direction)
  int vertex_b = -1;  ///< the edge's second vertex (-1 when the defect is not at an edge)
};

/// 11.2: the half-edge mesh of `mesh` (its positions and faces; the other attributes are not needed):
/// pair, next, prev, face, origin and edge of every half-edge, boundary half-edges included, and
/// every vertex's, edge's and face's halfedge, by the conventions above. Throws MeshError for the
/// first defect met in this order:
///  1. each face in turn: FaceTooSmall, then each corner in order VertexOutOfRange, RepeatedVertex;
///  2. each face in turn, each of its edges vertex_a -> vertex_b in the face's order: the edge
///     already has two faces (EdgeWithManyFaces), or an earlier face already runs vertex_a -> vertex_b
///     (OppositeOrientation);
///  3. each vertex in turn: more than one fan (HourglassVertex).
/// It must take about linear time (a map from a vertex pair to its half-edge, not a search).
HalfEdgeMesh build_half_edge(const IndexedMesh& mesh);

/// Given: every invariant of a half-edge mesh that `mesh` breaks, one line each (at most 20), empty
/// when it is valid: indices in range; pair(pair(h)) == h and pair(h) runs back along h; prev and
/// next inverse; each face a next cycle of at least 3 half-edges of that face; each boundary loop a
/// next cycle of boundary half-edges; each edge's two half-edges name it; each vertex's outgoing
/// half-edges one cycle of the walk around it, with at most one boundary half-edge, which is its
/// halfedge; no half-edge in no cycle; finite positions. Removed records (11.4: a half-edge with
/// every field -1, an edge or a face with halfedge -1) are skipped, and a live record naming one is
/// a problem.
std::vector<std::string> validate(const HalfEdgeMesh& mesh);

// ---- 11.3: traversal ------------------------------------------------------------------------------

/// 11.3: the vertices around vertex v: the destination of each outgoing half-edge, starting at
/// vertices[v].halfedge, by h = next(pair(h)). Empty for an isolated vertex. Its size is v's valence.
std::vector<int> one_ring(const HalfEdgeMesh& mesh, int v);

/// 11.3: the vertices of face f in its loop's order (h = next(h)), from its halfedge's origin.
std::vector<int> face_vertices(const HalfEdgeMesh& mesh, int f);

/// 11.3: every boundary loop (hole), each as the origins of its boundary half-edges in next order.
/// Loops in any order, each from any of its vertices. A closed mesh has none.
std::vector<std::vector<int>> boundary_loops(const HalfEdgeMesh& mesh);

/// The numbers that describe a surface's topology.
struct Topology {
  int vertices = 0;              ///< V: vertices in at least one face (isolated ones are not on the surface)
  int edges = 0;                 ///< E
  int faces = 0;                 ///< F
  int boundary_loops = 0;        ///< B: holes
  int components = 0;            ///< C: pieces connected through shared edges
  int euler_characteristic = 0;  ///< chi = V - E + F
  int genus = 0;                 ///< g = (2 C - chi - B) / 2: handles, summed over the pieces
  int isolated_vertices = 0;     ///< vertices in no face
};

/// 11.3: V, E, F, the boundary loops, the connected components (a flood fill over the faces through
/// their half-edges' pairs), chi and the genus. A sphere has chi 2 and genus 0, a torus 0 and 1, a
/// two-holed torus -2 and 2, a disk 1 and 0.
Topology topology(const HalfEdgeMesh& mesh);

/// 11.3: a unit normal per vertex from the faces around it (walk the one-ring; skip boundary
/// half-edges), as the framework computes a mesh's normals (scene/normals.h): each corner of a face
/// at v, with neighbours a = destination(h) and b = origin(prev(h)) for h the face's half-edge out of
/// v, adds the unit vector along cross(a - v, b - v) weighted by the corner's angle,
/// atan2(|cross(a - v, b - v)|, dot(a - v, b - v)). A corner with a zero cross product adds nothing.
/// A vertex no corner adds to (isolated, or only degenerate corners) gets (0, 0, 1); one whose sum is
/// at most 1e-12 long (faces back to back) takes the unit normal of its largest-angle corner (of
/// equal angles, the corner of the lowest-numbered face).
std::vector<Vec3> vertex_normals(const HalfEdgeMesh& mesh);

// ---- 11.4: local operations -----------------------------------------------------------------------
//
// Each changes a triangle mesh in place around one edge e. Let h be edges[e].halfedge, or its pair
// when edges[e].halfedge is a boundary half-edge, so that h bounds a face f0; h runs a -> b and c is
// f0's third vertex. When e is interior, pair(h) runs b -> a in face f1, whose third vertex is d:
//
//            c                    an operation either does all it says and leaves a valid mesh
//          /   \                  (validate() finds nothing), or refuses (false, or -1) and leaves
//        / f0    \                the mesh exactly as it was: test first, then change.
//      a ---h---> b
//        \ f1    /                It is local: it changes a few records near e (half-edges, edges,
//          \   /                  faces, vertices), however big the mesh; the checks count the records
//            d                    that differ afterwards. Rebuilding the mesh is not a local operation.
//
// New elements go at the ends of their arrays. Removed elements stay in their arrays, marked: a
// removed half-edge has every field -1 (HalfEdge{}), a removed edge or face halfedge -1, a removed
// vertex halfedge -1 (as an isolated vertex). validate() accepts removed records that nothing live
// names; compact() (given) drops them.

/// 11.4: turns e into the other diagonal of the quad a, d, b, c. Afterwards h runs d -> c in
/// f0 = (d, c, a) and pair(h) runs c -> d in f1 = (c, d, b): f0 keeps its edge c-a and f1 its edge
/// d-b. Refuses (false) when e is a boundary edge, when f0 or f1 is not a triangle, or when c and d
/// are the same vertex or already joined by an edge (the flip would make a loop, or a second edge
/// c-d: at a vertex of valence 3).
bool flip_edge(HalfEdgeMesh& mesh, int e);

/// 11.4: puts a new vertex m at the midpoint of e (numbered vertices.size()) and joins it to c (and
/// to d): f0 becomes (a, m, c) and a new face (m, b, c) is appended; when e is interior, f1 becomes
/// (b, m, d) and a second new face (m, a, d) follows. e keeps its half a-m. Returns m, or -1 (refused)
/// when a face on e is not a triangle.
int split_edge(HalfEdgeMesh& mesh, int e);

/// 11.4: merges b into a, which moves to the midpoint of e. Removed: b, e, f0 and the edge b-c (and
/// f1 and the edge b-d); the edge a-c (and a-d) takes the removed edge's other half-edge as its pair,
/// and every half-edge out of b starts at a. Returns a, or -1 (refused) when, in this order:
///  1. a face on e is not a triangle;
///  2. a face on e has both its other edges on the boundary (a lone triangle, or a triangle hanging
///     by one edge: the collapse would leave an edge with no face);
///  3. a and b are both on a boundary but e is not a boundary edge (a would become an hourglass);
///  4. the link condition fails: a and b have a common neighbour other than c (and d);
///  5. e is interior and its faces close a piece too small to collapse (the collapse would leave two
///     faces back to back, or none): c and d are the same vertex (a pillow of two triangles), or the
///     faces that run a -> c and c -> b are the triangles (a, c, d) and (c, b, d) (a tetrahedron).
int collapse_edge(HalfEdgeMesh& mesh, int e);

/// Given: `mesh` without its removed elements (and without vertices in no face), the others
/// renumbered in order and every index brought along.
HalfEdgeMesh compact(const HalfEdgeMesh& mesh);

// ---- 11.5: Loop subdivision -----------------------------------------------------------------------
//
// One step of Loop's scheme splits every triangle into four: each edge gets a new ("odd") vertex and
// each old ("even") vertex moves, both to weighted averages of their neighbours. An edge is sharp
// when it is a boundary edge or a crease the caller names; along sharp edges the rules are those of
// a cubic B-spline curve, so boundaries and creases stay sharp while the rest grows smooth.
//
//   odd vertex of edge a-b, with c and d the third       even vertex v with neighbours r_1 .. r_n:
//   vertices of its two faces:                          - at most one sharp edge (smooth, or a dart):
//   - smooth edge: 3/8 (a + b) + 1/8 (c + d)              (1 - n beta) v + beta (r_1 + ... + r_n)
//   - sharp edge:  1/2 (a + b)                          - exactly two (a crease, or the boundary):
//                                                         3/4 v + 1/8 (s_1 + s_2), s_1 and s_2 the
//          c                                              other ends of its two sharp edges
//        /   \                                        - more than two (a corner): v
//      a --o-- b      o: the odd vertex of a-b       An isolated vertex stays where it is.
//        \   /
//          d

/// The weight of a smooth vertex's neighbours in its new position.
enum class LoopWeights {
  Loop,    ///< beta = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n: Loop's own (n = 6: beta = 1/16)
  Warren,  ///< beta = 3/16 when n = 3, else 3 / (8 n): Warren's simpler choice
};

/// What loop_subdivide and loop_limit_positions take besides the mesh.
struct LoopOptions {
  LoopWeights weights = LoopWeights::Loop;
  std::vector<char> creases;  ///< per edge of the mesh, nonzero for a crease (empty: no creases)
};

/// 11.5: one step of Loop subdivision of a triangle mesh (every face a triangle, no removed records:
/// the framework holds both), by the rules above, as an indexed mesh (positions and faces only):
///  - vertex v keeps its number (at its even position); the odd vertex of edge e is number V + e;
///  - face f, whose loop from its halfedge is (v0, v1, v2), becomes the four faces 4f .. 4f + 3:
///    (v0, m01, m20), (v1, m12, m01), (v2, m20, m12), (m01, m12, m20), mij the odd vertex of vi-vj.
/// So V' = V + E, F' = 4 F and E' = 2 E + 3 F. It must take about linear time: each vertex's ring is
/// one walk, each edge's c and d two steps (a search per edge is too slow at 200,000 faces).
IndexedMesh loop_subdivide(const HalfEdgeMesh& mesh, const LoopOptions& options);

/// 11.5: where repeated subdivision takes each vertex, its limit position (the left eigenvector of
/// the subdivision matrix for eigenvalue 1, in closed form):
///  - at most one sharp edge: (1 - n chi) v + chi (r_1 + ... + r_n), chi = 1 / (3 / (8 beta) + n);
///  - exactly two: 2/3 v + 1/6 (s_1 + s_2);
///  - more than two, or isolated: v.
/// (For a dart, a vertex with one sharp edge, the smooth formula is not the exact limit; the checks
/// ask only for vertices with no sharp edge or with two or more.)
std::vector<Vec3> loop_limit_positions(const HalfEdgeMesh& mesh, const LoopOptions& options);

// ---- 11.6: simplification by quadric error --------------------------------------------------------
//
// Garland and Heckbert's simplification: every vertex carries a quadric Q, a 4 x 4 symmetric matrix
// with x^T Q x the sum of the squared distances from x = (x, y, z, 1) to a set of planes, and the
// cheapest edge is collapsed, again and again, to the point its two quadrics' sum places best.

/// 11.6: `mesh` (a triangle mesh, no removed records) simplified to at most `target_faces` faces:
///  - Q of a plane n . x + d = 0 (n a unit vector) is p p^T, p = (n, d). A vertex's Q is the sum over
///    its faces of their planes' Q, plus, for each boundary edge at it, the Q of the plane through the
///    edge perpendicular to its face (so that the boundary keeps its shape), each with weight 1.
///  - An edge a-b's cost is x^T (Q_a + Q_b) x at its best point x: with Q = [[A, b], [b^T, c]], the
///    solution of A x = -b when |det A| > 1e-12 (trace A / 3)^3; otherwise (A singular, as where all
///    the planes are one plane) the best of a, b and their midpoint.
///  - Repeatedly the cheapest edge is collapsed, its kept vertex moved to the edge's x and given
///    Q_a + Q_b, and the costs of the edges around it made again, until the mesh has at most
///    target_faces faces or no edge can be collapsed. An edge is skipped when collapse_edge (11.4)
///    refuses it, or when the collapse would flip a face: a face around a or b that stays (not e's)
///    and had a nonzero normal must keep a normal whose dot with the old one is positive, with the
///    kept vertex at x (a fold-over, which a flat region's ties of cost 0 would otherwise allow).
/// Returns the simplified mesh (removed records may stay, compact() drops them). It must take about
/// n log n time: a priority queue of the edges, not a search of every edge for each collapse.
HalfEdgeMesh simplify(const HalfEdgeMesh& mesh, int target_faces);

}  // namespace gfxlab::meshes
