// The headless context: OSMesa (Mesa llvmpipe) with a core profile, rendering into FBOs.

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
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context_ == nullptr)
      throw std::runtime_error("OSMesa: cannot create a GL " + std::to_string(kRequiredMajor) + "." +
                               std::to_string(kRequiredMinor) +
                               " core-profile context (is Mesa's libOSMesa 22 or newer installed?)");
    try {
      make_current();
    } catch (...) {
      OSMesaDestroyContext(context_);
      throw;
    }
  }

  ~OsMesaContext() override {
    if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context_);
  }

  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void make_current() override {
    if (!OSMesaMakeCurrent(context_, g_default_buffer.data(), GL_UNSIGNED_BYTE, kBufferSize, kBufferSize))
      throw std::runtime_error("OSMesa: cannot make the context current");
    // glad's (non-MX) function pointers are global; reloading them keeps them right for this context.
    const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress));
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
