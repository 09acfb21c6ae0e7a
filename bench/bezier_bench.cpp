// Module 12 — Bézier curves and patches: a model of Bézier patches tessellated to about a million
// triangles three ways, beside GLU's NURBS tessellator (Debian's libglu1-mesa-dev, the outside anchor).
// The model is the Utah teapot when one is given: Newell's data is third-party and is not committed,
// so pass its text file (scene.h's format: "32", then "3 3" and 16 lines "x y z" a patch) with
// --teapot=/path/teapot.bpt or GFXLAB_TEAPOT=/path/teapot.bpt (the flag wins). Without one it is the
// project's own vase (cases.h vase_patches, 16 bicubic patches) scaled up: every patch split in 2 x 2
// by de Casteljau at 1/2 (the same surface, four times the patches) until the uniform rate for a
// million triangles is within kMaxRate (the vase: once, 64 patches).
//   cpu_uniform/<triangles>   the reference solutions' tessellate_uniform of every patch at
//                             rate = ceil(sqrt(1e6 / (2 patches))), one thread
//   gl_uniform/<triangles>    the GL version at the same rate: evaluate_patches_gl, the reference
//                             bezier_patch.vert by transform feedback (OSMesa llvmpipe here), the whole
//                             call (upload, draw, read-back) timed; gpu_patches and uniform_grid are made
//                             once outside the timing (their time is the grid_ms counter), and the
//                             call's own GpuFrames::ms is the frames_ms counter (it spans the upload,
//                             the draw and the read-back: all of the call but the program's look-up;
//                             the GPU's part alone is not timed apart)
//   cpu_adaptive/<tolerance>  tessellate_adaptive of every patch, the tolerance (3 digits) searched
//                             once, outside the timing, for the count nearest a million triangles
//   glu_nurbs/<triangles>     GLU: gluNurbsSurface of each patch (knots 0 0 0 0 1 1 1 1, order 4 for a
//                             bicubic), GLU_NURBS_TESSELLATOR mode, GLU_DOMAIN_DISTANCE with GLU_U_STEP
//                             and GLU_V_STEP = the rate, positions and normals collected by callbacks
//                             (GLU hands back quad strips: 2 rate^2 triangles a patch, as ours)
// GLU's tessellator needs no GL context: in this mode its only GL calls are one glPushAttrib and one
// glPopAttrib a surface, into GLVND's libOpenGL, which has no context current in this process
// (gfxlab's OSMesa is loaded apart, RTLD_LOCAL, and reached through glad): they do nothing.
// After the usual output: each method's time, triangles and triangles a second, with the ratios to
// cpu_uniform from this one run; and each method's largest position and normal error against the
// long-double reference (truth.h reference_patch_frame) at its vertices' own (u, v). GLU does not
// report (u, v), so its tessellation for the errors (not the timed one) carries a texture-coordinate
// map linear in (u, v), evaluated by GLU with each vertex, in float as GLU's positions.
//
// Run: build/bench/bezier_bench [--teapot=/path/teapot.bpt] [--benchmark_min_time=0.5]
#include <benchmark/benchmark.h>

// After gl_session.h's glad, which stands in for the <GL/gl.h> that GLU's header includes.
#include "module_api/gl_session.h"

#include <GL/glu.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "contracts/bezier.h"
#include "core/timing.h"
#include "modules/12_bezier/cases.h"
#include "modules/12_bezier/gl.h"
#include "modules/12_bezier/scene.h"
#include "modules/12_bezier/truth.h"
#include "recorder.h"

