// Module 04 — Z-buffer: the wiring between the framework and the student's functions.
// PLACEHOLDER until the module is built: info only, nothing drawn.
#include "modules/registry.h"

namespace gfxlab {

namespace {

class ZbufferModule final : public Module {
 public:
  ZbufferModule() {
    info_.number = "04";
    info_.slug = "zbuffer";
    info_.title = "Z-buffer";
  }
  const ModuleInfo& info() const override { return info_; }
  void render_cpu(const RenderRequest&, Framebuffer&) override {}
  void render_gl(const RenderRequest&, GlSession&, RenderTarget&) override {}
  std::vector<Check> checks() const override { return zbuffer_checks(); }

 private:
  ModuleInfo info_;
};

}  // namespace

std::unique_ptr<Module> make_zbuffer_module() {
  return std::make_unique<ZbufferModule>();
}

}  // namespace gfxlab
