#include "module_api/gl_session.h"

namespace gfxlab {

GlSession::GlSession() : owned_(create_headless_context()), context_(owned_.get()) {}

GlSession::GlSession(GlContext& context) : context_(&context) {}

GlSession::~GlSession() {
  context_->make_current();
  target_.reset();
  programs_.clear();
}

RenderTarget& GlSession::render_target(const RenderTargetSpec& spec) {
  const bool same = target_ && target_->spec() == spec;
  if (!same) {
    target_.reset();
    target_ = std::make_unique<RenderTarget>(spec);
  }
  return *target_;
}

ShaderProgram& GlSession::program(const std::string& vertex, const std::string& fragment,
                                  const std::map<std::string, std::string>& defines,
                                  const std::vector<std::string>& preludes,
                                  const std::vector<std::string>& feedback) {
  std::string key = vertex + "|" + fragment;
  for (const auto& [name, value] : defines) key += "|" + name + "=" + value;
  for (const std::string& prelude : preludes) key += "|prelude " + prelude;
  for (const std::string& output : feedback) key += "|feedback " + output;
  auto it = programs_.find(key);
  if (it == programs_.end()) {
    const std::vector<std::filesystem::path> prelude_paths(preludes.begin(), preludes.end());
    it = programs_.emplace(key, ShaderProgram::from_files(vertex, fragment, defines, prelude_paths, feedback))
             .first;
  }
  return it->second;
}

}  // namespace gfxlab
