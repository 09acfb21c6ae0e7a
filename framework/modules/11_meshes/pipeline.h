#pragma once
// Module 11's pipeline, the same for both versions up to the draw: each scene object's triangles as
// a soup (world space, double precision) -> the student's weld (11.1) -> build_half_edge (11.2),
// checked with validate() -> the student's traversals (11.3: vertex normals, boundary loops,
// topology, the one-ring of `ring_vertex`) -> one draw list of triangles whose corners carry the
// wireframe's edges (each half-edge's edge a line: interior dark, boundary red, the one-ring's
// spokes yellow, a refused face's edge magenta). The CPU version draws the list with the software
// pipeline (the student's 02-04 rasterizer), the GL version with shaders/11_meshes/mesh_draw.*.
//
// Both interpolate every varying linearly in the window (GLSL noperspective, the software
// pipeline's ScreenSpace), so a fragment's distance to each edge of its triangle is its barycentric
// coordinate over that coordinate's window-space gradient, the same number in both versions.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "contracts/meshes.h"
#include "core/stage_log.h"
#include "image/image.h"
#include "module_api/parameters.h"
#include "scene/camera.h"
#include "scene/objects.h"
#include "scene/scene.h"

namespace gfxlab {
class GlSession;
}

namespace gfxlab::meshes {

/// The module's parameters, read once.
struct LabSettings {
  double weld_tolerance = 0;   ///< 11.1's tolerance (scene units)
  int ring_vertex = -1;        ///< the vertex whose one-ring is shown, -1: none
  bool wireframe = true;       ///< draw the edges
  bool arrows = false;         ///< draw every half-edge as an arrow inside its face (boundary: outside)
  int walk_face = -1;          ///< the face whose loop (11.3 face_vertices) is walked in arrows, -1: none
  int walk_steps = 0;          ///< the walks' steps drawn (one-ring and face loop): 0 none, -1 all
  double keep_faces = 1;       ///< 11.6: simplify each object to this fraction of its faces first (1: not)
  int subdivision_levels = 0;  ///< Loop steps after the build (11.5 on the CPU, 11.7 on the GL version)
  LoopWeights weights = LoopWeights::Loop;  ///< the smooth vertices' beta
  double crease_angle = 0;  ///< edges whose faces' normals are further apart (degrees) are creases, 0: none
  bool reuse =
      true;  ///< remember prepared scenes (off: every render runs every stage, as the sweep times it)
};

/// The settings of `parameters` (ModuleInfo's declarations).
LabSettings lab_settings(const ParameterValues& parameters);

/// What an edge of a drawn triangle is in the wireframe.
enum class EdgeKind { None = 0, Interior = 1, Boundary = 2, Spoke = 3, Refused = 4 };

/// One scene object as the student's functions made it.
struct LabObject {
  std::string name;
  std::size_t soup_triangles = 0;
  IndexedMesh welded;
  std::optional<HalfEdgeMesh> mesh;  ///< none when build_half_edge refused or validate() failed
  std::string refusal;               ///< why there is none: the MeshError, or validate()'s first lines
  std::optional<MeshError> error;    ///< the refusal's element (drawn in magenta)
  std::vector<Vec3> normals;         ///< the student's vertex normals (11.3); empty: each face drawn flat
  std::optional<Topology> topology;
  std::vector<std::vector<int>> boundary;  ///< the student's boundary loops
  std::vector<int> ring;                   ///< the one-ring of ring_vertex (empty: none shown)
  std::vector<int> face_walk;              ///< face_vertices of walk_face (empty: none shown)
};

/// The draw list: three corners a triangle, each with its world position, unit normal, colour, its
/// barycentric corner and the triangle's three edge kinds (EdgeKind of the edge opposite corner 0,
/// 1 and 2).
struct LabDraw {
  std::vector<glm::vec3> positions, normals, colors, barycentrics;
  std::vector<glm::vec3> edge_kinds;  ///< the same for the triangle's three corners
};

/// A prepared scene: every object, the draw list, and the log its preparation wrote (said again on
/// every render that reuses it). The camera is not in it: the same preparation serves every view.
struct Lab {
  std::vector<LabObject> objects;
  LabDraw draw;
  StageLog log;
};

/// The object's triangles as a soup in world space: positions, normals (by the normal matrix), uvs
/// and vertex colours, one corner each (what 11.1's weld is handed).
std::vector<Corner> object_soup(const SceneObject& object);

/// 11.1's tolerance as the contract allows it: 0, or at least 1e-9 of the soup's largest
/// coordinate (a raised tolerance is a warning in `log`).
double allowed_tolerance(const std::vector<Corner>& soup, double tolerance, StageLog& log);

/// The draw list of `objects`: each face fanned into triangles, its corners with the object's
/// positions, its normals (the face's own where it has none), colours tinted at a refusal and
/// around the one-ring of settings.ring_vertex, and each edge's kind; then the arrows, which have
/// no edges:
///  - with settings.arrows, every half-edge of an object with a half-edge mesh (up to 20,000 of
///    them, else a warning in `log`): inside its face, from near its origin to near its
///    destination, dark blue; a boundary half-edge outside the mesh, red;
///  - the walks, their first settings.walk_steps steps (0: none, -1: all): the one-ring of ring_vertex as
///    the student's one_ring lists it (the half-edges v -> ring[i]) and the loop of walk_face as
///    face_vertices lists it (ring[i] -> ring[i + 1]), the steps before the last orange, the last
///    one cyan and wider.
/// Each arrow lies in its face's plane, lifted off it towards the front by 1/500 of its edge (a
/// walk's step by 1/100, over the half-edge's arrow).
LabDraw draw_list(const std::vector<LabObject>& objects, const LabSettings& settings, StageLog& log);

/// The scene's objects through the student's functions (above), remembered for the last few
/// scenes and settings (the viewer renders every frame). Logs each stage that ran or was left out
/// (`--verbose`) and warns for every object refused, and for a ring_vertex past an object's last
/// vertex (no ring is shown there).
std::shared_ptr<const Lab> prepare_lab(const Scene& scene, const LabSettings& settings, StageLog& log);

/// `lab` with each object that has a valid triangle half-edge mesh first simplified by the student's
/// simplify (11.6, both versions) to settings.keep_faces of its faces when that is under 1 (compacted,
/// rebuilt with the student's build_half_edge; the kept vertices keep their colours), then subdivided
/// settings.subdivision_levels times: by the student's loop_subdivide (11.5) when `gl` is null, else
/// by the student's loop_step.vert of `module_folder` (11.7) for the positions and the contract's
/// numbering for the faces, each level's creases by settings.crease_angle (cases.h
/// creases_by_angle, in the student's edge order); each level's mesh rebuilt with the student's
/// build_half_edge and, at the last level, traversed as prepare_lab does (normals, topology, the one-ring of
/// ring_vertex, which keeps its number). An even vertex keeps its colour, an odd one takes its edge's mean. A
/// level the student's function gets wrong (sizes, indices, a non-finite position, a throw) is a warning and
/// the object stays at the level before (a wrong simplification: unsimplified). `lab` itself with
/// neither; remembered per scene, settings and
/// version (the GL version's key holds loop_step.vert's time, for hot reload). Logs each level.
std::shared_ptr<const Lab> subdivide_lab(const std::shared_ptr<const Lab>& lab, const Scene& scene,
                                         const LabSettings& settings, GlSession* gl,
                                         const std::string& module_folder, StageLog& log);

/// The colour of an edge kind in the wireframe.
glm::vec3 edge_color(EdgeKind kind);

/// The shading of both versions: colour (0.25 + 0.75 |n . L|), L = normalize(0.4, 0.8, 0.5).
glm::vec3 lab_shade(glm::vec3 color, glm::vec3 normal);

/// How much of the edge colour a fragment at `distance` pixels from an edge line takes:
/// clamp(1.25 - distance, 0, 1) (lines about two pixels wide, their sides smoothed).
float edge_coverage(float distance);

/// The CPU version: the draw list seen by `camera` through the software pipeline (depth test, no
/// culling).
void draw_lab_cpu(const Lab& lab, const Camera& camera, const LabSettings& settings, Framebuffer& framebuffer,
                  StageLog& log);

/// The GL version: the same list with mesh_draw.vert / mesh_draw.frag of `module_folder`'s shaders.
void draw_lab_gl(const Lab& lab, const Camera& camera, const LabSettings& settings, int width, int height,
                 GlSession& gl, const std::string& module_folder, StageLog& log);

}  // namespace gfxlab::meshes
