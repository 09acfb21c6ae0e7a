#pragma once
// Running a module's CPU or GL version: the framework allocates only what the scene needs,
// times the render, and records what it set up and ran.

#include <string>

#include "module_api/gl_session.h"
#include "module_api/module.h"

namespace gfxlab {

/// One render's result: the image, its run time and what ran.
struct RenderOutput {
  Image image;
  std::optional<DepthBuffer> depth;  ///< only for scenes that need depth
  double milliseconds = 0;           ///< the module's render call (GL: up to glFinish; no read-back)
  StageLog log;
  std::size_t out_of_bounds_writes = 0;           ///< CPU only: writes that fell outside the framebuffer
  std::pair<int, int> first_out_of_bounds{0, 0};  ///< CPU only: the first such pixel
  std::vector<PixelWrite> writes;  ///< CPU, when asked (record_writes): every landed write, in order
};

/// Renders with the module's CPU version into a framebuffer cleared to the scene's background.
/// A depth buffer is allocated only when the scene needs one. With `buffer`, that buffer's picture
/// is kept in it too (the depth buffer's by this function, others by the module); throws
/// std::runtime_error when the version has no picture of it.
/// With `record_writes`, RenderOutput::writes holds every pixel write that landed, in order (the
/// step-through replays them over the cleared framebuffer: the scene's background).
RenderOutput render_cpu(Module& module, const Scene& scene, int width, int height,
                        const ParameterValues& params, BufferRequest* buffer = nullptr,
                        bool record_writes = false);

/// What render_gl reads back from the GPU after the render.
enum class GlReadBack {
  Image,  ///< the colour image (box-filtered when supersampled) and, for 3D scenes, the depth
  None,   ///< nothing: the image stays in gl.last_target() (a viewer showing only the GL version)
};

/// Renders with the module's GL version into an FBO of the given size in `gl`'s context. The depth
/// attachment and the depth test are set up only when the scene needs them. `buffer` as render_cpu.
/// With GlReadBack::None the output's image is empty; a supersampled render is read back anyway.
RenderOutput render_gl(Module& module, const Scene& scene, int width, int height,
                       const ParameterValues& params, GlSession& gl, BufferRequest* buffer = nullptr,
                       GlReadBack read_back = GlReadBack::Image);

/// Throws UsageError, listing the module's buffers, when it has none named `name`.
void check_buffer_name(const ModuleInfo& info, const std::string& name);

}  // namespace gfxlab