namespace gfxlab::bezier {
namespace {

constexpr double kTriangles = 1e6;  ///< about how many triangles each tessellation makes
const char* const kModuleFolder = "12_bezier";

// The compatibility-profile names GLU uses, which glad's core-profile header leaves out.
constexpr GLenum kMap2Vertex3 = 0x0DB7;        // GL_MAP2_VERTEX_3
constexpr GLenum kMap2TextureCoord2 = 0x0DB4;  // GL_MAP2_TEXTURE_COORD_2
constexpr GLenum kQuads = 0x0007;              // GL_QUADS
constexpr GLenum kQuadStrip = 0x0008;          // GL_QUAD_STRIP
constexpr GLenum kPolygon = 0x0009;            // GL_POLYGON

// ---- the model ----------------------------------------------------------------------------------

/// The patches benchmarked and where they came from.
struct Model {
  std::string source;
  std::vector<Patch> patches;
};

/// The teapot file named by --teapot= or GFXLAB_TEAPOT (empty: the vase).
std::string& teapot_file() {
  static std::string path;
  return path;
}

/// The two halves of `patch` at 1/2 along u (`along_u`) or along v: each column (or row) of control
/// points split by de Casteljau in long double (reference_split).
std::array<Patch, 2> halves(const Patch& patch, bool along_u) {
  std::array<Patch, 2> out{patch, patch};
  const int lines = along_u ? patch.n : patch.m, length = along_u ? patch.m : patch.n;
  for (int line = 0; line <= lines; ++line) {
    ControlPolygon polygon;
    for (int k = 0; k <= length; ++k) polygon.push_back(along_u ? patch.at(k, line) : patch.at(line, k));
    const Split split = reference_split(polygon, 0.5);
    for (int k = 0; k <= length; ++k) {
      const int i = along_u ? k : line, j = along_u ? line : k;
      const auto index = static_cast<std::size_t>(i * (patch.n + 1) + j);
      out[0].control[index] = split.left[static_cast<std::size_t>(k)];
      out[1].control[index] = split.right[static_cast<std::size_t>(k)];
    }
  }
  return out;
}

/// Every patch as four: its halves along u, each halved along v. The same surface.
std::vector<Patch> split_in_four(const std::vector<Patch>& patches) {
  std::vector<Patch> out;
  for (const Patch& patch : patches)
    for (const Patch& half : halves(patch, true))
      for (const Patch& quarter : halves(half, false)) out.push_back(quarter);
  return out;
}

/// The uniform rate that gives `patches` patches about kTriangles triangles (2 rate^2 a patch).
int uniform_rate(std::size_t patches) {
  return static_cast<int>(std::ceil(std::sqrt(kTriangles / (2.0 * static_cast<double>(patches)))));
}

/// The teapot file's patches, or the vase split until its uniform rate is within kMaxRate.
const Model& model() {
  static const Model made = [] {
    if (!teapot_file().empty()) return Model{teapot_file(), read_patch_file(teapot_file())};
    Model vase{"the vase (cases.h vase_patches)", vase_patches()};
    while (uniform_rate(vase.patches.size()) > kMaxRate) {
      vase.patches = split_in_four(vase.patches);
      vase.source += ", each patch split in 2 x 2";
    }
    return vase;
  }();
  return made;
}

/// The diagonal of the control points' bounding box: the model's size.
double model_size(const std::vector<Patch>& patches) {
  Vec3 low(1e300), high(-1e300);
  for (const Patch& patch : patches)
    for (const Vec3& p : patch.control) {
      low = glm::min(low, p);
      high = glm::max(high, p);
    }
  return glm::length(high - low);
}

// ---- the CPU tessellations ----------------------------------------------------------------------

std::vector<PatchMesh> uniform_tessellation(const std::vector<Patch>& patches, int rate) {
  std::vector<PatchMesh> meshes;
  meshes.reserve(patches.size());
  for (const Patch& patch : patches) meshes.push_back(tessellate_uniform(patch, rate));
  return meshes;
}

std::vector<PatchMesh> adaptive_tessellation(const std::vector<Patch>& patches, double tolerance) {
  std::vector<PatchMesh> meshes;
  meshes.reserve(patches.size());
  for (const Patch& patch : patches) meshes.push_back(tessellate_adaptive(patch, tolerance));
  return meshes;
}

std::size_t triangles_of(const std::vector<PatchMesh>& meshes) {
  std::size_t triangles = 0;
  for (const PatchMesh& mesh : meshes) triangles += mesh.triangles.size();
  return triangles;
}

/// `tolerance` rounded to three significant digits (the benchmark's name is the value it uses).
double three_digits(double tolerance) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", tolerance);
  return std::strtod(text, nullptr);
}

/// The inner rate tessellate_adaptive gives `patch` (12.4: the largest edge_rate of its rows and
/// columns, the four edges among them).
int inner_rate(const Patch& patch, double tolerance) {
  int rate = 1;
  for (int i = 0; i <= patch.m; ++i) {
    ControlPolygon row;
    for (int j = 0; j <= patch.n; ++j) row.push_back(patch.at(i, j));
    rate = std::max(rate, edge_rate(row, tolerance));
  }
  for (int j = 0; j <= patch.n; ++j) {
    ControlPolygon column;
    for (int i = 0; i <= patch.m; ++i) column.push_back(patch.at(i, j));
    rate = std::max(rate, edge_rate(column, tolerance));
  }
  return rate;
}

/// The triangles tessellate_adaptive makes of `patch` by 12.4's rule, from its rates alone: inner
/// rate r = 1 gives 2; else the inner grid's 2 (r - 2)^2 and each trapezoid's e + (r - 2), e its
/// edge's rate (the search below counts with this, not with tessellations).
std::size_t adaptive_triangle_count(const Patch& patch, double tolerance) {
  const int r = inner_rate(patch, tolerance);
  if (r == 1) return 2;
  ControlPolygon u0, u1, v0, v1;  // the edges u = 0, u = 1, v = 0, v = 1
  for (int j = 0; j <= patch.n; ++j) {
    u0.push_back(patch.at(0, j));
    u1.push_back(patch.at(patch.m, j));
  }
  for (int i = 0; i <= patch.m; ++i) {
    v0.push_back(patch.at(i, 0));
    v1.push_back(patch.at(i, patch.n));
  }
  int triangles = 2 * (r - 2) * (r - 2);
  for (const ControlPolygon* edge : {&u0, &u1, &v0, &v1}) triangles += edge_rate(*edge, tolerance) + r - 2;
  return static_cast<std::size_t>(triangles);
}

/// The tolerance (three digits) whose adaptive tessellation of `patches` comes nearest kTriangles:
/// bisection on its logarithm (the count falls as the tolerance grows), from the model's size down to
/// a billionth of it.
double adaptive_tolerance(const std::vector<Patch>& patches) {
  const auto count = [&](double tolerance) {
    std::size_t triangles = 0;
    for (const Patch& patch : patches) triangles += adaptive_triangle_count(patch, tolerance);
    return static_cast<double>(triangles);
  };
  double low = 1e-9 * model_size(patches), high = model_size(patches);
  for (int step = 0; step < 40; ++step) {
    const double middle = std::sqrt(low * high);
    (count(middle) >= kTriangles ? low : high) = middle;
  }
  low = three_digits(low);
  high = three_digits(high);
  return std::abs(count(low) - kTriangles) <= std::abs(count(high) - kTriangles) ? low : high;
}

// ---- GLU's NURBS tessellator --------------------------------------------------------------------

/// What GLU's tessellator handed back through its callbacks.
struct GluOutput {
  std::vector<float> positions, normals, uvs;  ///< three, three and two floats a vertex
  std::vector<std::size_t> patch_start;        ///< each patch's first vertex
  std::size_t triangles = 0;
  std::size_t other_primitives = 0;  ///< lines or points (none expected): no triangles
  GLenum primitive = 0;              ///< the primitive being received
  std::size_t primitive_vertices = 0;
};

/// The triangles of a primitive of `vertices` vertices.
std::size_t triangles_in(GLenum primitive, std::size_t vertices) {
  switch (primitive) {
    case GL_TRIANGLES:
      return vertices / 3;
    case GL_TRIANGLE_STRIP:
    case GL_TRIANGLE_FAN:
    case kPolygon:
      return vertices >= 3 ? vertices - 2 : 0;
    case kQuadStrip:
      return vertices >= 4 ? 2 * (vertices / 2 - 1) : 0;
    case kQuads:
      return 2 * (vertices / 4);
    default:
      return 0;
  }
}

GluOutput& output_of(void* data) {
  return *static_cast<GluOutput*>(data);
}
void glu_begin(GLenum primitive, void* data) {
  output_of(data).primitive = primitive;
  output_of(data).primitive_vertices = 0;
}
void glu_vertex(GLfloat* position, void* data) {
  output_of(data).positions.insert(output_of(data).positions.end(), position, position + 3);
  ++output_of(data).primitive_vertices;
}
void glu_normal(GLfloat* normal, void* data) {
  output_of(data).normals.insert(output_of(data).normals.end(), normal, normal + 3);
}
void glu_uv(GLfloat* uv, void* data) {
  output_of(data).uvs.insert(output_of(data).uvs.end(), uv, uv + 2);
}
void glu_end(void* data) {
  GluOutput& out = output_of(data);
  const std::size_t triangles = triangles_in(out.primitive, out.primitive_vertices);
  out.triangles += triangles;
  if (triangles == 0 && out.primitive_vertices > 0) ++out.other_primitives;
}

/// GLU's last error (its error callback has no data pointer).
GLenum& glu_error() {
  static GLenum error = 0;
  return error;
}
void keep_glu_error(GLenum error) {
  glu_error() = error;
}

/// A patch as gluNurbsSurface reads it: a Bézier patch is a NURBS surface of order degree + 1 whose
/// knots are degree + 1 zeros and as many ones; P_ij at (i (n + 1) + j) 3 floats (u is GLU's s).
struct GluPatch {
  std::vector<GLfloat> u_knots, v_knots, control, uv;  ///< uv: the control points (i / m, j / n)
  GLint u_order = 4, v_order = 4;
};

std::vector<GLfloat> bezier_knots(GLint order) {
  std::vector<GLfloat> knots(static_cast<std::size_t>(2 * order), 0.0f);
  std::fill(knots.begin() + order, knots.end(), 1.0f);
  return knots;
}

GluPatch glu_patch(const Patch& patch) {
  GluPatch out;
  out.u_order = patch.m + 1;
  out.v_order = patch.n + 1;
  out.u_knots = bezier_knots(out.u_order);
  out.v_knots = bezier_knots(out.v_order);
  for (int i = 0; i <= patch.m; ++i)
    for (int j = 0; j <= patch.n; ++j) {
      const Vec3& p = patch.at(i, j);
      out.control.insert(out.control.end(),
                         {static_cast<GLfloat>(p.x), static_cast<GLfloat>(p.y), static_cast<GLfloat>(p.z)});
      out.uv.insert(out.uv.end(),
                    {patch.m > 0 ? static_cast<GLfloat>(i) / static_cast<GLfloat>(patch.m) : 0.0f,
                     patch.n > 0 ? static_cast<GLfloat>(j) / static_cast<GLfloat>(patch.n) : 0.0f});
    }
  return out;
}

/// GLU's NURBS renderer in tessellator mode at a fixed rate, over the model's patches.
class GluTessellator {
 public:
  GluTessellator(const std::vector<Patch>& patches, int rate) : nurb_(gluNewNurbsRenderer()) {
    for (const Patch& patch : patches) patches_.push_back(glu_patch(patch));
    gluNurbsProperty(nurb_, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
    gluNurbsProperty(nurb_, GLU_AUTO_LOAD_MATRIX, GL_FALSE);
    gluNurbsProperty(nurb_, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(nurb_, GLU_U_STEP, static_cast<GLfloat>(rate));
    gluNurbsProperty(nurb_, GLU_V_STEP, static_cast<GLfloat>(rate));
    gluNurbsCallback(nurb_, GLU_NURBS_BEGIN_DATA, reinterpret_cast<_GLUfuncptr>(glu_begin));
    gluNurbsCallback(nurb_, GLU_NURBS_VERTEX_DATA, reinterpret_cast<_GLUfuncptr>(glu_vertex));
    gluNurbsCallback(nurb_, GLU_NURBS_NORMAL_DATA, reinterpret_cast<_GLUfuncptr>(glu_normal));
    gluNurbsCallback(nurb_, GLU_NURBS_TEXTURE_COORD_DATA, reinterpret_cast<_GLUfuncptr>(glu_uv));
    gluNurbsCallback(nurb_, GLU_NURBS_END_DATA, reinterpret_cast<_GLUfuncptr>(glu_end));
    gluNurbsCallback(nurb_, GLU_NURBS_ERROR, reinterpret_cast<_GLUfuncptr>(keep_glu_error));
  }
  ~GluTessellator() { gluDeleteNurbsRenderer(nurb_); }
  GluTessellator(const GluTessellator&) = delete;
  GluTessellator& operator=(const GluTessellator&) = delete;

  /// Every patch, one surface each; with `with_uv`, the (u, v) map too (for the errors).
  GluOutput tessellate(bool with_uv) {
    GluOutput out;
    gluNurbsCallbackData(nurb_, &out);
    for (GluPatch& p : patches_) {
      out.patch_start.push_back(out.positions.size() / 3);
      gluBeginSurface(nurb_);
      gluNurbsSurface(nurb_, static_cast<GLint>(p.u_knots.size()), p.u_knots.data(),
                      static_cast<GLint>(p.v_knots.size()), p.v_knots.data(), 3 * p.v_order, 3,
                      p.control.data(), p.u_order, p.v_order, kMap2Vertex3);
      if (with_uv)
        gluNurbsSurface(nurb_, static_cast<GLint>(p.u_knots.size()), p.u_knots.data(),
                        static_cast<GLint>(p.v_knots.size()), p.v_knots.data(), 2 * p.v_order, 2, p.uv.data(),
                        p.u_order, p.v_order, kMap2TextureCoord2);
      gluEndSurface(nurb_);
    }
    gluNurbsCallbackData(nurb_, nullptr);
    return out;
  }

 private:
  GLUnurbs* nurb_;
  std::vector<GluPatch> patches_;
};

// ---- what the benchmarks share ------------------------------------------------------------------

/// The rates, grids and tolerance, made once before the benchmarks are registered.
struct Setup {
  int rate = 1;
  std::size_t uniform_triangles = 0;
  GpuPatches gpu;
  GpuGrid grid;
  double grid_ms = 0;  ///< gpu_patches and uniform_grid
  double tolerance = 0;
  std::size_t adaptive_triangles = 0;  ///< tessellate_adaptive's
  std::size_t counted_triangles = 0;   ///< the search's count by 12.4's rule (the same, unless broken)
  int patches_at_max_rate = 0;         ///< adaptive patches whose inner rate is kMaxRate
  std::size_t glu_triangles = 0;
};

const Setup& setup() {
  static const Setup made = [] {
    const std::vector<Patch>& patches = model().patches;
    Setup s;
    s.rate = std::min(uniform_rate(patches.size()), kMaxRate);
    s.uniform_triangles =
        2 * static_cast<std::size_t>(s.rate) * static_cast<std::size_t>(s.rate) * patches.size();
    const Stopwatch watch;
    s.gpu = gpu_patches(patches);
    s.grid = uniform_grid(s.gpu, std::vector<int>(patches.size(), s.rate));
    s.grid_ms = watch.elapsed_ms();
    s.tolerance = adaptive_tolerance(patches);
    s.adaptive_triangles = triangles_of(adaptive_tessellation(patches, s.tolerance));
    for (const Patch& patch : patches) s.counted_triangles += adaptive_triangle_count(patch, s.tolerance);
    for (const Patch& patch : patches) s.patches_at_max_rate += inner_rate(patch, s.tolerance) >= kMaxRate;
    s.glu_triangles = GluTessellator(patches, s.rate).tessellate(false).triangles;
    return s;
  }();
  return made;
}

GlSession& session() {
  static GlSession gl;
  return gl;
}

/// What the GL benchmark measured besides its time: the call's own GpuFrames::ms (mean), and the
/// frames of its first call (for the errors).
struct GlMeasures {
  double frames_ms = 0;
  std::optional<GpuFrames> frames;
};
GlMeasures& gl_measures() {
  static GlMeasures measures;
  return measures;
}

std::string tolerance_text(double tolerance) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", tolerance);
  return text;
}

// ---- the benchmarks -----------------------------------------------------------------------------

void count_triangles(benchmark::State& state, std::size_t triangles) {
  state.counters["triangles"] = static_cast<double>(triangles);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(triangles));
}

void cpu_uniform_bench(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(uniform_tessellation(model().patches, setup().rate));
  count_triangles(state, setup().uniform_triangles);
}

void gl_uniform_bench(benchmark::State& state) {
  const Setup& s = setup();
  try {
    GlSession& gl = session();
    gl_measures().frames = evaluate_patches_gl(s.gpu, s.grid, gl, kModuleFolder);  // compiles the program
    double frames_ms = 0;
    for (auto _ : state) {
      const GpuFrames frames = evaluate_patches_gl(s.gpu, s.grid, gl, kModuleFolder);
      benchmark::DoNotOptimize(frames.positions.data());
      frames_ms += frames.ms;
    }
    gl_measures().frames_ms = frames_ms / static_cast<double>(state.iterations());
    state.counters["frames_ms"] = gl_measures().frames_ms;
    state.counters["grid_ms"] = s.grid_ms;
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
  }
  count_triangles(state, s.grid.indices.size() / 3);
}

void cpu_adaptive_bench(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(adaptive_tessellation(model().patches, setup().tolerance));
  count_triangles(state, setup().adaptive_triangles);
  state.counters["at_max_rate"] = setup().patches_at_max_rate;
}

void glu_nurbs_bench(benchmark::State& state) {
  GluTessellator glu(model().patches, setup().rate);
  for (auto _ : state) benchmark::DoNotOptimize(glu.tessellate(false));
  if (glu_error() != 0) state.SkipWithError(reinterpret_cast<const char*>(gluErrorString(glu_error())));
  count_triangles(state, setup().glu_triangles);
}

std::string cpu_uniform_name() {
  return "cpu_uniform/" + std::to_string(setup().uniform_triangles);
}
std::string gl_uniform_name() {
  return "gl_uniform/" + std::to_string(setup().grid.indices.size() / 3);
}
std::string cpu_adaptive_name() {
  return "cpu_adaptive/" + tolerance_text(setup().tolerance);
}
std::string glu_nurbs_name() {
  return "glu_nurbs/" + std::to_string(setup().glu_triangles);
}

void register_all() {
  benchmark::RegisterBenchmark(cpu_uniform_name().c_str(), cpu_uniform_bench)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(gl_uniform_name().c_str(), gl_uniform_bench)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(cpu_adaptive_name().c_str(), cpu_adaptive_bench)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(glu_nurbs_name().c_str(), glu_nurbs_bench)->Unit(benchmark::kMillisecond);
}

// ---- the errors against the reference -----------------------------------------------------------

/// The largest differences of a tessellation's vertices from the long-double reference at the same
/// (u, v). Unit normals are compared by |n - n_ref| (about the angle between them, in radians), apart
/// where the patch is degenerate (|du x dv| <= 1e-10 (|du|^2 + |dv|^2): the contract's fallback
/// normal), and not at all where the reference has no normal.
struct Errors {
  std::size_t vertices = 0, degenerate = 0, no_normal = 0, not_finite = 0;
  double position = 0, normal = 0, degenerate_normal = 0;

