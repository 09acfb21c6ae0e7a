#include "module_api/render.h"

#include <algorithm>
#include <stdexcept>

#include "core/errors.h"
#include "core/timing.h"
#include "gl/render_target.h"
#include "scene/objects.h"

namespace gfxlab {

namespace {

std::string size_text(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

void log_needs(const Scene& scene, StageLog& log) {
  log.state("scene needs: " + scene.needs().describe());
  if (!scene.staging.empty()) log.state("camera and lights moved: " + scene.staging);
  if (!scene.needs().depth) return;
  for (const SceneObject& object : *cached_scene_objects(scene)) {
    if (const std::optional<WorldBounds>& b = object.bounds)
      log.state("scene " + object.name + ": " + std::to_string(object.mesh.triangle_count()) +
                " triangles within " + bounds_text(*b) + " (world space)");
    if (!object.file_material.empty())
      log.state("scene " + object.name + ": material " + object.file_material);
    if (!object.normals_computed.empty()) log.stage("scene " + object.name + ": " + object.normals_computed);
    for (const std::string& note : object.notes) log.warn(note);
  }
}

/// A warning when a 3D scene's picture is the background everywhere: most often a camera that
/// misses the objects (where they are, and --view fit, say how to find them).
void warn_if_nothing_in_view(const Scene& scene, const Image& image, StageLog& log) {
  if (!scene.needs().depth || image.width() == 0) return;
  const auto level = [](float c) { return quantize_channel(c); };
  const Color& bg = scene.background;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const Color& c = image.at(x, y);
      if (level(c.r) != level(bg.r) || level(c.g) != level(bg.g) || level(c.b) != level(bg.b)) return;
    }
  const std::optional<WorldBounds> bounds = objects_bounds(*cached_scene_objects(scene));
  log.warn(
      "nothing in view: every pixel is the background" +
      (bounds ? "; the objects lie within " + bounds_text(*bounds) + " (world space): --view fit frames them"
              : std::string()));
}

/// Whether the module stores depth reversed (near 1) for this request: its declared depth format.
DepthDirection depth_direction(const Module& module, const RenderRequest& request) {
  return module.gl_target(request).depth_format == DepthFormat::ReversedFloat32 ? DepthDirection::Reversed
                                                                                : DepthDirection::Standard;
}

/// The two versions, as a buffer view's messages name them.
enum class Version { Cpu, Gl };

/// After a render with a buffer request: the depth buffer's picture, or that the module kept its own.
/// Throws std::runtime_error when there is none: the version does not provide that buffer (the module
/// declares which), or not for this scene.
void finish_buffer(const Module& module, const RenderRequest& request,
                   const std::optional<DepthBuffer>& depth, Version version) {
  BufferRequest* buffer = request.buffer;
  if (buffer == nullptr) return;
  if (buffer->wants("depth") && depth && !buffer->picture())
    buffer->keep(depth_picture(*depth, scene_camera(request.scene), depth_direction(module, request)));
  const std::string name = version == Version::Gl ? "the GL version" : "the CPU version";
  if (!buffer->picture()) {
    for (const BufferView& view : module.info().buffers)
      if (view.name == buffer->name() && !(version == Version::Gl ? view.gl : view.cpu))
        throw std::runtime_error(name + " of module " + module.info().number + " does not provide buffer " +
                                 buffer->name() + " (" + view.description + ")");
    throw std::runtime_error(name + " of module " + module.info().number + " has no picture of buffer " +
                             buffer->name() + " for this scene");
  }
  request.log.stage(name + ": buffer view " + buffer->name());
}

}  // namespace

void check_buffer_name(const ModuleInfo& info, const std::string& name) {
  std::string known;
  for (const BufferView& b : info.buffers) {
    if (b.name == name) return;
    known += (known.empty() ? "" : ", ") + b.name;
  }
  throw UsageError("--buffer " + name + ": module " + info.number + " has no such buffer (" +
                   (known.empty() ? "it has none" : "it has: " + known) + ")");
}

RenderOutput render_cpu(Module& module, const Scene& scene, int width, int height,
                        const ParameterValues& params, BufferRequest* buffer, bool record_writes) {
  RenderOutput out;
  const SceneNeeds needs = scene.needs();
  log_needs(scene, out.log);
  Framebuffer framebuffer(width, height, needs.depth, scene.background);
  out.log.buffer("cpu colour buffer RGBA32F " + size_text(width, height));
  if (needs.depth)
    out.log.buffer("cpu depth buffer F32 " + size_text(width, height));
  else
    out.log.skip("cpu depth buffer: not allocated (scene has no 3D objects)");

  if (record_writes) {
    framebuffer.record_writes();
    out.log.state("cpu pixel writes: recorded in order (step-through)");
  }
  const RenderRequest request{scene, width, height, params, out.log, buffer};
  Stopwatch watch;
  module.render_cpu(request, framebuffer);
  out.milliseconds = watch.elapsed_ms();
  finish_buffer(module, request, framebuffer.depth, Version::Cpu);

  out.out_of_bounds_writes = framebuffer.out_of_bounds_writes();
  if (const auto first = framebuffer.first_out_of_bounds()) {
    out.first_out_of_bounds = *first;
    out.log.warn(std::to_string(out.out_of_bounds_writes) +
                 " write(s) outside the framebuffer, the first at (" + std::to_string(first->first) + ", " +
                 std::to_string(first->second) + ")");
  }
  out.writes = framebuffer.take_writes();
  out.image = std::move(framebuffer.color);
  warn_if_nothing_in_view(scene, out.image, out.log);
  out.depth = std::move(framebuffer.depth);
  return out;
}

RenderOutput render_gl(Module& module, const Scene& scene, int width, int height,
                       const ParameterValues& params, GlSession& gl, BufferRequest* buffer,
                       GlReadBack read_back) {
  RenderOutput out;
  gl.context().make_current();
  const SceneNeeds needs = scene.needs();
  log_needs(scene, out.log);
  const RenderRequest request{scene, width, height, params, out.log, buffer};
  const TargetLayout layout = module.gl_target(request);
  const int scale = std::max(1, layout.scale);
  RenderTarget& target = gl.render_target(
      RenderTargetSpec{width * scale, height * scale, needs.depth, layout.samples, layout.depth_format});
  std::string colour = "gl colour attachment RGBA8 " + size_text(width * scale, height * scale);
  if (layout.samples > 1) colour += ", " + std::to_string(layout.samples) + "x MSAA";
  if (scale > 1)
    colour += ", box-filtered " + std::to_string(scale) + "x" + std::to_string(scale) + " down to " +
              size_text(width, height);
  out.log.buffer(colour);
  if (needs.depth)
    out.log.buffer(std::string("gl depth attachment ") + depth_format_name(layout.depth_format) + " " +
                   size_text(width * scale, height * scale));
  else
    out.log.skip("gl depth attachment: not allocated (scene has no 3D objects)");

  target.bind();
  const Color& bg = scene.background;
  glClearColor(bg.r, bg.g, bg.b, bg.a);
  GLbitfield clear_bits = GL_COLOR_BUFFER_BIT;
  if (needs.depth) {
    glEnable(GL_DEPTH_TEST);
    glClearDepth(1.0);
    clear_bits |= GL_DEPTH_BUFFER_BIT;
    out.log.state("gl depth test: on");
  } else {
    glDisable(GL_DEPTH_TEST);
    out.log.state("gl depth test: off");
  }
  glClear(clear_bits);

  Stopwatch watch;
  module.render_gl(request, gl, target);
  glFinish();
  out.milliseconds = watch.elapsed_ms();

  if (read_back == GlReadBack::Image || scale > 1) {
    out.image = scale > 1 ? box_downsample(target.read_color(), scale) : target.read_color();
    if (needs.depth && scale == 1) out.depth = target.read_depth();
    warn_if_nothing_in_view(scene, out.image, out.log);
  } else if (buffer != nullptr && buffer->wants("depth") && needs.depth) {
    out.depth = target.read_depth();  // the depth buffer view needs it
  }
  glDisable(GL_DEPTH_TEST);
  finish_buffer(module, request, out.depth, Version::Gl);
  return out;
}

}  // namespace gfxlab
