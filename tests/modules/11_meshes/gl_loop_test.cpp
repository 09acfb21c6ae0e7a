// Module 11's GL Loop step (11.7, reference loop_step.vert) against the CPU step (11.5, double):
// the largest distance between the two on closed, open and creased meshes, with both betas, and over
// three levels, each level's GL positions fed to the next (the float error stays at float's size).
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include <glm/geometric.hpp>

#include "module_api/gl_session.h"
#include "modules/11_meshes/cases.h"
#include "modules/11_meshes/loop_gl.h"

namespace gfxlab::meshes {
namespace {

double largest_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double worst = a.size() == b.size() ? 0.0 : 1e300;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    worst = std::max(worst, glm::length(a[i] - b[i]));
  return worst;
}

TEST(MeshesGlLoop, OneStepMatchesTheCpuWithinFloatOnEveryKindOfVertex) {
  GlSession gl;
  IndexedMesh crease_source = grid(6, 6, {}, false);
  for (const LoopWeights weights : {LoopWeights::Loop, LoopWeights::Warren})
    for (const IndexedMesh& mesh : {icosphere(2), grid(5, 4, {{1, 1}, {3, 2}}, false), fan_disk(12)}) {
      const HalfEdgeMesh m = build_half_edge(mesh);
      const LoopOptions options{weights, {}};
      const std::vector<Vec3> cpu = loop_subdivide(m, options).positions;
      const std::vector<Vec3> on_gpu = loop_step_gl(m, options, gl, "11_meshes");
      const double d = largest_distance(cpu, on_gpu);
      std::cout << mesh.faces.size() << " faces, " << (weights == LoopWeights::Loop ? "Loop" : "Warren")
                << ": largest CPU - GL distance " << d << "\n";
      EXPECT_LT(d, 1e-6);
    }
  // Creases: the grid's middle row.
  const HalfEdgeMesh m = build_half_edge(crease_source);
  LoopOptions options;
  for (const Edge& e : m.edges)
    options.creases.push_back(m.vertices[m.origin(e.halfedge)].position.y == 3.0 &&
                                      m.vertices[m.destination(e.halfedge)].position.y == 3.0
                                  ? 1
                                  : 0);
  EXPECT_LT(largest_distance(loop_subdivide(m, options).positions, loop_step_gl(m, options, gl, "11_meshes")),
            1e-6);
}

TEST(MeshesGlLoop, ThreeLevelsOnTheGpuStayWithinFloatOfTheCpu) {
  GlSession gl;
  IndexedMesh cpu = icosphere(0), on_gpu = icosphere(0);
  for (int level = 1; level <= 3; ++level) {
    cpu = loop_subdivide(build_half_edge(cpu), LoopOptions{});
    const HalfEdgeMesh m = build_half_edge(on_gpu);
    IndexedMesh next = loop_subdivide(m, LoopOptions{});  // the faces (the contract's numbering)
    next.positions = loop_step_gl(m, LoopOptions{}, gl, "11_meshes");
    on_gpu = next;
    const double d = largest_distance(cpu.positions, on_gpu.positions);
    std::cout << "level " << level << ": largest CPU - GL distance " << d << "\n";
    EXPECT_LT(d, 1e-6) << level;
  }
}

}  // namespace
}  // namespace gfxlab::meshes
