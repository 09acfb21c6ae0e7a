#pragma once
// The one interface every assignment module implements: a CPU version (the lecture's algorithm in
// software) and a GL version (the same effect on the OpenGL 3.3 core pipeline), rendering the same
// scene with the same parameters into images of the same size.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/data_table.h"
#include "core/stage_log.h"
#include "image/image.h"
#include "module_api/buffers.h"
#include "module_api/parameters.h"
#include "scene/scene.h"

namespace gfxlab {

class GlSession;
class RenderTarget;

/// A student task: the id is the one in the TODO marker and in the grader's check name.
struct Task {
  std::string id;           ///< e.g. "01.2"
  int points = 0;           ///< points the grader gives for it
  std::string description;  ///< one line
};

/// "01_dda_lines": the folder of module `number` with `slug` under assignments/, solutions/, data/scenes/,
/// data/golden/ and shaders/ (ModuleName::folder, ModuleInfo::folder).
inline std::string module_folder(const std::string& number, const std::string& slug) {
  return number + "_" + slug;
}

/// "data/scenes/<folder>/": where module `folder`'s bundled scenes are (its ModuleInfo::scenes, the
/// scenes of its image checks).
inline std::string scenes_folder(const std::string& folder) {
  return "data/scenes/" + folder + "/";
}

/// "shaders/<folder>/<file>": a GLSL file of module `folder` that students do not edit.
inline std::string shader_file(const std::string& folder, const std::string& file) {
  return "shaders/" + folder + "/" + file;
}

/// A module's number, slug and title, as its registry line states them (modules/registry.cpp: the one
/// place they are written); the registry hands them to the module's factories (its Module, its
/// checks, its ground truth).
struct ModuleName {
  std::string number;  ///< "01"
  std::string slug;    ///< "dda_lines"
  std::string title;   ///< "DDA lines"

  /// "01_dda_lines" (module_folder).
  std::string folder() const { return module_folder(number, slug); }
};

/// Everything the framework, the CLI, the grader and the viewer need to know about a module.
struct ModuleInfo {
  std::string number;                 ///< "01"
  std::string slug;                   ///< "dda_lines"
  std::string title;                  ///< "DDA lines"
  std::vector<Task> tasks;            ///< the student tasks, in order
  std::vector<Parameter> parameters;  ///< the module's knobs
  std::string quality_knob;           ///< the parameter `gfxlab sweep` turns
  /// The knob values `gfxlab sweep` turns by default (empty: knob_values, every choice or a range).
  std::vector<std::string> sweep_values;
  /// A second parameter `gfxlab sweep` also turns (empty: none): each of its values is one series of
  /// the sweep (one line per version in the plot), e.g. the tessellation beside the shading mode.
  std::string sweep_series;
  /// The series values `gfxlab sweep` turns by default (empty: every value of sweep_series).
  std::vector<std::string> sweep_series_values;
  /// Parameter values `gfxlab sweep` starts from ("name=value"; `--set` overrides them), e.g. the view
  /// in which the module's ground truth can be compared.
  std::vector<std::string> sweep_sets;
  std::vector<std::string>
      scenes;  ///< bundled scenes, relative to the project root; the first is the default
  /// The intermediate buffers it can show (buffer views; `--buffer NAME`), e.g. depth_buffer_view().
  std::vector<BufferView> buffers;
  /// The module is about the pixels themselves (01-04: lines, triangles, barycentrics, depth): the
  /// viewer opens it at the scene's size, each pixel a block on the grid. Others open at the window's
  /// resolution, as a lecture shows a 3D scene.
  bool pixel_grid = false;

  /// Takes the number, slug and title of `name` (its registry line's).
  void name_from(const ModuleName& name) {
    number = name.number;
    slug = name.slug;
    title = name.title;
  }

