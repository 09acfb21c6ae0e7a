#pragma once
// Module 12's GL version of the patches: every patch of degree <= 3 each way as a bicubic one
// (degree-elevated, exactly) in a buffer texture, and the student's bezier_patch.vert (12.5) run
// over (u, v, patch) vertices, either captured by transform feedback (what the checks, the ground
// truth's comparison and the benchmark read) or drawn and lit.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "contracts/bezier.h"

namespace gfxlab {
class GlSession;
class ShaderProgram;
}  // namespace gfxlab

namespace gfxlab::bezier {

/// `patch` raised to degree 3 x 3 (degree elevation: the same surface); `patch` itself when it is
/// 3 x 3. Only for m, n <= 3.
Patch elevated_to_bicubic(const Patch& patch);

/// The patches as the GL version reads them.
struct GpuPatches {
  std::vector<float> texels;  ///< 16 RGBA texels a bicubic patch, P_ij at 16 slot + 4 i + j
  std::vector<int> slot;      ///< each scene patch's slot, -1 for a degree over 3 (not on the GL version)
  int count = 0;              ///< slots used
};

/// `patches` for the GL version.
GpuPatches gpu_patches(const std::vector<Patch>& patches);

/// Vertices (u, v, slot) and triangles for a GL draw.
struct GpuGrid {
  std::vector<float> vertices;  ///< three floats a vertex: u, v, slot
  std::vector<std::uint32_t> indices;
};

/// Each patch with a slot at `rates[patch]`: tessellate_uniform's grid and triangles (the same
/// numbering, the framework's own: the GL version does not run the student's 12.4 for it).
GpuGrid uniform_grid(const GpuPatches& gpu, const std::vector<int>& rates);

/// Each patch with a slot at the (u, v) and triangles of `meshes[patch]` (the student's 12.4).
GpuGrid grid_of_meshes(const GpuPatches& gpu, const std::vector<PatchMesh>& meshes);

/// What the GL version computed for each vertex of a grid, in float.
struct GpuFrames {
  std::vector<glm::vec3> positions, normals;
  double ms = 0;  ///< the upload, the run and the read-back
};

/// The student's bezier_patch.vert of `module_folder` run once a vertex of `grid` (GL_POINTS,
/// rasterizer off), tf_position and tf_normal read back.
GpuFrames evaluate_patches_gl(const GpuPatches& gpu, const GpuGrid& grid, GlSession& gl,
                              const std::string& module_folder);

/// Draws `grid`'s triangles with `program` (in use; its u_clip_from_world and lighting set),
/// `gpu`'s control points bound as u_patches.
void draw_grid_gl(const GpuPatches& gpu, const GpuGrid& grid, const ShaderProgram& program);

}  // namespace gfxlab::bezier
