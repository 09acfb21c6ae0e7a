#pragma once
// The viewer's model: which module, scene and parameter values are chosen, and the last render of
// each version. It renders only when something changed, and keeps the last good image of a version
// whose render failed (a shader that does not compile, student code that throws) beside the error.
// No window and no ImGui: it works on any GlSession, so tests drive it headless.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "image/compare.h"
#include "module_api/gl_session.h"
#include "module_api/ground_truth.h"
#include "module_api/module.h"
#include "scene/view.h"

namespace gfxlab::viewer {

/// The latest render of one version.
struct RenderedVersion {
  Image image;                       ///< the last good image; empty before the first success
  std::optional<DepthBuffer> depth;  ///< its depth, for scenes that need depth
  double milliseconds = 0;           ///< run time of the render that made `image`
  std::string error;             ///< why the latest render failed (`file:line: message`); empty if it worked
  std::uint64_t generation = 0;  ///< counts the images made, so a display knows when to upload
  StageLog log;                  ///< what the render that made `image` set up and ran
  Image buffer;                  ///< the picture of the buffer asked for (set_buffer), with `image`
  std::vector<PixelWrite> writes;  ///< CPU with set_record_writes: the render's writes, in order
  /// GL without read-back (set_shown with only the GL version): `image` is empty and the image is in
  /// the session's GlSession::last_target(), for the display to copy on the GPU.
  bool on_gpu = false;
};

/// Module, scene, parameters and the two versions' renders.
class ViewerSession {
 public:
  /// A session over `modules` (all_modules()), starting on the first one with its default scene.
  /// Throws InputError when that scene cannot be loaded.
  /// `truths[i]` is module i's ground truth (or null; none at all: no truth measures).
  explicit ViewerSession(std::vector<std::unique_ptr<Module>> modules,
                         std::vector<std::unique_ptr<GroundTruth>> truths = {});

  /// Number of modules to choose from.
  std::size_t module_count() const { return modules_.size(); }
  /// The info of module `index` (0-based, in number order).
  const ModuleInfo& info(std::size_t index) const { return modules_.at(index)->info(); }
  /// The chosen module's info.
  const ModuleInfo& info() const { return info(module_index_); }
  /// The chosen module's index.
  std::size_t module_index() const { return module_index_; }
  /// The index of the module numbered `number` ("01"), or nullopt.
  std::optional<std::size_t> index_of(const std::string& number) const;
  /// Chooses module `index`: its default scene and default parameters. Throws InputError (scene) and
  /// std::out_of_range (index); on failure the previous choice stays.
  void select_module(std::size_t index);

  /// Loads the scene file `path` (resolved as a command-line path: working directory, then project root).
  /// Throws InputError naming the file and JSON path; on failure the previous scene stays.
  void open_scene(const std::string& path);
  /// The scene as rendered: the loaded scene with view() applied (staged_scene).
  const Scene& scene() const { return staged_; }
  /// The scene as its file has it.
  const Scene& loaded_scene() const { return scene_; }

  /// Moves the camera and lights (the orbit camera, the light handles): renders from now on use the
  /// loaded scene with `view` applied, and both versions are out of date. Throws as staged_scene does;
  /// on failure the previous view stays.
  void set_view(const ViewOverride& view);
  /// The camera and light moves in use (empty: the scene file's).
  const ViewOverride& view() const { return view_; }
  /// Back to the scene file's camera and lights (the reset key), exactly.
  void reset_view() { set_view(ViewOverride()); }
  /// The scene's path as it was given (e.g. "data/scenes/01_dda_lines/star.json").
  const std::string& scene_path() const { return scene_path_; }

  /// The parameter values.
  const ParameterValues& parameters() const { return *parameters_; }
  /// Sets one parameter (checked as ParameterValues::set does; throws UsageError) and marks both versions
  /// out of date when the value changed.
  void set_parameter(const std::string& name, const std::string& value);

