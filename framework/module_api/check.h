#pragma once
// A graded check: the one way every module writes one.
//
// A check has two halves that never meet in one binary:
//  - produce() runs in the check runner (`gfxlab-check`, the only binary that links student code), in
//    a sandboxed child process: it calls the student's code and hands back an Artifact, images and
//    numbers only;
//  - judge() runs in the grader (`gfxlab-grade`, which links no student code): it validates the
//    artifact against the expectation (an ASCII-art pixel set, a golden image, exact values) and
//    computes the score. Nothing the child prints, and no verdict of the child's, is ever used.
//
// Each check is still written once, in its module's *_checks.cpp, with its inputs beside what it
// expects; that file is compiled twice (framework/CMakeLists.txt):
//  - for the check runner and the student's tools, with GFXLAB_CHECK_RUNNER defined: every check has
//    its produce() and no judge(), and no expected value, art or reference computation is compiled in;
//  - for the grader, without it: every check has its judge() and no produce(), and no student
//    function is referenced, so the grader links without any.
// GFXLAB_RUNS(...) keeps its argument only in the runner's compilation and GFXLAB_EXPECTS(...) only in
// the grader's; the other side sees `{}` in its place (an empty value, or an empty statement).

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "image/image.h"

#if defined(GFXLAB_CHECK_RUNNER)
#define GFXLAB_RUNS(...) __VA_ARGS__
#define GFXLAB_EXPECTS(...) \
  {}
#else
#define GFXLAB_RUNS(...) \
  {}
#define GFXLAB_EXPECTS(...) __VA_ARGS__
#endif

namespace gfxlab {

class GlSession;
class Module;

/// True in the check runner's compilation of the checks (see above), false in the grader's.
#if defined(GFXLAB_CHECK_RUNNER)
inline constexpr bool kCheckRunnerSide = true;
#else
inline constexpr bool kCheckRunnerSide = false;
#endif

/// Who sees a check's result on Gradescope.
enum class Visibility { Visible, Hidden, AfterDueDate };

/// "visible", "hidden" or "after_due_date" (Gradescope's words).
std::string visibility_name(Visibility visibility);

/// What a check's child hands back: named float images and named numbers, nothing else.
struct Artifact {
  std::map<std::string, Image> images;
  std::map<std::string, double> values;
};

/// An image the report shows for a check (expected, actual, difference).
struct ReportImage {
  std::string label;
  Image image;
};

/// The grader's judgement of one artifact.
struct Verdict {
  double score = 0;
  std::string output;               ///< what the student reads: what was expected, what happened
  std::vector<ReportImage> images;  ///< for the HTML report
  double error = 0;                 ///< the check's error measure (for the error-against-time plot)
  std::string error_unit;           ///< e.g. "mean abs (8-bit steps)", "wrong pixels"
};

/// Named numbers, in the order they are reported.
using NamedValues = std::vector<std::pair<std::string, double>>;

/// How close an image must be to its golden: a pixel is "over" when some channel differs by more
/// than `max_channel` 8-bit steps; the check passes when at most `max_fraction_over` of pixels are over.
struct ImageTolerance {
  int max_channel = 0;
  double max_fraction_over = 0.0;
};

/// How close a value must be to the expected one: |value - expected| <= absolute + relative |expected|.
/// The default, zero, asks for exact equality.
struct ValueTolerance {
  double absolute = 0;
  double relative = 0;
};

/// What a check's artifact is judged against, as data: every judge is built from one
/// (module_api/check_kinds.h `judge_of`). The instructor's grader computes it (with the references
/// where a value needs one) and writes each visible check's to a file (grade/expectations.h), which
/// the handout's grader, holding no reference, reads instead.
struct Expectation {
  enum class Kind {
    None,    ///< a hand-made judge (the grader's tests); not written to a file
    Raster,  ///< exactly the art's pixels drawn
    Image,   ///< the golden (the check's goldens[0]) within a tolerance
    Values,  ///< named numbers within a tolerance
  };
  Kind kind = Kind::None;
  std::vector<std::string> art;       ///< Raster: the rows, top row first ('#' drawn, '.' not)
  std::string scene;                  ///< Image: the scene file rendered (named in the output)
  std::vector<std::string> settings;  ///< Image: its settings ("name=value")
  ImageTolerance image_tolerance;     ///< Image
  NamedValues values;                 ///< Values: the expected numbers, in report order
  ValueTolerance value_tolerance;     ///< Values
};

/// Numbers the grader hands a check's child on its command line: the inputs that follow from the
/// expectation's shape (a raster check's framebuffer size), so the runner need not hold the expectation.
using CheckInputs = std::map<std::string, double>;

/// What produce() may use: a GL context, created only when a check asks for one, and the check's inputs.
class ProduceContext {
 public:
  virtual ~ProduceContext() = default;
  /// The headless GL session (created on first use).
  virtual GlSession& gl() = 0;
  /// The check's own module (made on first use): what an image-level check renders with.
  virtual Module& module() = 0;
  /// The input `name` the grader passed (Check::inputs); throws InputError when it is missing.
  virtual double input(const std::string& name) const = 0;
  /// What the grader made for this check with the references (Check::given); empty when none.
  virtual const Artifact& given() const = 0;
};

/// What judge() may use: golden images, read by the grader before any child ran.
class JudgeContext {
 public:
  virtual ~JudgeContext() = default;
  /// The golden image `name` (one of the check's goldens) of the check's module; throws InputError
  /// when missing.
  virtual const Image& golden(const std::string& name) const = 0;
};

/// The project path of module `folder`'s golden image `name`: data/golden/<folder>/<name>.
std::string golden_path(const std::string& folder, const std::string& name);

/// One graded check.
struct Check {
  std::string name;     ///< unique, e.g. "01.1 dda: shallow line"; names the child's job
  std::string task;     ///< the TODO id it tests, e.g. "01.1"
  std::string module;   ///< module number, e.g. "01"
  std::string backend;  ///< "cpu" or "gl" (`gfxlab grade --backend`)
  double points = 0;
  Visibility visibility = Visibility::Visible;
  double timeout_seconds = 0;                        ///< 0: the grader's default (10 s, or --timeout)
  std::function<Artifact(ProduceContext&)> produce;  ///< the runner's side only
  std::function<Verdict(const Artifact&, const JudgeContext&)> judge;  ///< the grader's side only
  Expectation expectation;  ///< what judge() compares with (the grader's side only)
  std::string folder;       ///< its module's folder ("01_dda_lines"; set by ModuleEntry::checks())
  /// Golden images judge() reads, by name in its module's golden folder (golden_path).
  std::vector<std::string> goldens;
  CheckInputs inputs;  ///< set by the grader's side, passed to the child (see CheckInputs)
  /// The grader's side only (GFXLAB_EXPECTS): an input of produce() that only a reference can make
  /// (a light's matrix and depth map for a test of the lookups that follow it), made by the grader
  /// before the child starts and handed to it as a file (ProduceContext::given). The runner, which
  /// holds no reference, cannot make it; null for most checks.
  std::function<Artifact()> given;
  /// Project files the child reads (its scene), made visible in its sandbox; shaders/ always is.
  std::vector<std::string> files;
};

}  // namespace gfxlab
