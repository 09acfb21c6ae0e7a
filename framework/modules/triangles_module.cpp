// Module 02 — Triangle rasterization: the wiring between the framework and the student's functions.
// PLACEHOLDER until the module is built: info only, nothing drawn.
#include "modules/registry.h"

namespace gfxlab {

namespace {

class TrianglesModule final : public Module {
 public:
  TrianglesModule() {
    info_.number = "02";
    info_.slug = "triangles";
    info_.title = "Triangle rasterization";
  }
  const ModuleInfo& info() const override { return info_; }
  void render_cpu(const RenderRequest&, Framebuffer&) override {}
  void render_gl(const RenderRequest&, GlSession&, RenderTarget&) override {}
  std::vector<Check> checks() const override { return triangles_checks(); }

 private:
  ModuleInfo info_;
};

}  // namespace

std::unique_ptr<Module> make_triangles_module() {
  return std::make_unique<TrianglesModule>();
}

}  // namespace gfxlab
