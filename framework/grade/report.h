#pragma once
// The grader's outputs: Gradescope's results.json, the terminal summary, and one self-contained
// HTML report with expected / actual / difference images and the error-against-run-time plot.

#include <filesystem>
#include <ostream>

#include "grade/grader.h"

namespace gfxlab {

/// Writes Gradescope's results.json: score, execution_time, output, and tests[] with name, number,
/// score, max_score, output and visibility.
void write_results_json(const std::filesystem::path& file, const GradeRun& run, const ModuleList& modules);

/// Prints one table per module: each task's points, then the module's and the run's totals.
void print_summary(const GradeRun& run, const ModuleList& modules, std::ostream& out);

/// Writes the HTML report (images inlined as data: URIs, the plot as inline SVG): only the modules graded.
void write_report_html(const std::filesystem::path& file, const GradeRun& run, const ModuleList& modules);

/// The PNG encoding of `image` (top row first), for embedding.
std::string encode_png(const Image& image);

/// Standard base64 of `bytes`.
std::string base64(const std::string& bytes);

}  // namespace gfxlab
