#include "cli/commands.h"

#include <unistd.h>

#include <CLI/CLI.hpp>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/handout.h"
#include "core/errors.h"
#include "core/paths.h"
#include "core/timing.h"
#include "grade/check_runner.h"
#include "image/compare.h"
#include "module_api/implementation.h"
#include "module_api/render.h"
#include "module_api/sweep.h"
#include "modules/registry.h"
#include "scene/view.h"
#include "viewer/viewer.h"

namespace gfxlab {

namespace {

namespace fs = std::filesystem;

/// Options shared by render and compare.
struct SceneOptions {
  std::string module;
  std::string scene;  ///< empty: the module's default scene
  std::string size;   ///< "WxH"; empty: the scene's size
  std::vector<std::string> sets;
  std::string eye;     ///< "X,Y,Z"; empty: the scene's
  std::string target;  ///< "X,Y,Z"; empty: the scene's
  std::string view;    ///< a name from the scene's `views`; empty: its camera
  bool verbose = false;
};

/// A module, a scene (with --view, --eye and --target applied) and parameters, resolved from SceneOptions.
struct Job {
  std::unique_ptr<Module> module;
  std::unique_ptr<GroundTruth> truth;  ///< null for a module without one
  Scene scene;
  int width = 0, height = 0;
  std::unique_ptr<ParameterValues> params;
};

void add_scene_options(CLI::App* cmd, SceneOptions& o) {
  cmd->add_option("module", o.module, "module number (01) or slug (dda_lines)")->required();
  cmd->add_option("scene", o.scene, "scene file (default: the module's first bundled scene)");
  cmd->add_option("--size", o.size, "image size WxH (default: the scene's)");
  cmd->add_option("--set", o.sets, "parameter value name=value (repeatable)");
  cmd->add_option("--view", o.view, "a named view of the scene (its `views`) instead of its camera");
  cmd->add_option("--eye", o.eye, "put the camera's eye at X,Y,Z (world space; after --view)");
  cmd->add_option("--target", o.target, "aim the camera at X,Y,Z (world space; after --view)");
  cmd->add_flag("--verbose,-v", o.verbose, "list the buffers and stages that were set up");
}

/// "X,Y,Z" as three finite numbers; throws UsageError naming `option`.
glm::vec3 parse_point(const std::string& text, const std::string& option) {
  glm::vec3 p(0.0f);
  char comma1 = 0, comma2 = 0;
  std::istringstream in(text);
  if (!(in >> p.x >> comma1 >> p.y >> comma2 >> p.z) || comma1 != ',' || comma2 != ',' || !in.eof() ||
      !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    throw UsageError(option + ": expected X,Y,Z (three finite numbers), got '" + text + "'");
  return p;
}

/// The camera moves the options ask for (--view, --eye, --target).
ViewOverride view_override(const SceneOptions& o) {
  ViewOverride view;
  view.view = o.view;
  if (!o.eye.empty()) view.eye = parse_point(o.eye, "--eye");
  if (!o.target.empty()) view.target = parse_point(o.target, "--target");
  return view;
}

std::pair<int, int> parse_size(const std::string& text) {
  int w = 0, h = 0;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || !in.eof() || w < 1 || h < 1 || w > 16384 || h > 16384)
    throw UsageError("--size: expected WxH with 1..16384 per side, got '" + text + "'");
  return {w, h};
}

Job make_job(const SceneOptions& o) {
  Job job;
  // Usage is checked before any file is read, so a usage error is reported as one (exit 2).
  job.module = find_module(o.module);
  job.truth = find_truth(o.module);
  const ModuleInfo& info = job.module->info();
  job.params = std::make_unique<ParameterValues>(info.parameters);
  for (const std::string& s : o.sets) job.params->set_assignment(s);
  std::optional<std::pair<int, int>> size;
  if (!o.size.empty()) size = parse_size(o.size);
  const ViewOverride view = view_override(o);
  const std::string scene_name = o.scene.empty() ? info.scenes.front() : o.scene;
  job.scene = staged_scene(load_scene(resolve_user_path(scene_name)), view);
  std::tie(job.width, job.height) = size.value_or(std::pair{job.scene.width, job.scene.height});
  return job;
}

std::string describe_job(const Job& job) {
  const ModuleInfo& info = job.module->info();
  return info.number + " " + info.slug + " / " + job.scene.name + " (" + std::to_string(job.width) + "x" +
         std::to_string(job.height) + ", " + job.params->summary() + ")";
}

void print_log(const std::string& title, const StageLog& log, std::ostream& out) {
  out << title << ":\n";
  for (const StageEntry& e : log.entries())
    out << "  " << std::left << std::setw(8) << e.kind << e.detail << "\n";
}

void print_warnings(const StageLog& log, std::ostream& err) {
  for (const StageEntry& e : log.entries())
    if (e.kind == "warning") err << "warning: " << e.detail << "\n";
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

/// `v` to `digits` significant digits: errors and measures span many decades (1e-11 m is not 0).
std::string significant(double v, int digits = 6) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

// ---- list ----------------------------------------------------------------------------------------

int run_list(std::ostream& out) {
  for (const auto& module : all_modules()) {
    const ModuleInfo& info = module->info();
    int points = 0;
    for (const Task& t : info.tasks) points += t.points;
    out << info.number << "  " << info.slug << "  " << info.title << "  (" << points << " points)\n";
    out << "  tasks:\n";
    for (const Task& t : info.tasks)
      out << "    " << t.id << "  " << std::setw(3) << t.points << " pts  " << t.description << "\n";
    out << "  parameters:\n";
    for (const Parameter& p : info.parameters) {
      out << "    " << p.name << " (" << type_name(p.type);
      if (p.type == Parameter::Type::Choice) {
        out << ":";
        for (const std::string& c : p.choices) out << " " << c;
      } else if (p.type != Parameter::Type::Bool) {
        out << " " << p.min << ".." << p.max;
      }
      out << "; default " << p.default_value << ")" << (p.name == info.quality_knob ? " [quality knob]" : "")
          << "  " << p.description << "\n";
    }
    out << "  scenes:\n";
    for (const std::string& s : info.scenes) out << "    " << s << "\n";
    if (!info.buffers.empty()) {
      out << "  buffers (--buffer):\n";
      for (const BufferView& b : info.buffers) out << "    " << b.name << "  " << b.description << "\n";
    }
  }
  return 0;
}

// ---- render --------------------------------------------------------------------------------------

struct RenderOptions {
  SceneOptions scene;
  std::string backend = "cpu";
  std::string out;
  std::string buffer;  ///< write this buffer view's picture instead of the image; empty: the image
  std::string data;    ///< write the module's data (data_out) here, CSV or JSON; empty: none
};

/// The module's data for the job (Module::data_out, the CPU version's), written to `path`.
void write_module_data(const Job& job, const std::string& path, std::ostream& out) {
  StageLog quiet;
  const RenderRequest request{job.scene, job.width, job.height, *job.params, quiet};
  const std::optional<DataTable> table = job.module->data_out(request);
  if (!table)
    throw UsageError("--data: module " + job.module->info().number +
                     " writes no data (the animated modules write their pose track or trajectory)");
  write_data_table(*table, path);
  out << "wrote " << table->rows.size() << " rows (" << table->what << ") -> " << path << "\n";
}

int run_render(const RenderOptions& o, std::ostream& out, std::ostream& err) {
  Job job = make_job(o.scene);
  std::optional<BufferRequest> buffer;
  if (!o.buffer.empty()) {
    check_buffer_name(job.module->info(), o.buffer);
    buffer.emplace(o.buffer);
  }
  BufferRequest* wanted = buffer ? &*buffer : nullptr;
  RenderOutput result;
  if (o.backend == "cpu") {
    result = render_cpu(*job.module, job.scene, job.width, job.height, *job.params, wanted);
  } else {
    GlSession gl;
    result = render_gl(*job.module, job.scene, job.width, job.height, *job.params, gl, wanted);
  }
  write_png(o.out, buffer ? *buffer->picture() : result.image);
  print_warnings(result.log, err);
  if (!o.data.empty()) write_module_data(job, o.data, out);
  out << "rendered " << describe_job(job) << " with " << o.backend << " in " << fixed(result.milliseconds, 3)
      << " ms -> " << o.out << (buffer ? " (buffer " + o.buffer + ")" : std::string()) << "\n";
  if (o.scene.verbose) print_log(o.backend + " set-up and stages", result.log, out);
  return 0;
}

// ---- compare -------------------------------------------------------------------------------------

struct CompareOptions {
  SceneOptions scene;
  std::string out_dir = "gfxlab-out";
  int runs = 5;
  int tolerance = 0;
  bool json = false;
};

/// Renders `runs` times and keeps the last output with the median time.
template <typename RenderOnce>
RenderOutput timed_runs(int runs, RenderOnce render_once) {
  std::vector<double> times;
  RenderOutput last;
  for (int i = 0; i < runs; ++i) {
    last = render_once();
    times.push_back(last.milliseconds);
  }
  last.milliseconds = median(times);
  return last;
}

int run_compare(const CompareOptions& o, std::ostream& out, std::ostream& err) {
  Job job = make_job(o.scene);
  GlSession gl;
  const RenderOutput cpu = timed_runs(
      o.runs, [&] { return render_cpu(*job.module, job.scene, job.width, job.height, *job.params); });
  const RenderOutput glr = timed_runs(
      o.runs, [&] { return render_gl(*job.module, job.scene, job.width, job.height, *job.params, gl); });
  const ImageDiff diff = compare_images(cpu.image, glr.image, o.tolerance);
  StageLog quiet;
  const RenderRequest request{job.scene, job.width, job.height, *job.params, quiet};
  const std::vector<Metric> metrics =
      cpu_gl_metrics(*job.module, job.truth.get(), request, cpu.image, glr.image);

  const fs::path dir = o.out_dir;
  write_png(dir / "cpu.png", cpu.image);
  write_png(dir / "gl.png", glr.image);
  write_png(dir / "diff.png", difference_heat_map(cpu.image, glr.image));
  print_warnings(cpu.log, err);

  if (o.json) {
    nlohmann::json j;
    j["module"] = job.module->info().number;
    j["slug"] = job.module->info().slug;
    j["scene"] = job.scene.file;
    j["width"] = job.width;
    j["height"] = job.height;
    j["parameters"] = job.params->summary();
    j["runs"] = o.runs;
    j["cpu_ms"] = cpu.milliseconds;
    j["gl_ms"] = glr.milliseconds;
    j["max_abs"] = diff.max_abs_any();
    j["max_abs_rgba"] = {diff.max_abs[0], diff.max_abs[1], diff.max_abs[2], diff.max_abs[3]};
    j["mean_abs"] = diff.mean_abs_rgb();
    j["mean_abs_rgba"] = {diff.mean_abs[0], diff.mean_abs[1], diff.mean_abs[2], diff.mean_abs[3]};
    j["tolerance"] = o.tolerance;
    j["differing_pixels"] = diff.differing_pixels;
    j["psnr"] = std::isfinite(diff.psnr) ? nlohmann::json(diff.psnr) : nlohmann::json(nullptr);
    j["identical"] = !std::isfinite(diff.psnr);
    nlohmann::json m = nlohmann::json::object();
    for (const Metric& metric : metrics) m[metric.name] = metric.value;
    j["metrics"] = m;
    j["images"] = {{"cpu", (dir / "cpu.png").string()},
                   {"gl", (dir / "gl.png").string()},
                   {"diff", (dir / "diff.png").string()}};
    out << j.dump(2) << "\n";
    return 0;
  }
  out << "compare " << describe_job(job) << ", median of " << o.runs << " runs\n";
  out << "  cpu  " << std::setw(10) << fixed(cpu.milliseconds, 3) << " ms\n";
  out << "  gl   " << std::setw(10) << fixed(glr.milliseconds, 3) << " ms\n";
  out << "  error cpu vs gl: max abs " << diff.max_abs_any() << " (rgba " << diff.max_abs[0] << " "
      << diff.max_abs[1] << " " << diff.max_abs[2] << " " << diff.max_abs[3] << "), mean abs "
      << fixed(diff.mean_abs_rgb(), 4) << ", differing pixels " << diff.differing_pixels << " (tolerance "
      << o.tolerance << "), PSNR "
      << (std::isfinite(diff.psnr) ? fixed(diff.psnr, 2) + " dB" : std::string("inf (identical)")) << "\n";
  for (const Metric& metric : metrics)
    out << "  " << metric.name << " " << significant(metric.value) << " " << metric.unit << "\n";
  out << "  wrote " << (dir / "cpu.png").string() << ", " << (dir / "gl.png").string() << ", "
      << (dir / "diff.png").string() << "\n";
  if (o.scene.verbose) {
    print_log("cpu set-up and stages", cpu.log, out);
    print_log("gl set-up and stages", glr.log, out);
  }
  return 0;
}

// ---- sweep ---------------------------------------------------------------------------------------

struct SweepCliOptions {
  SceneOptions scene;
  std::string out_dir = "gfxlab-out/sweep";
  std::string knob;           ///< the parameter to turn; empty: the module's quality knob
  std::string values;         ///< comma-separated; empty: every value of the knob
  std::string series_values;  ///< comma-separated values of the module's series parameter
  int runs = 3;
  bool json = false;
  bool cpu_only = false;
};

nlohmann::json sweep_json(const SweepResult& r, const fs::path& dir) {
  nlohmann::json j;
  j["module"] = r.module;
  j["slug"] = r.slug;
  j["scene"] = r.scene;
  j["width"] = r.width;
  j["height"] = r.height;
  j["knob"] = r.knob;
  j["series"] = r.series;
  j["runs"] = r.runs;
  j["ground_truth"] = r.truth.has_value();
  j["truth_ms"] = r.truth_ms;
  j["error"] = r.error_name;
  j["error_unit"] = r.error_unit;
  j["plot"] = (dir / "sweep.svg").string();
  auto optional_number = [](const std::optional<double>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json();
  };
  nlohmann::json points = nlohmann::json::array();
  for (const SweepPoint& p : r.points) {
    nlohmann::json q;
    if (!r.series.empty()) q["series"] = p.series;
    q["value"] = p.value;
    q["cpu_ms"] = p.cpu_ms;
    q["cpu_error"] = optional_number(p.cpu_error);
    for (const Metric& m : p.cpu_details) q["cpu_details"][m.name] = m.value;
    if (r.gl) {
      q["gl_ms"] = p.gl_ms;
      q["gl_error"] = optional_number(p.gl_error);
      for (const Metric& m : p.gl_details) q["gl_details"][m.name] = m.value;
      q["cpu_vs_gl_mean_abs"] = p.cpu_vs_gl_mean_abs;
      q["cpu_vs_gl_differing_pixels"] = p.cpu_vs_gl_differing;
    }
    points.push_back(q);
  }
  j["points"] = points;
  return j;
}

std::string sweep_csv(const SweepResult& r) {
  std::ostringstream csv;
  if (!r.series.empty()) csv << r.series << ",";
  csv << r.knob << ",cpu_ms,cpu_error,gl_ms,gl_error,cpu_vs_gl_mean_abs,cpu_vs_gl_differing_pixels";
  // The module's truth details (the same names at every point) follow, CPU's then GL's.
  const std::vector<Metric> details = r.points.empty() ? std::vector<Metric>{} : r.points.front().cpu_details;
  for (const Metric& m : details) csv << ",cpu_" << m.name;
  if (r.gl)
    for (const Metric& m : details) csv << ",gl_" << m.name;
  csv << "\n";
  auto cell = [](const std::optional<double>& v) { return v ? significant(*v, 9) : std::string(); };
  auto detail_cells = [&](const std::vector<Metric>& values) {
    for (std::size_t k = 0; k < details.size(); ++k)
      csv << "," << (k < values.size() ? significant(values[k].value, 9) : std::string());
  };
  for (const SweepPoint& p : r.points) {
    if (!r.series.empty()) csv << p.series << ",";
    csv << p.value << "," << fixed(p.cpu_ms, 4) << "," << cell(p.cpu_error) << ",";
    if (r.gl && !p.gl_refused.empty())
      csv << ",,,";  // not run
    else if (r.gl)
      csv << fixed(p.gl_ms, 4) << "," << cell(p.gl_error) << "," << fixed(p.cpu_vs_gl_mean_abs, 4) << ","
          << p.cpu_vs_gl_differing;
    else
      csv << ",,,";
    detail_cells(p.cpu_details);
    if (r.gl) detail_cells(p.gl_details);
    csv << "\n";
  }
  return csv.str();
}

/// A knob value as a file-name part ("reversed_float32", "4").
std::string file_part(const std::string& value) {
  std::string out;
  for (char c : value) out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  return out;
}

/// One version's truth details under its sweep row: "      cpu: wrongly_lit 12 pixels, ...".
void print_details(std::ostream& out, const char* version, const std::vector<Metric>& details) {
  if (details.empty()) return;
  out << "      " << version << ":";
  for (std::size_t k = 0; k < details.size(); ++k)
    out << (k ? ", " : " ") << details[k].name << " " << significant(details[k].value, 4) << " "
        << details[k].unit;
  out << "\n";
}

int run_sweep_command(const SweepCliOptions& o, std::ostream& out, std::ostream& err) {
  Job job = make_job(o.scene);
  SweepOptions options;
  options.sets = o.scene.sets;
  options.knob = o.knob;
  options.runs = o.runs;
  options.gl = !o.cpu_only;
  std::stringstream list(o.values);
  for (std::string item; std::getline(list, item, ',');)
    if (!item.empty()) options.values.push_back(item);
  std::stringstream series_list(o.series_values);
  for (std::string item; std::getline(series_list, item, ',');)
    if (!item.empty()) options.series_values.push_back(item);
  std::unique_ptr<GlSession> gl;
  if (options.gl) gl = std::make_unique<GlSession>();
  const SweepResult r =
      run_sweep(*job.module, job.truth.get(), job.scene, job.width, job.height, options, gl.get());

  const fs::path dir = o.out_dir;
  fs::create_directories(dir);
  write_text_file(dir / "sweep.svg", sweep_svg(r));
  const std::optional<std::string> cost = sweep_cost_svg(r);
  if (cost) write_text_file(dir / "sweep-cost.svg", *cost);
  write_text_file(dir / "sweep.csv", sweep_csv(r));
  const nlohmann::json j = sweep_json(r, dir);
  write_text_file(dir / "sweep.json", j.dump(2) + "\n");
  if (r.truth) write_png(dir / "truth.png", *r.truth);
  for (const SweepPoint& p : r.points) {
    const std::string name =
        (p.series.empty() ? "" : file_part(p.series) + "-") + file_part(p.value) + ".png";
    write_png(dir / ("cpu-" + name), p.cpu_image);
    if (r.gl && p.gl_refused.empty()) write_png(dir / ("gl-" + name), p.gl_image);
  }
  (void)err;
  if (o.json) {
    out << j.dump(2) << "\n";
    return 0;
  }
  out << "sweep " << r.module << " " << r.slug << " / " << job.scene.name << " (" << r.width << "x"
      << r.height << "), knob " << r.knob << (r.series.empty() ? "" : " in each series of " + r.series)
      << ", median of " << r.runs << " runs\n";
  for (const std::string& s : job.module->info().sweep_sets)
    out << "  starting from " << s << " (the module's sweep setting; --set overrides it)\n";
  if (r.truth)
    out << "  error: " << r.error_name << " against the ground truth, in " << r.error_unit << " (truth took "
        << fixed(r.truth_ms, 1) << " ms)\n";
  else
    out << "  error: no ground truth here (this module has none, or this is the student handout, which holds "
           "no references); only CPU vs GL is reported\n";
  auto cell = [](const std::optional<double>& v) { return v ? significant(*v, 4) : std::string("-"); };
  out << "  ";
  if (!r.series.empty()) out << std::left << std::setw(18) << r.series;
  out << std::left << std::setw(18) << r.knob << std::right << std::setw(11) << "cpu ms" << std::setw(12)
      << "cpu error";
  if (r.gl) out << std::setw(11) << "gl ms" << std::setw(12) << "gl error" << std::setw(14) << "cpu vs gl";
  out << "\n";
  for (const SweepPoint& p : r.points) {
    out << "  ";
    if (!r.series.empty()) out << std::left << std::setw(18) << p.series;
    out << std::left << std::setw(18) << p.value << std::right << std::setw(11) << fixed(p.cpu_ms, 3)
        << std::setw(12) << cell(p.cpu_error);
    if (r.gl && p.gl_refused.empty())
      out << std::setw(11) << fixed(p.gl_ms, 3) << std::setw(12) << cell(p.gl_error) << std::setw(14)
          << fixed(p.cpu_vs_gl_mean_abs, 4);
    out << "\n";
    print_details(out, "cpu", p.cpu_details);
    if (r.gl) print_details(out, "gl", p.gl_details);
    if (r.gl && !p.gl_refused.empty()) out << "      gl: not run (" << p.gl_refused << ")\n";
  }
  out << "  (cpu vs gl: mean abs difference in 8-bit steps)\n";
  out << "  wrote " << (dir / "sweep.svg").string() << (cost ? ", sweep-cost.svg" : "")
      << ", sweep.csv, sweep.json and the images to " << dir.string() << "\n";
  return 0;
}

// ---- grade ----------------------------------------------------------------------------------------

/// `gfxlab grade --update-golden [--modules ..] [--backend ..]`: the one grading job that stays in this
/// binary, since it renders with the linked reference solutions.
int run_update_golden(const std::string& modules, const std::string& backend, std::ostream& out) {
  for (const fs::path& path :
       update_goldens(module_registry(), module_numbers(module_registry(), modules), backend))
    out << "wrote " << path.string() << "\n";
  return 0;
}

/// `gfxlab grade ...`: hands over to the grader beside this binary (gfxlab-grade, which links no
/// student code), naming this build's check runner and student directory. Returns only on failure.
int hand_over_to_grader(int argc, const char* const* argv, std::ostream& err) {
  const fs::path dir = current_executable().parent_path();
  const std::string grader = (dir / "gfxlab-grade").string();
  std::vector<std::string> args = {grader};
  bool runner_given = false, student_given = false;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    runner_given = runner_given || a.rfind("--runner", 0) == 0;
    student_given = student_given || a.rfind("--student-dir", 0) == 0;
    args.push_back(a);
  }
  if (!runner_given) args.insert(args.end(), {"--runner", (dir / "gfxlab-check").string()});
  if (!student_given) args.insert(args.end(), {"--student-dir", student_directory().string()});
  std::vector<char*> c_args;
  for (std::string& a : args) c_args.push_back(a.data());
  c_args.push_back(nullptr);
  std::fflush(nullptr);
  execv(grader.c_str(), c_args.data());
  err << "gfxlab: cannot start the grader " << grader << ": " << std::strerror(errno)
      << " (build the gfxlab-grade target)\n";
  return 1;
}

/// `gfxlab grade`: --update-golden here, everything else in the grader.
int run_grade_command(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  bool update = false;
  std::string modules, backend = "both";
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const std::string next = i + 1 < argc ? argv[i + 1] : "";
    update = update || a == "--update-golden";
    if (a == "--modules") modules = next;
    if (a.rfind("--modules=", 0) == 0) modules = a.substr(10);
    if (a == "--backend") backend = next;
    if (a.rfind("--backend=", 0) == 0) backend = a.substr(10);
  }
  if (!update) return hand_over_to_grader(argc, argv, err);
  try {
    return run_update_golden(modules, backend, out);
  } catch (const UsageError& e) {
    err << "gfxlab: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "gfxlab: " << e.what() << "\n";
    return 1;
  }
}

// ---- view ----------------------------------------------------------------------------------------

struct ViewCliOptions {
  ViewerOptions viewer;
  std::string size;     ///< "WxH" render size
  std::string window;   ///< "WxH" window size
  std::string inspect;  ///< "X,Y" image pixel
  std::string view, eye, target;
  bool no_grid = false;
};

int run_view(ViewCliOptions o, std::ostream& out, std::ostream& err) {
  if (!o.size.empty()) std::tie(o.viewer.width, o.viewer.height) = parse_size(o.size);
  if (!o.window.empty()) {
    try {
      std::tie(o.viewer.window_width, o.viewer.window_height) = parse_size(o.window);
    } catch (const UsageError&) {
      throw UsageError("--window: expected WxH, got '" + o.window + "'");
    }
  }
  if (!o.inspect.empty()) {
    char comma = 0;
    std::istringstream in(o.inspect);
    if (!(in >> o.viewer.inspect_x >> comma >> o.viewer.inspect_y) || comma != ',' || !in.eof() ||
        o.viewer.inspect_x < 0 || o.viewer.inspect_y < 0)
      throw UsageError("--inspect: expected X,Y (an image pixel), got '" + o.inspect + "'");
  }
  o.viewer.grid = !o.no_grid;
  SceneOptions camera;
  camera.view = o.view;
  camera.eye = o.eye;
  camera.target = o.target;
  o.viewer.camera = view_override(camera);
  return run_viewer(module_registry(), o.viewer, out, err);
}

}  // namespace

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  if (argc >= 2 && std::string(argv[1]) == "grade") return run_grade_command(argc, argv, out, err);
  CLI::App app{"gfxlab: every lecture algorithm twice, in software and on the GL pipeline"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("gfxlab (student code: ") + student_implementation() + ")");

  CLI::App* list = app.add_subcommand("list", "list the modules, their tasks, parameters and scenes");

  RenderOptions render_opts;
  CLI::App* render = app.add_subcommand("render", "render a scene with one version and print its run time");
  add_scene_options(render, render_opts.scene);
  render->add_option("--backend", render_opts.backend, "cpu or gl")->check(CLI::IsMember({"cpu", "gl"}));
  render->add_option("--out,-o", render_opts.out, "output PNG")->required();
  render->add_option(
      "--buffer", render_opts.buffer,
      "write this intermediate buffer's picture instead of the image (gfxlab list names them)");
  render->add_option(
      "--data", render_opts.data,
      "also write the CPU version's numbers (a trajectory, a pose track) to this .csv or .json");

  CompareOptions compare_opts;
  CLI::App* compare =
      app.add_subcommand("compare", "render both versions; print run times and the error between them");
  add_scene_options(compare, compare_opts.scene);
  compare->add_option("--out,-o", compare_opts.out_dir, "directory for cpu.png, gl.png, diff.png")
      ->capture_default_str();
  compare->add_option("--runs", compare_opts.runs, "runs per version; the median time is reported")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  compare->add_option("--tolerance", compare_opts.tolerance, "8-bit steps a channel may differ by")
      ->check(CLI::Range(0, 255))
      ->capture_default_str();
  compare->add_flag("--json", compare_opts.json, "print one JSON object");

  SweepCliOptions sweep_opts;
  CLI::App* sweep = app.add_subcommand(
      "sweep", "turn the module's quality knob: error against ground truth beside run time, both versions");
  add_scene_options(sweep, sweep_opts.scene);
  sweep
      ->add_option("--out,-o", sweep_opts.out_dir,
                   "directory for sweep.svg, sweep.csv, sweep.json and images")
      ->capture_default_str();
  sweep->add_option("--knob", sweep_opts.knob,
                    "the parameter to turn (default: the module's quality knob; gfxlab list names them)");
  sweep->add_option("--values", sweep_opts.values, "comma-separated knob values (default: all)");
  sweep->add_option("--series-values", sweep_opts.series_values,
                    "comma-separated values of the module's second knob, one series each (default: all; "
                    "--set NAME=VALUE fixes it instead)");
  sweep->add_option("--runs", sweep_opts.runs, "runs per version and value; the median time is reported")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  sweep->add_flag("--json", sweep_opts.json, "print the sweep as one JSON object");
  sweep->add_flag("--cpu-only", sweep_opts.cpu_only, "sweep the CPU version only (no GL context)");

  ViewCliOptions view_opts;
  CLI::App* view = app.add_subcommand("view",
                                      "the live viewer: CPU / GL / side by side / difference / wipe, pixel "
                                      "grid, hot reload (needs a display)");
  view->add_option("--module,-m", view_opts.viewer.module, "module number (01) or slug")
      ->capture_default_str();
  view->add_option("--scene", view_opts.viewer.scene,
                   "scene file (default: the module's first bundled scene)");
  view->add_option("--set", view_opts.viewer.sets, "parameter value name=value (repeatable)");
  view->add_option("--mode", view_opts.viewer.mode, "cpu, gl, split, diff, wipe or buffer")
      ->check(CLI::IsMember({"cpu", "gl", "split", "diff", "wipe", "buffer"}))
      ->capture_default_str();
  view->add_option("--size", view_opts.size, "render size WxH (default: the scene's)");
  view->add_option("--pixel-scale", view_opts.viewer.pixel_scale,
                   "render at 1/N of the viewport and show each pixel N x N (1, 2, 4 ... 32)");
  view->add_option("--zoom", view_opts.viewer.zoom, "screen pixels per image pixel at a fixed size (0: fit)")
      ->check(CLI::Range(0, 32));
  view->add_flag("--no-grid", view_opts.no_grid, "no grid lines or pixel centres");
  view->add_flag("--overlay", view_opts.viewer.overlay, "draw the scene's ideal lines over the pixels");
  view->add_option("--window", view_opts.window, "window size WxH (default 1280x720)");
  view->add_option("--ui-scale", view_opts.viewer.ui_scale, "UI scale for projectors")
      ->check(CLI::Range(0.5, 4.0));
  view->add_option("--inspect", view_opts.inspect, "screenshots: show the inspector for image pixel X,Y");
  view->add_option("--buffer", view_opts.viewer.buffer,
                   "the buffer --mode buffer shows (gfxlab list names them)");
  view->add_option("--view", view_opts.view, "start from this named view of the scene (its `views`)");
  view->add_option("--eye", view_opts.eye, "start with the camera's eye at X,Y,Z");
  view->add_option("--target", view_opts.target, "start with the camera aimed at X,Y,Z");
  view->add_option("--drag", view_opts.viewer.drags,
                   "replay a mouse drag BUTTON:DX,DY (left orbits, right pans, shift-left moves the light)");
  view->add_flag("--reset-after-drags", view_opts.viewer.reset_after_drags,
                 "press the reset key (C) after the drags");
  view->add_option("--screenshot", view_opts.viewer.screenshot, "write the window to this PNG and exit");
  view->add_option("--step", view_opts.viewer.step,
                   "start in step-through: the CPU image after only the first K pixel writes")
      ->check(CLI::NonNegativeNumber);
  view->add_flag("--shortcuts", view_opts.viewer.show_shortcuts,
                 "start with the shortcut list shown (key ?)");
  view->add_flag("--hide-panel", view_opts.viewer.hide_panel, "start with the panel hidden (key H)");
  view->add_option("--sequence", view_opts.viewer.sequence,
                   "with --screenshot: also write the last N frames as <stem>-0001.png ... (slides)");
  view->add_option("--frames", view_opts.viewer.frames, "frames drawn before --screenshot")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  view->add_option("--benchmark-frames", view_opts.viewer.benchmark_frames,
                   "render the shown versions every frame for N frames; print median frame and render times")
      ->check(CLI::Range(1, 100000));

  std::string handout_dir;
  CLI::App* handout = app.add_subcommand(
      "handout",
      "write the student tree: no solutions/, no references, no hidden check's expectation, no test suites; "
      "the visible checks' expectations in data/expected/");
  handout->add_option("--out,-o", handout_dir, "directory to create")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    out << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp& e) {
    out << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion& e) {
    out << app.version() << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    err << "gfxlab: " << e.what() << "\n"
        << "run 'gfxlab --help' for usage\n";
    return 2;
  }

  try {
    if (list->parsed()) return run_list(out);
    if (render->parsed()) return run_render(render_opts, out, err);
    if (compare->parsed()) return run_compare(compare_opts, out, err);
    if (sweep->parsed()) return run_sweep_command(sweep_opts, out, err);
    if (view->parsed()) {
      view_opts.viewer.ui_scale_given = view->count("--ui-scale") > 0;
      return run_view(view_opts, out, err);
    }
    if (handout->parsed()) {
      const auto files = write_handout(handout_dir, current_executable().parent_path());
      out << "wrote the student tree to " << handout_dir << " (" << files.size() << " files)\n";
      return 0;
    }
  } catch (const UsageError& e) {
    err << "gfxlab: " << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {
    err << "gfxlab: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    err << "gfxlab: " << e.what() << "\n";
    return 1;
  }
  return 2;
}

}  // namespace gfxlab
