#pragma once
// A graded check: the one way every module writes one.
//
// A check has two halves that never meet in one process:
//  - produce() runs in a child process (sandboxed where the machine allows): it calls the student's
//    code and hands back an Artifact, images and numbers only;
//  - judge() runs in the grader: it validates the artifact against the expectation (an ASCII-art
//    pixel set, a golden image, exact values) and computes the score. Nothing the child prints,
//    and no verdict of the child's, is ever used.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "image/image.h"

namespace gfxlab {

class GlSession;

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

/// What produce() may use: a GL context, created only when a check asks for one.
class ProduceContext {
 public:
  virtual ~ProduceContext() = default;
  /// The headless GL session (created on first use).
  virtual GlSession& gl() = 0;
};

/// What judge() may use: golden images, read by the grader before any child ran.
class JudgeContext {
 public:
  virtual ~JudgeContext() = default;
  /// The golden image at `relative_path` (under the project root); throws InputError when missing.
  virtual const Image& golden(const std::string& relative_path) const = 0;
};

/// One graded check.
struct Check {
  std::string name;     ///< unique, e.g. "01.1 dda: shallow line"; names the child's job
  std::string task;     ///< the TODO id it tests, e.g. "01.1"
  std::string module;   ///< module number, e.g. "01"
  std::string backend;  ///< "cpu" or "gl" (`gfxlab grade --backend`)
  double points = 0;
  Visibility visibility = Visibility::Visible;
  double timeout_seconds = 0;  ///< 0: the grader's default (10 s, or --timeout)
  std::function<Artifact(ProduceContext&)> produce;
  std::function<Verdict(const Artifact&, const JudgeContext&)> judge;
  std::vector<std::string> goldens;  ///< golden images judge() reads (relative to the project root)
};

}  // namespace gfxlab