  /// "01_dda_lines", the folder name used under assignments/, solutions/, data/scenes/ (module_folder).
  std::string folder() const { return module_folder(number, slug); }
};

/// One extra error measure a module reports beside the image comparison (e.g. distance from the ideal line).
struct Metric {
  std::string name;  ///< snake_case, used as the JSON key
  double value = 0;
  std::string unit;  ///< "px", "pixels", ...
};

/// `a` against `b` as the later modules report it: the pixels whose largest channel difference is
/// over `steps` 8-bit steps ("<prefix>pixels_over_<steps>"), the largest difference
/// ("<prefix>max_abs") and the mean over RGB ("<prefix>mean_abs"), by compare_images.
std::vector<Metric> image_difference_metrics(const Image& a, const Image& b, const std::string& prefix,
                                             int steps);

/// How an animated module's time runs for a scene: where it ends and the viewer's single step.
struct TimeSpan {
  double end = 0;   ///< the viewer's play wraps here (s)
  double step = 0;  ///< the single-step button advances by this (s)
};

/// A sequence of numbers the viewer plots in its panel (e.g. a simulation's energy against time).
struct PanelSeries {
  std::string name;           ///< "energy, cpu rk4"
  std::string unit;           ///< "J"
  std::vector<float> values;  ///< in order of time
};

/// How a request's GL render target is laid out beyond what the scene needs.
struct TargetLayout {
  int samples = 1;  ///< MSAA samples per pixel (llvmpipe offers 1 and 4)
  /// Render at this many times the size and box-filter down by scale x scale on read-back (16
  /// samples per pixel = 4x MSAA at scale 2, since llvmpipe has no 16x MSAA).
  int scale = 1;
  DepthFormat depth_format = DepthFormat::Unorm24;  ///< the depth attachment (3D scenes only)
};

/// What to render: the scene, the image size, the parameter values, and where to log what ran.
struct RenderRequest {
  const Scene& scene;
  int width = 0;
  int height = 0;
  const ParameterValues& parameters;
  StageLog& log;
  /// A buffer view asked for (null: none): the module keeps that buffer's picture in it, unless the
  /// framework makes it (the depth buffer).
  BufferRequest* buffer = nullptr;
};

/// The module interface. Implementations live in framework/modules/ and call the student's functions.
class Module {
 public:
  virtual ~Module() = default;
  /// Number, slug, title, tasks, parameters, quality knob and scenes.
  virtual const ModuleInfo& info() const = 0;
  /// Software version: draws `request.scene` into `framebuffer` (already cleared to the background).
  virtual void render_cpu(const RenderRequest& request, Framebuffer& framebuffer) = 0;
  /// GL version: draws into `target` (bound, viewport set, cleared to the background). `gl` holds the
  /// current context and its shader cache.
  virtual void render_gl(const RenderRequest& request, GlSession& gl, RenderTarget& target) = 0;
  /// The GL render target this request needs (sample count, supersampling scale, depth format).
  virtual TargetLayout gl_target(const RenderRequest& request) const {
    (void)request;
    return {};
  }
  /// For an animated module (a `time` parameter): how time runs in this scene, or nothing for the
  /// parameter's whole range and the viewer's default step (a 60th of a second).
  virtual std::optional<TimeSpan> time_span(const Scene& scene, const ParameterValues& parameters) const {
    (void)scene, (void)parameters;
    return std::nullopt;
  }
  /// The numbers behind a render of `request` by the CPU version, for the student's own tools
  /// (`gfxlab render --data FILE`): a simulation's trajectory, an animation's pose track. Default:
  /// none (the module writes no data).
  virtual std::optional<DataTable> data_out(const RenderRequest& request) const {
    (void)request;
    return std::nullopt;
  }
  /// Series the viewer plots in its panel for the latest render of `request` (e.g. the energy
  /// against time). Default: none.
  virtual std::vector<PanelSeries> panel_series(const RenderRequest& request) const {
    (void)request;
    return {};
  }
  /// Module-specific error measures of a CPU image against the GL image of the same request.
  virtual std::vector<Metric> metrics(const RenderRequest& request, const Image& cpu, const Image& gl) const {
    (void)request, (void)cpu, (void)gl;
    return {};
  }
};

}  // namespace gfxlab
