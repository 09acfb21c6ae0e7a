// Compiled twice, like every *_checks.cpp (module_api/check.h): the runner's builders set produce(),
// the grader's set judge().
#include "module_api/check_kinds.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "core/paths.h"
#include "core/timing.h"
#include "image/compare.h"
#include "module_api/module.h"
#if defined(GFXLAB_CHECK_RUNNER)
#include "module_api/render.h"
#endif

namespace gfxlab {

namespace {

#if !defined(GFXLAB_CHECK_RUNNER)

/// The checks every artifact image must pass before it is compared: finite, and no stray writes.
std::string sanity_problem(const Artifact& a) {
  for (const auto& [name, image] : a.images)
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x)
        for (int k = 0; k < 4; ++k)
          if (!std::isfinite(image.at(x, y)[k]))
            return "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") of the " + name +
                   " image is " + (std::isnan(image.at(x, y)[k]) ? "NaN" : "infinite");
  if (const auto it = a.values.find("out_of_bounds_writes"); it != a.values.end() && it->second > 0) {
    std::ostringstream s;
    s << static_cast<long long>(it->second) << " write(s) outside the framebuffer, the first at pixel ("
      << static_cast<long long>(a.values.at("first_out_of_bounds_x")) << ", "
      << static_cast<long long>(a.values.at("first_out_of_bounds_y")) << ")";
    return s.str();
  }
  return "";
}

#endif

#if defined(GFXLAB_CHECK_RUNNER)
void record_framebuffer(const Framebuffer& fb, Artifact& a) {
  a.values["out_of_bounds_writes"] = static_cast<double>(fb.out_of_bounds_writes());
  const auto first = fb.first_out_of_bounds().value_or(std::pair{0, 0});
  a.values["first_out_of_bounds_x"] = first.first;
  a.values["first_out_of_bounds_y"] = first.second;
}
#endif

#if !defined(GFXLAB_CHECK_RUNNER)
const Image& artifact_image(const Artifact& a, const std::string& name) {
  const auto it = a.images.find(name);
  if (it == a.images.end()) throw InputError("the check's result has no '" + name + "' image");
  return it->second;
}

bool within(double value, double expected, const ValueTolerance& t) {
  return value != kNotFiniteValue &&
         std::abs(value - expected) <= t.absolute + t.relative * std::abs(expected);
}

std::string tolerance_text(const ValueTolerance& t) {
  if (t.absolute == 0 && t.relative == 0) return "";
  std::ostringstream s;
  s << " (tolerance " << t.absolute;
  if (t.relative != 0) s << " + " << t.relative << " |expected|";
  s << ")";
  return s.str();
}

/// What a judge keeps of its check.
struct JudgedCheck {
  Expectation expectation;
  double points = 0;
  std::string backend;
  std::string golden;  ///< Image: the golden's name
};

/// Raster: exactly the art's pixels drawn, none outside the framebuffer.
Verdict judge_raster(const JudgedCheck& check, const Artifact& a) {
  const std::vector<std::string>& expected = check.expectation.art;
  const int width = static_cast<int>(expected.at(0).size()), height = static_cast<int>(expected.size());
  Verdict v;
  v.error_unit = "fraction of pixels wrong";
  const Image& actual = artifact_image(a, "actual");
  if (actual.width() != width || actual.height() != height) throw InputError("the result has the wrong size");
  const std::vector<std::string> got = raster_rows(actual, Color(0, 0, 0, 1));
  std::size_t wrong = 0;
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) wrong += got[r][c] != expected[r][c] ? 1 : 0;
  v.error = static_cast<double>(wrong) / (width * height);
  v.images.push_back({"actual", actual});
  if (const std::string problem = sanity_problem(a); !problem.empty()) {
    v.output = "failed: " + problem;
    v.error = 1;
  } else if (wrong == 0) {
    v.score = check.points;
    v.output = "passed: every pixel as expected\n" + side_by_side(expected, got);
  } else {
    v.output = "failed: " + std::to_string(wrong) + " pixel(s) differ ('#' drawn, '.' not; top row first)\n" +
               side_by_side(expected, got);
  }
  return v;
}

