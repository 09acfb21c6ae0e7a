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
#include "modules/check_lists.h"

namespace gfxlab {

namespace {

namespace fs = std::filesystem;

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string number(double v, int digits = 3) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

std::string module_title(const std::string& number_text) {
  for (const ModuleChecks& m : all_module_checks())
    if (m.number == number_text) return m.number + " " + m.title;
  return number_text;
}

bool passed(const CheckResult& r) {
  return r.check.points > 0 && r.verdict.score >= r.check.points;
}

/// The error-against-run-time plot of one module: x = render time (ms, log scale), y = error as the
/// fraction of pixels wrong; CPU checks blue circles, GL checks orange squares.
std::string plot_svg(const std::vector<const CheckResult*>& results) {
  const double w = 640, h = 300, left = 60, right = 20, top = 20, bottom = 45;
  double lo = 1e9, hi = 0;
  for (const CheckResult* r : results) {
    const double ms = std::max(r->render_ms, 1e-3);
    lo = std::min(lo, ms);
    hi = std::max(hi, ms);
  }
  if (results.empty()) lo = 1e-3, hi = 1;
  const double llo = std::floor(std::log10(lo)), lhi = std::max(llo + 1, std::ceil(std::log10(hi)));
  auto px = [&](double ms) {
    return left + (std::log10(std::max(ms, 1e-3)) - llo) / (lhi - llo) * (w - left - right);
  };
  auto py = [&](double err) { return top + (1.0 - std::clamp(err, 0.0, 1.0)) * (h - top - bottom); };
  std::ostringstream svg;
  svg << "<svg class=\"plot\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
      << "\" viewBox=\"0 0 " << w << " " << h << "\">\n";
  svg << "<rect x=\"0\" y=\"0\" width=\"" << w << "\" height=\"" << h << "\" fill=\"#fff\"/>\n";
  svg << "<line x1=\"" << left << "\" y1=\"" << h - bottom << "\" x2=\"" << w - right << "\" y2=\""
      << h - bottom << "\" stroke=\"#333\"/>\n<line x1=\"" << left << "\" y1=\"" << top << "\" x2=\"" << left
      << "\" y2=\"" << h - bottom << "\" stroke=\"#333\"/>\n";
  for (double e = llo; e <= lhi + 1e-9; e += 1) {
    const double x = px(std::pow(10.0, e));
    svg << "<line x1=\"" << x << "\" y1=\"" << h - bottom << "\" x2=\"" << x << "\" y2=\"" << h - bottom + 5
        << "\" stroke=\"#333\"/><text x=\"" << x << "\" y=\"" << h - bottom + 18
        << "\" font-size=\"11\" text-anchor=\"middle\">" << number(std::pow(10.0, e), 6) << "</text>\n";
  }
  for (double f : {0.0, 0.25, 0.5, 0.75, 1.0})
    svg << "<text x=\"" << left - 6 << "\" y=\"" << py(f) + 4 << "\" font-size=\"11\" text-anchor=\"end\">"
        << f << "</text><line x1=\"" << left << "\" y1=\"" << py(f) << "\" x2=\"" << w - right << "\" y2=\""
        << py(f) << "\" stroke=\"#eee\"/>\n";
  svg << "<text x=\"" << (left + w - right) / 2 << "\" y=\"" << h - 8
      << "\" font-size=\"12\" text-anchor=\"middle\">render time (ms, log scale)</text>\n";
  svg << "<text x=\"14\" y=\"" << (top + h - bottom) / 2 << "\" font-size=\"12\" text-anchor=\"middle\" "
      << "transform=\"rotate(-90 14 " << (top + h - bottom) / 2
      << ")\">error (fraction of pixels wrong)</text>\n";
  for (const CheckResult* r : results) {
    const double x = px(r->render_ms), y = py(r->verdict.error);
    const std::string title = html_escape(r->check.name + ": " + number(r->render_ms) + " ms, error " +
                                          number(r->verdict.error) + " (" + r->verdict.error_unit + ")");
    if (r->check.backend == "gl")
      svg << "<rect class=\"point gl\" x=\"" << x - 5 << "\" y=\"" << y - 5
          << "\" width=\"10\" height=\"10\" fill=\"#e67e22\" fill-opacity=\"0.8\"><title>" << title
          << "</title></rect>\n";
    else
      svg << "<circle class=\"point cpu\" cx=\"" << x << "\" cy=\"" << y
          << "\" r=\"5\" fill=\"#2e86de\" fill-opacity=\"0.8\"><title>" << title << "</title></circle>\n";
  }
  svg << "<circle cx=\"" << w - 150 << "\" cy=\"" << top + 8 << "\" r=\"5\" fill=\"#2e86de\"/><text x=\""
      << w - 140 << "\" y=\"" << top + 12 << "\" font-size=\"11\">CPU</text><rect x=\"" << w - 95 << "\" y=\""
      << top + 3 << "\" width=\"10\" height=\"10\" fill=\"#e67e22\"/><text x=\"" << w - 80 << "\" y=\""
      << top + 12 << "\" font-size=\"11\">GL</text>\n</svg>\n";
  return svg.str();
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

void write_results_json(const fs::path& file, const GradeRun& run) {
  nlohmann::json j;
  j["score"] = run.score();
  j["execution_time"] = run.seconds;
  std::ostringstream summary;
  print_summary(run, summary);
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

void print_summary(const GradeRun& run, std::ostream& out) {
  std::map<std::string, std::vector<const CheckResult*>> by_module;
  for (const CheckResult& r : run.results) by_module[r.check.module].push_back(&r);
  for (const auto& [module, results] : by_module) {
    out << "module " << module_title(module) << "\n";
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

void write_report_html(const fs::path& file, const GradeRun& run) {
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
    html << "<p class=\"note\">Note: " << html_escape(note) << "</p>\n";
  for (const auto& [module, results] : by_module) {
    double score = 0, max = 0;
    for (const CheckResult* r : results) score += r->verdict.score, max += r->check.points;
    html << "<section class=\"module\" id=\"module-" << module << "\">\n<h2>Module "
         << html_escape(module_title(module)) << ": " << number(score, 4) << " / " << number(max, 4)
         << "</h2>\n";
    html << "<h3>Error against run time</h3>\n" << plot_svg(results);
    html << "<h3>Checks</h3>\n<table><tr><th>check</th><th>task</th><th>backend</th><th>score</th><th>render "
            "time</th><th>check time (limit)</th>"
         << "<th>error</th><th>visibility</th></tr>\n";
    for (const CheckResult* r : results)
      html << "<tr><td>" << html_escape(r->check.name) << "</td><td>" << r->check.task << "</td><td>"
           << r->check.backend << "</td><td class=\"" << (passed(*r) ? "pass" : "fail") << "\">"
           << number(r->verdict.score, 4) << " / " << number(r->check.points, 4) << "</td><td>"
           << number(r->render_ms) << " ms</td><td" << (r->near_limit() ? " class=\"fail\"" : "") << ">"
           << number(r->seconds) << " s (" << number(r->limit_seconds) << " s)"
           << (r->near_limit() ? " near the limit" : "") << "</td><td>" << number(r->verdict.error) << " "
           << html_escape(r->verdict.error_unit) << "</td><td>" << visibility_name(r->check.visibility)
           << "</td></tr>\n";
    html << "</table>\n";
    for (const CheckResult* r : results) {
      html << "<div class=\"check\"><h4 class=\"" << (passed(*r) ? "pass" : "fail") << "\">"
           << html_escape(r->check.name) << "</h4>\n<pre>" << html_escape(r->verdict.output) << "</pre>\n";
      for (const ReportImage& image : r->verdict.images)
        html << "<figure><img alt=\"" << html_escape(image.label) << "\" src=\"data:image/png;base64,"
             << base64(encode_png(image.image)) << "\" width=\"" << std::min(320, image.image.width() * 4)
             << "\"><figcaption>" << html_escape(image.label) << "</figcaption></figure>\n";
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
