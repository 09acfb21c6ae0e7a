#pragma once
// Pixel sets as ASCII art, for expectations that show the pixels and failures that print the
// actual raster beside the expected one ('#' drawn, '.' not; top row first, like the screen).

#include <sstream>
#include <string>
#include <vector>

#include "image/image.h"

namespace gfxlab::testing {

/// The drawn pixels of `image` (any pixel whose 8-bit value differs from `background`).
inline std::vector<std::string> drawn_rows(const Image& image, Color background = Color(0, 0, 0, 1)) {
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

/// Splits an ASCII-art block (rows separated by newlines; blank lines and indentation ignored).
inline std::vector<std::string> art(const std::string& block) {
  std::vector<std::string> rows;
  std::istringstream in(block);
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    rows.push_back(line.substr(first, line.find_last_not_of(" \t") - first + 1));
  }
  return rows;
}

/// Expected and actual side by side, marking rows that differ.
inline std::string side_by_side(const std::vector<std::string>& expected,
                                const std::vector<std::string>& actual) {
  std::ostringstream out;
  out << "expected"
      << std::string(expected.empty()         ? 0
                     : expected[0].size() > 8 ? expected[0].size() - 8
                                              : 0,
                     ' ')
      << "   actual\n";
  const std::size_t n = std::max(expected.size(), actual.size());
  for (std::size_t i = 0; i < n; ++i) {
    const std::string e = i < expected.size() ? expected[i] : "";
    const std::string a = i < actual.size() ? actual[i] : "";
    out << e << "   " << a << (e != a ? "   <-" : "") << "\n";
  }
  return out.str();
}

}  // namespace gfxlab::testing