/// Image: the golden within the tolerance, every pixel finite, none written outside the framebuffer.
Verdict judge_image(const JudgedCheck& check, const Artifact& a, const JudgeContext& context) {
  const Expectation& e = check.expectation;
  Verdict v;
  v.error_unit = "fraction of pixels over tolerance";
  const Image& actual = artifact_image(a, "actual");
  const Image& expected = context.golden(check.golden);
  v.images = {{"expected (golden)", expected}, {"actual", actual}};
  if (actual.width() != expected.width() || actual.height() != expected.height()) {
    v.error = 1;
    v.output = "failed: the image is " + std::to_string(actual.width()) + "x" +
               std::to_string(actual.height()) + ", the golden " + std::to_string(expected.width()) + "x" +
               std::to_string(expected.height());
    return v;
  }
  if (const std::string problem = sanity_problem(a); !problem.empty()) {
    v.error = 1;
    v.output = "failed: " + problem;
    return v;
  }
  const ImageTolerance& tolerance = e.image_tolerance;
  const ImageDiff diff = compare_images(actual, expected, tolerance.max_channel);
  const double fraction = static_cast<double>(diff.differing_pixels) / (actual.width() * actual.height());
  v.error = fraction;
  v.images.push_back({"difference", difference_heat_map(actual, expected)});
  std::ostringstream s;
  s << e.scene << " (" << check.backend << (e.settings.empty() ? "" : ", ");
  for (std::size_t i = 0; i < e.settings.size(); ++i) s << (i ? ", " : "") << e.settings[i];
  s << "): " << diff.differing_pixels << " pixel(s) differ from the golden by more than "
    << tolerance.max_channel << " step(s) (" << fraction * 100 << "%, allowed "
    << tolerance.max_fraction_over * 100 << "%); max abs " << diff.max_abs_any() << ", mean abs "
    << diff.mean_abs_rgb();
  const bool ok = fraction <= tolerance.max_fraction_over;
  v.score = ok ? check.points : 0;
  v.output = (ok ? "passed: " : "failed: ") + s.str();
  return v;
}

/// Values: every expected name there and within the tolerance.
Verdict judge_values(const JudgedCheck& check, const Artifact& a) {
  const NamedValues& expected = check.expectation.values;
  const ValueTolerance& tolerance = check.expectation.value_tolerance;
  Verdict v;
  v.error_unit = "wrong values";
  std::ostringstream wrong;
  wrong.precision(9);
  std::size_t count = 0;
  for (const auto& [name, value] : expected) {
    const auto it = a.values.find(name);
    if (it != a.values.end() && within(it->second, value, tolerance)) continue;
    if (++count <= 12) {
      wrong << "  " << name << " = ";
      if (it == a.values.end())
        wrong << "(missing)";
      else if (it->second == kNotFiniteValue)
        wrong << "NaN or infinite";
      else
        wrong << it->second;
      wrong << ", expected " << value << "\n";
    }
  }
  v.error = static_cast<double>(count);
  const std::string limit = tolerance_text(tolerance);
  if (count == 0) {
    v.score = check.points;
    v.output = "passed: all " + std::to_string(expected.size()) + " values as expected" + limit;
  } else {
    v.output = "failed: " + std::to_string(count) + " of " + std::to_string(expected.size()) +
               " values differ" + limit + "\n" + wrong.str();
  }
  return v;
}

#endif

}  // namespace

CheckHeader check_header(const std::string& task, double points, const std::string& what,
                         Visibility visibility) {
  return {task + " " + what, task, task.substr(0, task.find('.')), points, visibility};
}

double travelling_value(double value) {
  return std::isfinite(value) ? value : kNotFiniteValue;
}

Check check_with_header(const CheckHeader& header, const std::string& backend) {
  Check check;
  check.name = header.name;
  check.task = header.task;
  check.module = header.module;
  check.points = header.points;
  check.visibility = header.visibility;
  check.backend = backend;
  return check;
}