  /// True when the module has a Float parameter named `time` (an animated module, e.g. 08): the one the
  /// viewer's play button (Space) advances.
  bool animated() const;
  /// Where `time` wraps (the end of the viewer's timeline): the module's TimeSpan end within the
  /// parameter's range, or its max.
  double time_end();
  /// Advances the `time` parameter by `seconds`, wrapping from its max back to its min, and marks both
  /// versions out of date. Returns false, changing nothing, when the module is not animated().
  bool advance_time(double seconds);
  /// Advances `time` by one step of the module's TimeSpan (a 60th of a second without one), stopping
  /// at the span's end. Returns false, changing nothing, when the module is not animated().
  bool step_time();
  /// Sets `time` to its minimum (the start of the animation or simulation).
  bool reset_time();
  /// The series the module plots for the latest render (Module::panel_series).
  const std::vector<PanelSeries>& panel_series() const { return panel_series_; }

  /// Sets the render size; marks both versions out of date when it changed.
  void set_render_size(int width, int height);
  /// The render size.
  int width() const { return width_; }
  /// See width().
  int height() const { return height_; }

  /// Buffer views: renders from now on also keep the picture of buffer `name` (one of the module's
  /// ModuleInfo::buffers; empty: none), in RenderedVersion::buffer. Marks both versions out of date
  /// when it changed. Throws UsageError for a buffer the module does not have.
  void set_buffer(const std::string& name);
  /// The buffer asked for (empty: none).
  const std::string& buffer() const { return buffer_; }

  /// Step-through: the CPU version's renders from now on record their pixel writes in order
  /// (RenderedVersion::writes). Marks the CPU version out of date when it changed.
  void set_record_writes(bool on);
  /// The CPU version's image part way through: the scene's background with the first `count` writes
  /// of its latest render made again (replay_writes).
  Image replay(std::size_t count) const;

  /// Marks both versions out of date.
  void invalidate() { cpu_stale_ = gl_stale_ = true; }
  /// Shader hot reload: drops `gl`'s compiled programs and marks the GL version out of date.
  void reload_shaders(GlSession& gl);
  /// True when some version is out of date.
  bool pending() const { return cpu_stale_ || gl_stale_; }

  /// Which versions the display shows. A version not shown is not rendered (it stays out of date until
  /// it is shown again), and with only the GL version shown its image is not read back (on_gpu): a live
  /// GL frame then costs the render and a copy on the GPU. Default: both.
  void set_shown(bool cpu, bool gl);

  /// Renders the shown versions that are out of date, and with `force_cpu` / `force_gl` those too even
  /// when they are not (the viewer's frame-time benchmark). A failed render keeps the last good image and
  /// sets the version's error. The comparison is recomputed after a render that was due, not after a forced
  /// one (its inputs did not change).
  void render(GlSession& gl, bool force_cpu = false, bool force_gl = false);

  /// The CPU version's latest render.
  const RenderedVersion& cpu() const { return cpu_; }
  /// The GL version's latest render.
  const RenderedVersion& gl() const { return gl_; }
  /// compare_images(cpu, gl) when both images exist and have the same size.
  const std::optional<ImageDiff>& error() const { return error_; }
  /// difference_heat_map(cpu, gl) (empty when error() is empty).
  const Image& difference() const { return difference_; }
  /// Counts the heat maps made, as RenderedVersion::generation does.
  std::uint64_t difference_generation() const { return difference_generation_; }
  /// The module's own error measures of the CPU image against the GL image, then its truth's.
  const std::vector<Metric>& metrics() const { return metrics_; }

 private:
  Module& module() { return *modules_[module_index_]; }
  void render_cpu_version();
  void render_gl_version(GlSession& gl);
  void update_comparison();

  std::vector<std::unique_ptr<Module>> modules_;
  std::vector<std::unique_ptr<GroundTruth>> truths_;  ///< by module index, or empty
  std::size_t module_index_ = 0;
  Scene scene_;   ///< as loaded
  Scene staged_;  ///< scene_ with view_ applied: what renders
  ViewOverride view_;
  std::string buffer_;  ///< the buffer view asked for; empty: none
  bool record_writes_ = false;
  bool show_cpu_ = true, show_gl_ = true;
  std::string scene_path_;
  std::unique_ptr<ParameterValues> parameters_;
  int width_ = 0, height_ = 0;
  bool cpu_stale_ = true, gl_stale_ = true;
  RenderedVersion cpu_, gl_;
  std::optional<ImageDiff> error_;
  Image difference_;
  std::uint64_t difference_generation_ = 0;
  std::vector<Metric> metrics_;
  std::vector<PanelSeries> panel_series_;
};

}  // namespace gfxlab::viewer
