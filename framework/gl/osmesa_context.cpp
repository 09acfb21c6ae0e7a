// The headless context: OSMesa (Mesa llvmpipe) with a core profile, rendering into FBOs.
//
// libOSMesa is loaded when the first headless context is made, not at program start: it brings
// LLVM, whose loading and static initialisers cost every process that links it about 80 ms
// (measured: an empty program starts in 6 ms, 88 ms linked with -lOSMesa). Most of gfxlab's
// processes never make a GL context: a CPU check's runner, most CLI commands, most test processes.

#include <dlfcn.h>
#include <glad/gl.h>

// glad has already claimed <GL/gl.h>, which osmesa.h includes for these two macros.
#ifndef GLAPI
#define GLAPI extern
#endif
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif
#include <GL/osmesa.h>

#include <array>
#include <stdexcept>
#include <string>

#include "gl/context.h"
#include "gl/debug.h"

namespace gfxlab {

namespace {

/// The OSMesa functions gfxlab calls, from the library loaded at first use.
struct OsMesaApi {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetCurrentContext) get_current_context = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
};

template <typename Function>
void find_function(void* library, const char* name, Function& function) {
  function = reinterpret_cast<Function>(dlsym(library, name));
  if (function == nullptr)
    throw std::runtime_error(std::string("OSMesa: ") + name + " is missing in " + GFXLAB_OSMESA_LIBRARY);
}

OsMesaApi load_osmesa() {
  void* library = dlopen(GFXLAB_OSMESA_LIBRARY, RTLD_NOW | RTLD_LOCAL);  // never closed: Mesa stays loaded
  if (library == nullptr)
    throw std::runtime_error(std::string("OSMesa: cannot load ") + GFXLAB_OSMESA_LIBRARY + " (" + dlerror() +
                             "); scripts/install-deps.sh installs it (libosmesa6)");
  OsMesaApi api;
  find_function(library, "OSMesaCreateContextAttribs", api.create_context_attribs);
  find_function(library, "OSMesaDestroyContext", api.destroy_context);
  find_function(library, "OSMesaMakeCurrent", api.make_current);
  find_function(library, "OSMesaGetCurrentContext", api.get_current_context);
  find_function(library, "OSMesaGetProcAddress", api.get_proc_address);
  return api;
}

/// OSMesa, loaded on the first call (again on the next call if loading failed).
const OsMesaApi& osmesa() {
  static const OsMesaApi api = load_osmesa();
  return api;
}

constexpr int kRequiredMajor = 3;
constexpr int kRequiredMinor = 3;

/// OSMesa needs a colour buffer to make a context current, although gfxlab only draws into FBOs.
/// Mesa keeps one window-system buffer per pixel format for all contexts and only re-points it at
/// the memory passed to OSMesaMakeCurrent, so all contexts share this one, which outlives them all.
constexpr int kBufferSize = 1;
std::array<unsigned char, 4 * kBufferSize * kBufferSize> g_default_buffer{};

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,  // we render into FBOs, which carry their own depth when a scene needs it
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_ACCUM_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              kRequiredMajor,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              kRequiredMinor,
                              0};
    context_ = osmesa().create_context_attribs(attributes, nullptr);
    if (context_ == nullptr)
      throw std::runtime_error("OSMesa: cannot create a GL " + std::to_string(kRequiredMajor) + "." +
                               std::to_string(kRequiredMinor) +
                               " core-profile context (is Mesa's libOSMesa 22 or newer installed?)");
    try {
      make_current();
    } catch (...) {
      osmesa().destroy_context(context_);
      throw;
    }
  }

  ~OsMesaContext() override {
    if (osmesa().get_current_context() == context_) osmesa().make_current(nullptr, nullptr, 0, 0, 0);
    osmesa().destroy_context(context_);
  }

  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void make_current() override {
    if (!osmesa().make_current(context_, g_default_buffer.data(), GL_UNSIGNED_BYTE, kBufferSize, kBufferSize))
      throw std::runtime_error("OSMesa: cannot make the context current");
    // glad's (non-MX) function pointers are global; reloading them keeps them right for this context.
    const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(osmesa().get_proc_address));
    if (version == 0) throw std::runtime_error("OSMesa: glad could not load the GL functions");
    const int major = GLAD_VERSION_MAJOR(version);
    const int minor = GLAD_VERSION_MINOR(version);
    if (major < kRequiredMajor || (major == kRequiredMajor && minor < kRequiredMinor))
      throw std::runtime_error("OSMesa: got GL " + std::to_string(major) + "." + std::to_string(minor) +
                               ", gfxlab needs 3.3 core");
#ifdef GFXLAB_GL_DEBUG
    install_gl_debug_output();
#endif
  }

  std::string kind() const override {
    return "OSMesa";
  }

 private:
  OSMesaContext context_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> create_headless_context() {
  return std::make_unique<OsMesaContext>();
}

}  // namespace gfxlab
