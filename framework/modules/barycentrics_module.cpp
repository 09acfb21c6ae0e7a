// Module 03 — Barycentric interpolation: the wiring between the framework and the student's functions.
// PLACEHOLDER until the module is built: info only, nothing drawn.
#include "modules/registry.h"

namespace gfxlab {

namespace {

class BarycentricsModule final : public Module {
 public:
  BarycentricsModule() {
    info_.number = "03";
    info_.slug = "barycentrics";
    info_.title = "Barycentric interpolation";
  }
  const ModuleInfo& info() const override { return info_; }
  void render_cpu(const RenderRequest&, Framebuffer&) override {}
  void render_gl(const RenderRequest&, GlSession&, RenderTarget&) override {}
  std::vector<Check> checks() const override { return barycentrics_checks(); }

 private:
  ModuleInfo info_;
};

}  // namespace

std::unique_ptr<Module> make_barycentrics_module() {
  return std::make_unique<BarycentricsModule>();
}

}  // namespace gfxlab