  void add(const Patch& patch, const Vec2& uv, const Vec3& position_here, const Vec3& normal_here) {
    const PatchFrame truth = reference_patch_frame(patch, uv.x, uv.y);
    ++vertices;
    const double dp = glm::length(position_here - truth.position);
    const double dn = glm::length(normal_here - truth.normal);
    if (!std::isfinite(dp) || !std::isfinite(dn)) ++not_finite;
    if (std::isfinite(dp)) position = std::max(position, dp);
    if (truth.normal == Vec3(0.0)) {
      ++no_normal;
      return;
    }
    const bool degenerate_here = glm::length(glm::cross(truth.du, truth.dv)) <=
                                 1e-10 * (glm::dot(truth.du, truth.du) + glm::dot(truth.dv, truth.dv));
    if (degenerate_here) ++degenerate;
    double& worst = degenerate_here ? degenerate_normal : normal;
    if (std::isfinite(dn)) worst = std::max(worst, dn);
  }
};

Errors cpu_errors(const std::vector<Patch>& patches, int rate) {
  Errors errors;
  const std::vector<PatchMesh> meshes = uniform_tessellation(patches, rate);
  for (std::size_t p = 0; p < patches.size(); ++p)
    for (std::size_t k = 0; k < meshes[p].uvs.size(); ++k)
      errors.add(patches[p], meshes[p].uvs[k], meshes[p].positions[k], meshes[p].normals[k]);
  return errors;
}

/// The GL frames' vertices are uniform_grid's: each patch with a slot, (i / rate, j / rate) at
/// i (rate + 1) + j (the GL version is given them in float).
Errors gl_errors(const std::vector<Patch>& patches, const GpuPatches& gpu, int rate,
                 const GpuFrames& frames) {
  Errors errors;
  std::size_t vertex = 0;
  for (std::size_t p = 0; p < patches.size(); ++p) {
    if (gpu.slot[p] < 0) continue;
    for (int i = 0; i <= rate; ++i)
      for (int j = 0; j <= rate && vertex < frames.positions.size(); ++j, ++vertex)
        errors.add(patches[p], Vec2(static_cast<double>(i) / rate, static_cast<double>(j) / rate),
                   Vec3(frames.positions[vertex]), Vec3(frames.normals[vertex]));
  }
  return errors;
}

Vec3 float3(const std::vector<float>& values, std::size_t vertex) {
  return Vec3(values[3 * vertex], values[3 * vertex + 1], values[3 * vertex + 2]);
}

/// GLU's vertices (a quad strip's, shared ones repeated) at the (u, v) its texture map gave them,
/// clamped to [0, 1]: at an edge GLU's float (u, v) can be 1 + 1e-7, where a patch with a collapsed
/// edge has already turned over (its normal the other way).
Errors glu_errors(const std::vector<Patch>& patches, int rate) {
  const GluOutput out = GluTessellator(patches, rate).tessellate(true);
  Errors errors;
  const std::size_t count = out.positions.size() / 3;
  if (out.normals.size() != 3 * count || out.uvs.size() != 2 * count) {
    std::printf("GLU handed back %zu positions, %zu normals, %zu (u, v): not compared\n", count,
                out.normals.size() / 3, out.uvs.size() / 2);
    return errors;
  }
  for (std::size_t p = 0; p < patches.size(); ++p) {
    const std::size_t end = p + 1 < patches.size() ? out.patch_start[p + 1] : count;
    for (std::size_t v = out.patch_start[p]; v < end; ++v)
      errors.add(patches[p], glm::clamp(Vec2(out.uvs[2 * v], out.uvs[2 * v + 1]), 0.0, 1.0),
                 float3(out.positions, v), float3(out.normals, v));
  }
  return errors;
}

// ---- the summary --------------------------------------------------------------------------------

void print_time(const char* method, const char* timed, double ms, std::size_t triangles, double cpu_ms) {
  std::printf("| %s | %s | %.1f | %zu | %.1f | %s |\n", method, timed, ms, triangles,
              static_cast<double>(triangles) / (ms * 1e3),
              std::isnan(cpu_ms) ? "-" : tolerance_text(ms / cpu_ms).c_str());
}

void print_times(std::map<std::string, double>& t) {
  const Setup& s = setup();
  const double cpu = t.count(cpu_uniform_name()) ? t[cpu_uniform_name()] : std::nan("");
  std::printf(
      "\n| method | timed | ms | triangles | M triangles / s | / cpu_uniform |\n"
      "| --- | --- | --- | --- | --- | --- |\n");
  if (t.count(cpu_uniform_name()))
    print_time("cpu_uniform", "tessellate_uniform, every patch", cpu, s.uniform_triangles, cpu);
  const std::size_t gl_triangles = s.grid.indices.size() / 3;
  if (t.count(gl_uniform_name()) && gl_measures().frames) {
    print_time("gl_uniform", "evaluate_patches_gl (upload, draw, read-back)", t[gl_uniform_name()],
               gl_triangles, cpu);
    print_time("gl_uniform", "its GpuFrames::ms", gl_measures().frames_ms, gl_triangles, cpu);
    print_time("gl_uniform", "the call + gpu_patches + uniform_grid", t[gl_uniform_name()] + s.grid_ms,
               gl_triangles, cpu);
  }
  if (t.count(cpu_adaptive_name()))
    print_time("cpu_adaptive", ("tessellate_adaptive at " + tolerance_text(s.tolerance)).c_str(),
               t[cpu_adaptive_name()], s.adaptive_triangles, cpu);
  if (t.count(glu_nurbs_name()))
    print_time("glu_nurbs", "gluNurbsSurface, tessellator mode", t[glu_nurbs_name()], s.glu_triangles, cpu);
}

void print_errors(const char* method, const char* compared, const Errors& e, double size) {
  std::printf("| %s | %s | %zu | %.3g | %.3g | %.3g | %zu, %.3g | %zu | %zu |\n", method, compared,
              e.vertices, e.position, e.position / size, e.normal, e.degenerate, e.degenerate_normal,
              e.no_normal, e.not_finite);
}

void print_all_errors(const std::map<std::string, double>& t) {
  const Model& m = model();
  const Setup& s = setup();
  const double size = model_size(m.patches);
  if (!t.count(cpu_uniform_name()) && !t.count(gl_uniform_name()) && !t.count(glu_nurbs_name())) return;
  std::printf(
      "\nagainst the long-double reference (reference_patch_frame) at each vertex's own (u, v); normals by "
      "|n - n_ref|;\ndegenerate: where du x dv vanishes (the contract's fallback normal); model size %.3g "
      "(the control points' bounding-box diagonal)\n"
      "| method | vertices | how many | max position error | / model size | max normal error |"
      " degenerate: count, max normal error | no reference normal | not finite |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n",
      size);
  if (t.count(cpu_uniform_name()))
    print_errors("cpu_uniform", "all, double", cpu_errors(m.patches, s.rate), size);
  if (t.count(gl_uniform_name()) && gl_measures().frames)
    print_errors("gl_uniform", "all, float (control points and (u, v) in float)",
                 gl_errors(m.patches, s.gpu, s.rate, *gl_measures().frames), size);
  if (t.count(glu_nurbs_name()))
    print_errors("glu_nurbs", "all strip vertices, float, at GLU's (u, v)", glu_errors(m.patches, s.rate),
                 size);
}

void print_summary(std::map<std::string, double>& times) {
  const Setup& s = setup();
  std::printf(
      "\nmodel: %s, %zu patches; uniform rate %d; adaptive tolerance %s (%d of %zu patches at kMaxRate %d)\n",
      model().source.c_str(), model().patches.size(), s.rate, tolerance_text(s.tolerance).c_str(),
      s.patches_at_max_rate, model().patches.size(), kMaxRate);
  if (!times.empty()) print_times(times);
  print_all_errors(times);
}

/// Takes --teapot=PATH out of the arguments (before benchmark::Initialize sees them); else
/// GFXLAB_TEAPOT.
void read_teapot_flag(int& argc, char** argv) {
  if (const char* path = std::getenv("GFXLAB_TEAPOT"); path != nullptr) teapot_file() = path;
  const std::string flag = "--teapot=";
  int kept = 1;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg.rfind(flag, 0) == 0)
      teapot_file() = arg.substr(flag.size());
    else
      argv[kept++] = argv[a];
  }
  argc = kept;
}

}  // namespace
}  // namespace gfxlab::bezier

int main(int argc, char** argv) {
  gfxlab::bezier::read_teapot_flag(argc, argv);
  try {
    gfxlab::bezier::setup();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bezier_bench: %s\n", e.what());
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  gfxlab::bezier::register_all();
  gfxlab::bench::Recorder recorder;
  benchmark::RunSpecifiedBenchmarks(&recorder);
  gfxlab::bezier::print_summary(recorder.times);
  benchmark::Shutdown();
  return 0;
}
