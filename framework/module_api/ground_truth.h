#pragma once
// A module's ground truth: the framework's own answer for a request (analytic coverage, the exact
// attribute, the true visible surface, a double-precision tracer or integrator), and the errors
// measured against it. It is the references' side of a module (modules/NN_x/ground_truth.cpp and
// truth.cpp, the gfxlab_truth library): the student's tools (`gfxlab sweep`, `compare`, `view`) and
// the grader link it; the check runner, the one program that runs student code for a grade, never
// does, so no submission finds a reference of its tasks in its own process.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "module_api/module.h"

namespace gfxlab {

class GlSession;

/// The ground truth of one module (made by its registry line's truth factory, ModuleEntry::make_truth).
class GroundTruth {
 public:
  virtual ~GroundTruth() = default;
  /// The truth image for `request`, or nothing when the module has none for this scene.
  virtual std::optional<Image> image(const RenderRequest& request) const = 0;
  /// The error of one version's `image` against `truth` (from image()). The default is the mean
  /// absolute difference over all pixels and channels, in 8-bit steps.
  virtual Metric error(const RenderRequest& request, const Image& image, const Image& truth) const;
  /// Further error measures of one version's `image` against `truth`, reported by `gfxlab sweep`
  /// beside error()'s (e.g. wrongly lit and wrongly shadowed pixels counted apart). `gl` is the GL
  /// session when `image` is the GL version's (a module may measure more with it, e.g. the pose its
  /// shaders evaluate), null for the CPU version's. Default: none.
  virtual std::vector<Metric> details(const RenderRequest& request, const Image& image, const Image& truth,
                                      GlSession* gl) const {
    (void)request, (void)image, (void)truth, (void)gl;
    return {};
  }
  /// The name of one of details()'s measures that `gfxlab sweep` reports and plots as each version's
  /// error instead of error()'s, for a module whose truth is a shape rather than a picture (module
  /// 11: its vertices' distance to the limit surface). Empty (the default): error().
  virtual std::string sweep_error() const { return {}; }
  /// Measures of the CPU image against the GL image that need the truth (e.g. the pixels each
  /// version shows a surface other than the true one), reported after Module::metrics. Default: none.
  virtual std::vector<Metric> comparison(const RenderRequest& request, const Image& cpu,
                                         const Image& gl) const {
    (void)request, (void)cpu, (void)gl;
    return {};
  }
};

/// Makes a module's ground truth, handed its registry line's name (as its Module's factory is).
using GroundTruthFactory = std::unique_ptr<GroundTruth> (*)(const ModuleName&);

/// The CPU-against-GL measures of a request: `module`'s own (Module::metrics), then `truth`'s
/// (GroundTruth::comparison) when there is a truth.
std::vector<Metric> cpu_gl_metrics(const Module& module, const GroundTruth* truth,
                                   const RenderRequest& request, const Image& cpu, const Image& gl);

}  // namespace gfxlab
