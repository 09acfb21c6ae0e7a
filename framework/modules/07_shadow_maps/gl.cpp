// Module 07's GL depth pass (see shadow_maps_gl.h).
#include "modules/07_shadow_maps/gl.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "gl/vertex_buffer.h"
#include "module_api/module.h"

namespace gfxlab::shadow_maps {

GlShadowMap::GlShadowMap(int size) : size_(size) {
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, size, size, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT,
               nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float border[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, texture_, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("shadow map FBO " + std::to_string(size) + "x" + std::to_string(size) +
                             " incomplete (status 0x" + std::to_string(status) + ")");
}

GlShadowMap::~GlShadowMap() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &texture_);
}

void GlShadowMap::render(GlSession& gl, const std::string& folder, const shading::PreparedScene& prepared,
                         const glm::mat4& view_projection) {
  const PipelineViewport viewport = pipeline_viewport(size_, size_);
  std::vector<float> clip;
  clip.reserve(prepared.world_position.size() * 4);
  for (const glm::vec3& p : prepared.world_position) {
    const glm::vec4 c = to_pipeline_clip(view_projection * glm::vec4(p, 1.0f), viewport);
    clip.insert(clip.end(), {c.x, c.y, c.z, c.w});
  }
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(viewport.x, viewport.y, viewport.width, viewport.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  if (!prepared.mesh.indices.empty()) {
    ShaderProgram& program =
        gl.program(shader_file(folder, "shadow_depth.vert"), shader_file(folder, "shadow_depth.frag"));
    program.use();
    VertexBuffer buffer(clip, 4, {{0, 4, 0}}, prepared.mesh.indices);
    buffer.draw_triangles();
    glUseProgram(0);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

std::vector<float> GlShadowMap::read_depth() const {
  std::vector<float> depth(static_cast<std::size_t>(size_) * static_cast<std::size_t>(size_));
  GLint previous = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
  return depth;
}

}  // namespace gfxlab::shadow_maps
