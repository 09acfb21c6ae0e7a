#pragma once
// Module 11's GL Loop step (11.7): one step of Loop subdivision's positions on the GL pipeline. The
// framework turns a half-edge mesh into a stencil table (each new vertex's rule and the vertices it
// reads, from walks of the mesh), and the student's loop_step.vert computes each new position from
// its stencil, one point a new vertex drawn with the rasterizer off and captured by transform
// feedback. The faces need no GPU: they are the contract's numbering (loop_subdivide, 11.5).

#include <string>
#include <vector>

#include "contracts/meshes.h"

namespace gfxlab {
class GlSession;
}

namespace gfxlab::meshes {

/// What rule a new vertex follows (its stencil's kind, the GLSL prelude's constants).
enum class StencilKind { SmoothEven = 0, CreaseEven = 1, FixedEven = 2, SmoothOdd = 3, SharpOdd = 4 };

/// The stencil table of one Loop step: per new vertex (V even, then one per edge), four floats
/// (kind, first, count, 0) into `vertices`, which lists the old vertices each reads, four floats a
/// texel (the index, then 0, 0, 0):
///  - smooth even: v, then its n neighbours; crease even: v, s_1, s_2; fixed (a corner, isolated): v;
///  - smooth odd: a, b, c, d; sharp odd: a, b.
struct LoopStencils {
  std::vector<float> stencils;
  std::vector<float> vertices;
};

/// The stencils of `mesh` (a triangle mesh with no removed records) under `options`, by one walk
/// around each vertex and two steps per edge.
LoopStencils loop_stencils(const HalfEdgeMesh& mesh, const LoopOptions& options);

/// The faces of one Loop step of `mesh` by the contract's numbering (11.5: face f's four children
/// 4f .. 4f + 3, edge e's odd vertex V + e): what the GL version draws with its positions.
std::vector<std::vector<int>> loop_faces(const HalfEdgeMesh& mesh);

/// One Loop step's positions (V + E of them, numbered as loop_subdivide's) by the student's
/// loop_step.vert of `module_folder` over `mesh`'s stencils, by transform feedback. `gpu_ms`, when
/// given, receives the time from the upload to the read-back.
std::vector<Vec3> loop_step_gl(const HalfEdgeMesh& mesh, const LoopOptions& options, GlSession& gl,
                               const std::string& module_folder, double* gpu_ms = nullptr);

}  // namespace gfxlab::meshes
