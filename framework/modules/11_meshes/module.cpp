// Module 11 — Polygon meshes: the wiring between the framework and the student's functions.
#include <memory>
#include <string>

#include "contracts/meshes.h"
#include "gl/render_target.h"
#include "module_api/gl_session.h"
#include "module_api/module.h"
#include "modules/11_meshes/pipeline.h"
#include "scene/objects.h"

namespace gfxlab {

namespace {

using namespace meshes;

class MeshesModule final : public Module {
 public:
  explicit MeshesModule(const ModuleName& name) {
    info_.name_from(name);
    info_.tasks = {
        {"11.1", 15,
         "soup to indexed mesh: exact and tolerance welding, first-corner attributes, linear time"},
        {"11.2", 15,
         "the half-edge mesh: pair, next, prev, face, origin, edge, boundary; non-manifold refused"},
        {"11.3", 15, "traversal: one-rings, face loops, boundary loops, V - E + F and genus, vertex normals"},
        {"11.4", 20,
         "local operations: edge flip, split and collapse (the link condition), each local, refusals "
         "untouched"},
        {"11.5", 15,
         "Loop subdivision: Loop's and Warren's beta, boundary, crease and corner rules, limit positions"},
        {"11.6", 10,
         "simplification by quadric error: plane and boundary quadrics, the singular case, a priority queue"},
        {"11.7", 10,
         "GL version: one Loop step in a vertex shader over the stencil table, by transform feedback"},
    };
    info_.parameters = {
        number_parameter("weld_tolerance", Parameter::Type::Float, 0, 1, "0",
                         "11.1's tolerance (scene units; 0: positions exactly equal)"),
        number_parameter("ring_vertex", Parameter::Type::Int, -1, 10000000, "-1",
                         "the vertex of each object whose one-ring is shown in yellow (-1: none)"),
        bool_parameter("wireframe", "true", "draw every half-edge's edge (boundary red)"),
        bool_parameter(
            "halfedge_arrows", "false",
            "draw every half-edge as an arrow inside its face (a boundary half-edge outside, red)"),
        number_parameter("walk_face", Parameter::Type::Int, -1, 10000000, "-1",
                         "the face of each object whose loop (face_vertices) is walked in arrows (-1: none)"),
        number_parameter("walk_steps", Parameter::Type::Int, -1, 1000, "0",
                         "the steps of the one-ring's and the face loop's walks drawn as arrows, the last "
                         "cyan (0: none, -1: all)"),
        number_parameter(
            "keep_faces", Parameter::Type::Float, 0.01, 1, "1",
            "11.6: simplify each object to this fraction of its faces first (1: not simplified)"),
        number_parameter("subdivision_levels", Parameter::Type::Int, 0, 4, "0",
                         "Loop subdivision steps after the build (11.5 on the CPU, 11.7 on the GL version)"),
        choice_parameter("loop_weights", {"loop", "warren"}, "loop",
                         "the smooth vertices' beta: Loop's or Warren's"),
        number_parameter("crease_angle", Parameter::Type::Float, 0, 180, "0",
                         "edges whose two faces turn by more than this many degrees are creases, kept sharp "
                         "(0: none)"),
        bool_parameter(
            "reuse_preparation", "true",
            "remember the last scenes' welds, builds and subdivisions (off: every render runs every "
            "stage, as the sweep times it)"),
    };
    info_.quality_knob = "subdivision_levels";
    info_.sweep_values = {"0", "1", "2", "3"};  // level 4 on request (--values): 256 times the faces
    info_.sweep_series = "keep_faces";
    info_.sweep_series_values = {"1", "0.5", "0.25", "0.1"};
    info_.sweep_sets = {"reuse_preparation=false", "wireframe=false"};
    info_.buffers = {depth_buffer_view()};
    const std::string dir = scenes_folder(info_.folder());
    info_.scenes = {dir + "uv_sphere.json",  dir + "open_grid.json", dir + "torus.json",
                    dir + "tube.json",       dir + "cube.json",      dir + "non_manifold.json",
                    dir + "icosahedron.json"};
  }

  const ModuleInfo& info() const override { return info_; }

  void render_cpu(const RenderRequest& request, Framebuffer& framebuffer) override {
    const LabSettings settings = lab_settings(request.parameters);
    const std::shared_ptr<const Lab> lab =
        subdivide_lab(prepare_lab(request.scene, settings, request.log), request.scene, settings, nullptr,
                      info_.folder(), request.log);
    draw_lab_cpu(*lab, scene_camera(request.scene), settings, framebuffer, request.log);
  }

  void render_gl(const RenderRequest& request, GlSession& gl, RenderTarget& target) override {
    const LabSettings settings = lab_settings(request.parameters);
    const std::shared_ptr<const Lab> lab =
        subdivide_lab(prepare_lab(request.scene, settings, request.log), request.scene, settings, &gl,
                      info_.folder(), request.log);
    target.bind();
    draw_lab_gl(*lab, scene_camera(request.scene), settings, target.spec().width, target.spec().height, gl,
                info_.folder(), request.log);
  }

  /// CPU against GL: the pictures.
  std::vector<Metric> metrics(const RenderRequest& request, const Image& cpu,
                              const Image& gl) const override {
    (void)request;
    return image_difference_metrics(cpu, gl, "cpu_gl_", 2);
  }

 private:
  ModuleInfo info_;
};

}  // namespace

std::unique_ptr<Module> make_meshes_module(const ModuleName& name) {
  return std::make_unique<MeshesModule>(name);
}

}  // namespace gfxlab
