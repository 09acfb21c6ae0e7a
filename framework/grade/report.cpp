#include "grade/report.h"

#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/plot.h"

namespace gfxlab {

namespace {

namespace fs = std::filesystem;

std::string number(double v, int digits = 3) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

std::string module_title(const ModuleList& modules, const std::string& number_text) {
  for (const ModuleEntry& m : modules)
    if (m.number == number_text) return m.number + " " + m.title;
  return number_text;
}

bool passed(const CheckResult& r) {
  return r.check.points > 0 && r.verdict.score >= r.check.points;
}

/// The error-against-run-time plot of one module: x = render time (ms, log scale), y = the check's
/// error (for image checks the fraction of pixels over tolerance); CPU checks circles, GL checks squares.
std::string error_time_plot(const std::string& title, const std::vector<const CheckResult*>& results) {
  Plot plot;
  plot.title = title;
  plot.svg_class = "plot";
  plot.x.title = "render time (ms, log scale)";
  plot.x.log = true;
  plot.y = {"error (fraction of pixels wrong)", false, 0.0, 1.0};
  plot.width = 680;
  plot.height = 320;
  PlotSeries cpu{"CPU", "#2e86de", PlotMarker::Circle, false, "point cpu", {}};
  PlotSeries gl{"GL", "#e67e22", PlotMarker::Square, false, "point gl", {}};
  for (const CheckResult* r : results)
    (r->check.backend == "gl" ? gl : cpu)
        .points.push_back({std::max(r->render_ms, 1e-3), std::clamp(r->verdict.error, 0.0, 1.0),
                           r->check.task,
                           r->check.name + ": " + number(r->render_ms) + " ms, error " +
                               number(r->verdict.error) + " (" + r->verdict.error_unit + ")"});
  plot.series = {cpu, gl};
  return plot_svg(plot);
}

}  // namespace

std::string encode_png(const Image& image) {
  const std::vector<std::uint8_t> rgba = image.to_rgba8_top_down();
  std::string out;
  stbi_write_png_to_func(
      [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                                   static_cast<std::size_t>(size));
      },
      &out, image.width(), image.height(), 4, rgba.data(), image.width() * 4);
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += {table[(v >> 18) & 63], table[(v >> 12) & 63], table[(v >> 6) & 63], table[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += {table[(v >> 18) & 63], table[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v =
        (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += {table[(v >> 18) & 63], table[(v >> 12) & 63], table[(v >> 6) & 63], '='};
  }
  return out;
}

void write_results_json(const fs::path& file, const GradeRun& run, const ModuleList& modules) {
  nlohmann::json j;
  j["score"] = run.score();
  j["execution_time"] = run.seconds;
  std::ostringstream summary;
  print_summary(run, modules, summary);
  for (const std::string& note : run.notes) summary << "note: " << note << "\n";
  j["output"] = summary.str();
  // Gradescope keeps extra_data as it is: whether the run was sandboxed, and each check's time.
  j["extra_data"] = {{"sandboxed", run.sandboxed}, {"notes", run.notes}};
  j["tests"] = nlohmann::json::array();
  for (const CheckResult& r : run.results) {
    j["tests"].push_back({{"name", r.check.name},
                          {"number", r.check.task},
                          {"score", r.verdict.score},
                          {"max_score", r.check.points},
                          {"output", r.verdict.output},
                          {"visibility", visibility_name(r.check.visibility)},
                          {"extra_data",
                           {{"seconds", r.seconds},
                            {"time_limit_seconds", r.limit_seconds},
                            {"near_time_limit", r.near_limit()},
                            {"render_ms", r.render_ms},
                            {"backend", r.check.backend},
                            {"error", r.verdict.error},
                            {"error_unit", r.verdict.error_unit},
                            {"outcome", r.outcome}}}});
  }
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  std::ofstream out(file);
  out << j.dump(2) << "\n";
  if (!out) throw InputError(file.string() + ": cannot write results");
}

void print_summary(const GradeRun& run, const ModuleList& modules, std::ostream& out) {
  std::map<std::string, std::vector<const CheckResult*>> by_module;
  for (const CheckResult& r : run.results) by_module[r.check.module].push_back(&r);
  for (const auto& [module, results] : by_module) {
    out << "module " << module_title(modules, module) << "\n";
    std::map<std::string, std::pair<double, double>> tasks;
    std::map<std::string, std::pair<int, int>> counts;
    double score = 0, max = 0;
    for (const CheckResult* r : results) {
      tasks[r->check.task].first += r->verdict.score;
      tasks[r->check.task].second += r->check.points;
      counts[r->check.task].first += passed(*r) ? 1 : 0;
      counts[r->check.task].second += 1;
      score += r->verdict.score;
      max += r->check.points;
    }
    for (const auto& [task, points] : tasks)
      out << "  " << task << "  " << std::setw(6) << number(points.first, 4) << " / " << std::setw(4)
          << number(points.second, 4) << "   " << counts[task].first << " of " << counts[task].second
          << " checks passed\n";
    out << "  total " << number(score, 4) << " / " << number(max, 4) << "\n";
  }
  out << "score " << number(run.score(), 4) << " / " << number(run.max_score(), 4) << " in "
      << number(run.seconds) << " s" << (run.sandboxed ? " (sandboxed)" : " (UNSANDBOXED)") << "\n";
  std::size_t near = 0;
  for (const CheckResult& r : run.results) near += r.near_limit() ? 1 : 0;
  if (near > 0) out << near << " check(s) used 80% or more of their time limit (marked in the report)\n";
}

void write_report_html(const fs::path& file, const GradeRun& run, const ModuleList& modules) {
  std::map<std::string, std::vector<const CheckResult*>> by_module;
  for (const CheckResult& r : run.results) by_module[r.check.module].push_back(&r);
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>gfxlab grade "
          "report</title>\n"
       << "<style>body{font-family:sans-serif;margin:2em;max-width:1100px}table{border-collapse:collapse}"
       << "td,th{border:1px solid #ccc;padding:3px "
          "8px;text-align:left}.pass{color:#1e8449}.fail{color:#c0392b}"
       << "td:not(:first-child){white-space:nowrap}"
       << "pre{background:#f6f6f6;padding:6px;overflow-x:auto}figure{display:inline-block;margin:4px}"
       << "img{image-rendering:pixelated;border:1px solid #999;max-width:320px}"
       << "figcaption{font-size:12px;text-align:center}</style></head><body>\n";
  html << "<h1>gfxlab grade report</h1>\n<p>Score <b>" << number(run.score(), 4) << " / "
       << number(run.max_score(), 4) << "</b>, " << run.results.size() << " checks in " << number(run.seconds)
       << " s"
       << (run.sandboxed ? ", each in a sandboxed child process" : ", each in a child process, UNSANDBOXED")
       << ".</p>\n";
  for (const std::string& note : run.notes)
    html << "<p class=\"note\">Note: " << xml_escape(note) << "</p>\n";
  for (const auto& [module, results] : by_module) {
    double score = 0, max = 0;
    for (const CheckResult* r : results) score += r->verdict.score, max += r->check.points;
    html << "<section class=\"module\" id=\"module-" << module << "\">\n<h2>Module "
         << xml_escape(module_title(modules, module)) << ": " << number(score, 4) << " / " << number(max, 4)
         << "</h2>\n";
    html << "<h3>Error against run time</h3>\n"
         << error_time_plot(
                "module " + module_title(modules, module) + ": each check's error against its render time",
                results);
    html << "<h3>Checks</h3>\n<table><tr><th>check</th><th>task</th><th>backend</th><th>score</th><th>render "
            "time</th><th>check time (limit)</th>"
         << "<th>error</th><th>visibility</th></tr>\n";
    for (const CheckResult* r : results)
      html << "<tr><td>" << xml_escape(r->check.name) << "</td><td>" << r->check.task << "</td><td>"
           << r->check.backend << "</td><td class=\"" << (passed(*r) ? "pass" : "fail") << "\">"
           << number(r->verdict.score, 4) << " / " << number(r->check.points, 4) << "</td><td>"
           << number(r->render_ms) << " ms</td><td" << (r->near_limit() ? " class=\"fail\"" : "") << ">"
           << number(r->seconds) << " s (" << number(r->limit_seconds) << " s)"
           << (r->near_limit() ? " near the limit" : "") << "</td><td>" << number(r->verdict.error) << " "
           << xml_escape(r->verdict.error_unit) << "</td><td>" << visibility_name(r->check.visibility)
           << "</td></tr>\n";
    html << "</table>\n";
    for (const CheckResult* r : results) {
      html << "<div class=\"check\"><h4 class=\"" << (passed(*r) ? "pass" : "fail") << "\">"
           << xml_escape(r->check.name) << "</h4>\n<pre>" << xml_escape(r->verdict.output) << "</pre>\n";
      for (const ReportImage& image : r->verdict.images)
        html << "<figure><img alt=\"" << xml_escape(image.label) << "\" src=\"data:image/png;base64,"
             << base64(encode_png(image.image)) << "\" width=\"" << std::min(320, image.image.width() * 4)
             << "\"><figcaption>" << xml_escape(image.label) << "</figcaption></figure>\n";
      html << "</div>\n";
    }
    html << "</section>\n";
  }
  // Counts for the browser test (tests/grade/report_browser_test.cpp), set once everything has loaded.
  html << "<script>window.addEventListener('load',function(){var b=document.body,i=document.images,n=0;"
       << "for(var k=0;k<i.length;++k)if(i[k].complete&&i[k].naturalWidth>0)++n;"
       << "b.dataset.imagesTotal=i.length;b.dataset.imagesLoaded=n;"
       << "b.dataset.plotPoints=document.querySelectorAll('svg.plot .point').length;});</script>\n";
  html << "</body></html>\n";
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  std::ofstream out(file);
  out << html.str();
  if (!out) throw InputError(file.string() + ": cannot write the report");
}

}  // namespace gfxlab
