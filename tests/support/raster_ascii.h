#pragma once
// Pixel sets as ASCII art for the tests: the grader's own helpers (module_api/check_kinds.h), so a test
// failure and a grading failure show the pixels the same way ('#' drawn, '.' not; top row first).

#include <string>
#include <vector>

#include "module_api/check_kinds.h"

namespace gfxlab::testing {

/// The drawn pixels of `image` (any pixel whose 8-bit value differs from `background`).
inline std::vector<std::string> drawn_rows(const Image& image, Color background = Color(0, 0, 0, 1)) {
  return raster_rows(image, background);
}

/// Splits an ASCII-art block (rows separated by newlines; blank lines and indentation ignored).
inline std::vector<std::string> art(const std::string& block) {
  return art_rows(block);
}

/// Expected and actual side by side, marking rows that differ.
using gfxlab::side_by_side;

}  // namespace gfxlab::testing