#if !defined(GFXLAB_CHECK_RUNNER)
std::function<Verdict(const Artifact&, const JudgeContext&)> judge_of(const Check& check) {
  const JudgedCheck judged{check.expectation, check.points, check.backend,
                           check.goldens.empty() ? std::string() : check.goldens[0]};
  if (check.expectation.kind == Expectation::Kind::Image && judged.golden.empty())
    throw InputError(check.name + ": an image check names no golden");
  switch (check.expectation.kind) {
    case Expectation::Kind::Raster:
      return [judged](const Artifact& a, const JudgeContext&) { return judge_raster(judged, a); };
    case Expectation::Kind::Image:
      return [judged](const Artifact& a, const JudgeContext& context) {
        return judge_image(judged, a, context);
      };
    case Expectation::Kind::Values:
      return [judged](const Artifact& a, const JudgeContext&) { return judge_values(judged, a); };
    case Expectation::Kind::None:
      break;
  }
  return [](const Artifact&, const JudgeContext&) -> Verdict {
    throw InputError("the check has no expectation to judge against");
  };
}
#endif

std::vector<std::string> art_rows(const std::string& block) {
  std::vector<std::string> rows;
  std::istringstream in(block);
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first != std::string::npos)
      rows.push_back(line.substr(first, line.find_last_not_of(" \t") - first + 1));
  }
  return rows;
}

std::vector<std::string> raster_rows(const Image& image, const Color& background) {
  std::vector<std::string> rows;
  for (int y = image.height() - 1; y >= 0; --y) {
    std::string row;
    for (int x = 0; x < image.width(); ++x) {
      bool drawn = false;
      for (int k = 0; k < 4; ++k)
        drawn = drawn || quantize_channel(image.at(x, y)[k]) != quantize_channel(background[k]);
      row += drawn ? '#' : '.';
    }
    rows.push_back(row);
  }
  return rows;
}

std::string side_by_side(const std::vector<std::string>& expected, const std::vector<std::string>& actual) {
  std::ostringstream out;
  const std::size_t width = expected.empty() ? 8 : std::max<std::size_t>(8, expected[0].size());
  out << "expected" << std::string(width - 8, ' ') << "   actual\n";
  for (std::size_t i = 0; i < std::max(expected.size(), actual.size()); ++i) {
    const std::string e = i < expected.size() ? expected[i] : "";
    const std::string a = i < actual.size() ? actual[i] : "";
    out << e << std::string(width > e.size() ? width - e.size() : 0, ' ') << "   " << a
        << (e != a ? "   <-" : "") << "\n";
  }
  return out.str();
}

Check raster_check(const CheckHeader& header, const std::string& art,
                   std::function<void(Framebuffer&)> draw) {
  Check check = check_with_header(header, "cpu");
#if defined(GFXLAB_CHECK_RUNNER)
  (void)art;
  check.produce = [=](ProduceContext& context) {
    Framebuffer fb(static_cast<int>(context.input("width")), static_cast<int>(context.input("height")),
                   false);
    Stopwatch watch;
    draw(fb);
    Artifact a;
    a.values["ms"] = watch.elapsed_ms();
    record_framebuffer(fb, a);
    a.images["actual"] = fb.color;
    return a;
  };
#else
  (void)draw;
  check.expectation.kind = Expectation::Kind::Raster;
  check.expectation.art = art_rows(art);
  if (check.expectation.art.empty()) throw InputError(header.name + ": the expected art is empty");
  check.inputs = {{"width", static_cast<double>(check.expectation.art[0].size())},
                  {"height", static_cast<double>(check.expectation.art.size())}};
  check.judge = judge_of(check);
#endif
  return check;
}

