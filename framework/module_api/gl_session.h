#pragma once
// A GL context together with the shader programs compiled in it, so a module compiles each
// program once per context rather than once per render.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gl/context.h"
#include "gl/render_target.h"
#include "gl/shader.h"

namespace gfxlab {

/// Owns a GL context (headless unless given one) and a cache of programs built in it.
class GlSession {
 public:
  /// A session on a new headless OSMesa context.
  GlSession();
  /// A session on an existing context (e.g. the viewer's window); does not take ownership.
  explicit GlSession(GlContext& context);
  ~GlSession();
  GlSession(const GlSession&) = delete;
  GlSession& operator=(const GlSession&) = delete;

  GlContext& context() { return *context_; }

  /// The program built from these shader files (paths relative to the project root), defines and
  /// preludes put into both stages and the transform feedback outputs (ShaderProgram::from_files);
  /// compiled on first use. Throws
  /// ShaderError / InputError as ShaderProgram::from_files does.
  ShaderProgram& program(const std::string& vertex, const std::string& fragment,
                         const std::map<std::string, std::string>& defines = {},
                         const std::vector<std::string>& preludes = {},
                         const std::vector<std::string>& feedback = {});
  /// Drops every cached program (shader hot reload).
  void clear_programs() { programs_.clear(); }

  /// An off-screen target of this spec, reused while the spec stays the same (a viewer re-renders
  /// every frame; allocating an FBO each time costs more than the draw).
  RenderTarget& render_target(const RenderTargetSpec& spec);
  /// The target the last render drew into (null before the first): what render_gl left on the GPU
  /// when it read nothing back (the viewer draws it from there).
  const RenderTarget* last_target() const { return target_.get(); }

 private:
  std::unique_ptr<GlContext> owned_;
  GlContext* context_ = nullptr;
  std::map<std::string, ShaderProgram> programs_;
  std::unique_ptr<RenderTarget> target_;
};

}  // namespace gfxlab
