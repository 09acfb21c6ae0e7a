#include "viewer/view_settings.h"

#include <array>

namespace gfxlab::viewer {

namespace {

constexpr std::array<DisplayMode, 6> kModes = {DisplayMode::Cpu,  DisplayMode::Gl,   DisplayMode::Split,
                                               DisplayMode::Diff, DisplayMode::Wipe, DisplayMode::Buffer};

}  // namespace

std::string mode_name(DisplayMode mode) {
  switch (mode) {
    case DisplayMode::Cpu:
      return "cpu";
    case DisplayMode::Gl:
      return "gl";
    case DisplayMode::Split:
      return "split";
    case DisplayMode::Diff:
      return "diff";
    case DisplayMode::Wipe:
      return "wipe";
    case DisplayMode::Buffer:
      return "buffer";
  }
  return "split";
}

std::string mode_label(DisplayMode mode) {
  switch (mode) {
    case DisplayMode::Cpu:
      return "CPU";
    case DisplayMode::Gl:
      return "GL";
    case DisplayMode::Split:
      return "side by side";
    case DisplayMode::Diff:
      return "difference";
    case DisplayMode::Wipe:
      return "A/B wipe";
    case DisplayMode::Buffer:
      return "buffer view";
  }
  return "side by side";
}

std::optional<DisplayMode> parse_mode(const std::string& name) {
  for (DisplayMode mode : kModes)
    if (mode_name(mode) == name) return mode;
  return std::nullopt;
}

DisplayMode next_mode(DisplayMode mode) {
  for (std::size_t i = 0; i < kModes.size(); ++i)
    if (kModes[i] == mode) return kModes[(i + 1) % kModes.size()];
  return DisplayMode::Cpu;
}

bool shows_cpu(DisplayMode mode) {
  return mode != DisplayMode::Gl;
}

bool shows_gl(DisplayMode mode) {
  return mode != DisplayMode::Cpu;
}

}  // namespace gfxlab::viewer
