// Module 04's depth-precision study (see zbuffer_precision.h).
#include "modules/04_zbuffer/precision.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "module_api/render.h"
#include "modules/04_zbuffer/pipeline.h"
#include "modules/04_zbuffer/truth.h"

namespace gfxlab::zbuffer {

namespace {

constexpr double kNear = 0.1;
constexpr double kTilt = 0.25;  // depth change per unit of x

const DepthFormat kFormats[] = {DepthFormat::Unorm16, DepthFormat::Unorm24, DepthFormat::Float32,
                                DepthFormat::ReversedFloat32};

double float_spacing(double z) {
  const float f = static_cast<float>(std::fabs(z));
  return static_cast<double>(std::nextafter(f, 2.0f * f + 1.0f) - f);
}

}  // namespace

double depth_resolution(DepthFormat format, double n, double f, double d) {
  const double slope = f * n / ((f - n) * d * d);  // |dz/dd|, the same for standard and reversed Z
  double dz = 0;
  switch (format) {
    case DepthFormat::Unorm16:
      dz = 1.0 / 65535.0;
      break;
    case DepthFormat::Unorm24:
      dz = 1.0 / 16777215.0;
      break;
    case DepthFormat::Float32:
      dz = float_spacing(f * (d - n) / ((f - n) * d));
      break;
    case DepthFormat::ReversedFloat32:
      dz = float_spacing(n * (f - d) / ((f - n) * d));
      break;
  }
  return dz / slope + std::ldexp(d, -24);
}

nlohmann::json coplanar_scene_json(double n, double f, double d, double separation, int size) {
  auto quad = [&](double offset, std::vector<double> color, const char* name) {
    nlohmann::json positions = nlohmann::json::array();
    for (auto [x, y] : {std::pair{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}) {
      const double px = x * d, py = y * d;
      positions.push_back({px, py, -(d + offset + kTilt * px)});
    }
    return nlohmann::json{{"name", name},
                          {"shape", "triangles"},
                          {"positions", positions},
                          {"indices", {0, 1, 2, 0, 2, 3}},
                          {"color", color}};
  };
  return {{"description", "two parallel tilted quads, the farther drawn first"},
          {"size", {size, size}},
          {"background", {0.05, 0.05, 0.1}},
          {"camera",
           {{"eye", {0, 0, 0}},
            {"target", {0, 0, -1}},
            {"up", {0, 1, 0}},
            {"fov_y_degrees", 45},
            {"near", n},
            {"far", f}}},
          {"objects",
           {quad(separation, {1.0, 0.1, 0.1}, "back (red, drawn first)"),
            quad(0.0, {0.1, 0.8, 0.2}, "front (green)")}}};
}

std::vector<PrecisionEntry> zbuffer_precision_table(Module& module, GlSession* gl, int size,
                                                    const std::vector<double>& ratios,
                                                    const std::vector<double>& separations) {
  std::vector<PrecisionEntry> entries;
  for (double ratio : ratios) {
    const double f = kNear * ratio, d = f / 2;
    for (double relative : separations) {
      const Scene scene = parse_scene(coplanar_scene_json(kNear, f, d, relative * d, size), "coplanar");
      for (DepthFormat format : kFormats) {
        PrecisionEntry e;
        e.near_far_ratio = ratio;
        e.distance = d;
        e.relative_separation = relative;
        e.format = format;
        e.resolution = depth_resolution(format, kNear, f, d);
        e.separation_over_resolution = relative * d / e.resolution;
        ParameterValues params(module.info().parameters);
        params.set("depth_format", depth_format_name(format));
        const TrueVisibility truth = true_visibility(scene, size, size, depth_setup(params));
        const double total = static_cast<double>(size) * size;
        const RenderOutput cpu = render_cpu(module, scene, size, size, params);
        e.cpu_wrong_percent = 100.0 * static_cast<double>(wrong_pixels(truth, cpu.image)) / total;
        if (gl) {
          const RenderOutput out = render_gl(module, scene, size, size, params, *gl);
          e.gl_wrong_percent = 100.0 * static_cast<double>(wrong_pixels(truth, out.image)) / total;
        }
        entries.push_back(e);
      }
    }
  }
  return entries;
}

std::string precision_table_markdown(const std::vector<PrecisionEntry>& entries) {
  std::ostringstream out;
  out << "| f/n | δ/d |";
  for (DepthFormat f : kFormats) out << " " << depth_format_name(f) << ": δ/Δd, cpu %, gl % |";
  out << "\n| --- | --- |";
  for (std::size_t i = 0; i < 4; ++i) out << " --- |";
  out << "\n";
  char buffer[96];
  for (std::size_t i = 0; i + 3 < entries.size(); i += 4) {
    std::snprintf(buffer, sizeof buffer, "| %.0e | %.0e |", entries[i].near_far_ratio,
                  entries[i].relative_separation);
    out << buffer;
    for (std::size_t k = 0; k < 4; ++k) {
      const PrecisionEntry& e = entries[i + k];
      std::snprintf(buffer, sizeof buffer, " %.2g, %.1f, %s |", e.separation_over_resolution,
                    e.cpu_wrong_percent,
                    e.gl_wrong_percent ? (std::to_string(*e.gl_wrong_percent).substr(0, 5)).c_str() : "-");
      out << buffer;
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace gfxlab::zbuffer