Check image_check(const CheckHeader& header, const std::string& backend, const std::string& scene_path,
                  const std::vector<std::string>& settings, const ImageTolerance& tolerance,
                  const std::string& golden_name) {
  Check check = check_with_header(header, backend);
  const std::string golden = golden_name + ".png";
  check.goldens = {golden};
  check.files = {scene_path};
#if defined(GFXLAB_CHECK_RUNNER)
  (void)tolerance;
  check.produce = [=](ProduceContext& context) {
    Module& module = context.module();
    const Scene scene = load_scene(resolve_path(scene_path));
    ParameterValues params(module.info().parameters);
    for (const std::string& s : settings) params.set_assignment(s);
    RenderOutput out = backend == "gl"
                           ? render_gl(module, scene, scene.width, scene.height, params, context.gl())
                           : render_cpu(module, scene, scene.width, scene.height, params);
    Artifact a;
    a.values["ms"] = out.milliseconds;
    a.values["out_of_bounds_writes"] = static_cast<double>(out.out_of_bounds_writes);
    a.values["first_out_of_bounds_x"] = out.first_out_of_bounds.first;
    a.values["first_out_of_bounds_y"] = out.first_out_of_bounds.second;
    a.images["actual"] = std::move(out.image);
    return a;
  };
#else
  check.expectation.kind = Expectation::Kind::Image;
  check.expectation.scene = scene_path;
  check.expectation.settings = settings;
  check.expectation.image_tolerance = tolerance;
  check.judge = judge_of(check);
#endif
  return check;
}

Check named_values_check(const CheckHeader& h, std::function<NamedValues()> compute, NamedValues expected,
                         ValueTolerance tolerance) {
  std::function<NamedValues(ProduceContext&)> with_context;
  if (compute) with_context = [compute](ProduceContext&) { return compute(); };
  return named_values_check(h, "cpu", std::move(with_context), std::move(expected), tolerance);
}

Check named_values_check(const CheckHeader& h, const std::string& backend,
                         std::function<NamedValues(ProduceContext&)> compute, NamedValues expected,
                         ValueTolerance tolerance) {
  Check check = check_with_header(h, backend);
#if defined(GFXLAB_CHECK_RUNNER)
  (void)expected, (void)tolerance;
  check.produce = [compute](ProduceContext& context) {
    Artifact a;
    Stopwatch watch;
    for (const auto& [name, value] : compute(context)) a.values[name] = travelling_value(value);
    a.values["ms"] = watch.elapsed_ms();
    return a;
  };
#else
  (void)compute;
  check.expectation.kind = Expectation::Kind::Values;
  check.expectation.values = std::move(expected);
  check.expectation.value_tolerance = tolerance;
  check.judge = judge_of(check);
#endif
  return check;
}

std::vector<Check> image_checks(const ImageCheckTable& table) {
  std::vector<Check> checks;
  for (const ImageCheckRow& row : table.rows)
    checks.push_back(image_check(check_header(row.task, row.points, row.what, row.visibility), row.backend,
                                 table.scene_dir + row.scene + ".json", row.settings,
                                 row.tolerance.value_or(row.backend == "cpu" ? table.cpu : table.gl),
                                 row.golden));
  return checks;
}

std::vector<Check> raster_checks(const std::vector<RasterCheckRow>& rows) {
  std::vector<Check> checks;
  for (const RasterCheckRow& row : rows)
    checks.push_back(
        raster_check(check_header(row.task, row.points, row.what, row.visibility), row.art, row.draw));
  return checks;
}

std::vector<Check> in_task_order(std::vector<Check> checks) {
  const auto key = [](const std::string& task) {
    const std::size_t dot = task.find('.');
    return std::pair{std::stoi(task.substr(0, dot)),
                     dot == std::string::npos ? 0 : std::stoi(task.substr(dot + 1))};
  };
  std::stable_sort(checks.begin(), checks.end(),
                   [&](const Check& a, const Check& b) { return key(a.task) < key(b.task); });
  return checks;
}

void append(std::vector<Check>& to, std::vector<Check> from) {
  for (Check& check : from) to.push_back(std::move(check));
}

}  // namespace gfxlab
