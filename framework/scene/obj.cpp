#include "scene/obj.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <tiny_obj_loader.h>

#include "core/errors.h"
#include "core/paths.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;

// tinyobjloader 2.0.0rc10 is lenient where we want a clear error: a coordinate that is not a number
// ("abc", "nan") silently becomes 0, a missing one defaults to 0, "1e999" becomes inf, and a face index
// past the end (or a relative one before the start) is passed through, or the face is dropped, with at
// most a warning that names the file's last line. So before handing the text to tinyobjloader we check
// the statements it would accept silently, line by line: v / vt / vn coordinates and f corners.

// The words of one OBJ statement (comments are already cut off).
std::vector<std::string_view> words_of(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i >= line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    words.push_back(line.substr(start, i - start));
  }
  return words;
}

// Calls visit(line_number, words) for every non-empty statement of the file.
void for_each_statement(std::string_view text,
                        const std::function<void(int, const std::vector<std::string_view>&)>& visit) {
  int line_number = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    ++line_number;
    const std::vector<std::string_view> words = words_of(text.substr(start, end - start));
    if (!words.empty()) visit(line_number, words);
    start = end + 1;
  }
}

std::string quoted(std::string_view word) {
  return "'" + std::string(word) + "'";
}

// "3 vertices", "1 uvs": an element count for messages.
std::string count_of(long long count, std::string_view what) {
  return std::to_string(count) + " " + (what == "vertex" ? std::string("vertices") : std::string(what) + "s");
}

// A line of the file, spelled "file:line" in messages (built only when one is thrown).
struct Where {
  const std::string& file;
  int line;
  std::string str() const { return file + ":" + std::to_string(line); }
};

// Checks that a whole word is a finite number in float range, as strtod reads it but without hex floats.
void parse_coordinate(std::string_view word, Where where, std::string_view keyword) {
  std::string_view digits = word;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::invalid_argument || end != digits.data() + digits.size() || digits.empty()) {
    throw InputError(where.str() + ": " + quoted(word) + " is not a number (in a " + std::string(keyword) +
                     " line)");
  }
  if (error == std::errc() && !std::isfinite(value)) {
    throw InputError(where.str() + ": coordinate " + quoted(word) + " is not finite (in a " +
                     std::string(keyword) + " line)");
  }
  // Mesh positions are floats: a number beyond float's range would become inf.
  if (error == std::errc::result_out_of_range || std::abs(value) > std::numeric_limits<float>::max()) {
    throw InputError(where.str() + ": coordinate " + quoted(word) + " is out of range (in a " +
                     std::string(keyword) + " line)");
  }
}

// A v, vt or vn statement: between min_count and max_count finite numbers.
void check_coordinates(const std::vector<std::string_view>& words, std::size_t min_count,
                       std::size_t max_count, Where where) {
  const std::size_t count = words.size() - 1;
  if (count < min_count || count > max_count) {
    std::ostringstream message;
    message << where.str() << ": a " << words[0] << " line needs " << min_count;
    if (max_count != min_count) message << " to " << max_count;
    message << " numbers, this one has " << count;
    throw InputError(message.str());
  }
  for (std::size_t i = 1; i < words.size(); ++i) parse_coordinate(words[i], where, words[0]);
}

// How many positions, uvs and normals the file defines (in total, or before some line).
struct AttributeCounts {
  long long positions = 0;
  long long uvs = 0;
  long long normals = 0;
};

// Checks one index of a face corner ("-2", "7"): an integer naming an existing element. Relative (negative)
// indices count back from the elements defined so far; positive ones may name any element of the file.
void check_face_index(std::string_view text, const char* what, long long defined_so_far,
                      long long defined_in_file, std::string_view corner, Where where) {
  long long index = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), index);
  if (error != std::errc() || end != text.data() + text.size() || text.empty()) {
    throw InputError(where.str() + ": face corner " + quoted(corner) + " has a " + what +
                     " index that is not an integer");
  }
  const long long absolute = index < 0 ? defined_so_far + index + 1 : index;
  if (index == 0 || absolute < 1 || absolute > defined_in_file) {
    throw InputError(
        where.str() + ": face corner " + quoted(corner) + " names " + what + " " + std::to_string(index) +
        ", but the file has " + count_of(defined_in_file, what) +
        (index < 0 ? " (" + std::to_string(defined_so_far) + " before this line)" : std::string()) +
        (index == 0 ? " (OBJ indices start at 1)" : std::string()));
  }
}

// An f statement: three or more corners v, v/vt, v//vn or v/vt/vn naming existing elements.
void check_face(const std::vector<std::string_view>& words, const AttributeCounts& so_far,
                const AttributeCounts& in_file, Where where) {
  if (words.size() < 4) {
    throw InputError(where.str() + ": a face needs at least 3 corners, this one has " +
                     std::to_string(words.size() - 1));
  }
  for (std::size_t i = 1; i < words.size(); ++i) {
    const std::string_view corner = words[i];
    std::array<std::string_view, 3> parts{};  // v, vt, vn
    std::size_t part = 0, start = 0;
    for (std::size_t k = 0; k <= corner.size(); ++k) {
      if (k < corner.size() && corner[k] != '/') continue;
      if (part > 2) {
        throw InputError(where.str() + ": face corner " + quoted(corner) + " has more than three indices");
      }
      parts[part++] = corner.substr(start, k - start);
      start = k + 1;
    }
    check_face_index(parts[0], "vertex", so_far.positions, in_file.positions, corner, where);
    if (!parts[1].empty()) check_face_index(parts[1], "uv", so_far.uvs, in_file.uvs, corner, where);
    if (part > 2) check_face_index(parts[2], "normal", so_far.normals, in_file.normals, corner, where);
  }
}

// Checks what tinyobjloader would accept silently; returns the number of faces.
long long check_obj_text(std::string_view text, const std::string& file) {
  AttributeCounts in_file;
  for_each_statement(text, [&](int line, const std::vector<std::string_view>& words) {
    const Where where{file, line};
    if (words[0] == "v") {
      check_coordinates(words, 3, 6, where);  // x y z [w], or x y z r g b with a vertex colour
      ++in_file.positions;
    } else if (words[0] == "vt") {
      check_coordinates(words, 1, 3, where);
      ++in_file.uvs;
    } else if (words[0] == "vn") {
      check_coordinates(words, 3, 3, where);
      ++in_file.normals;
    }
  });
  AttributeCounts so_far;
  long long faces = 0;
  for_each_statement(text, [&](int line, const std::vector<std::string_view>& words) {
    if (words[0] == "v") ++so_far.positions;
    if (words[0] == "vt") ++so_far.uvs;
    if (words[0] == "vn") ++so_far.normals;
    if (words[0] != "f") return;
    check_face(words, so_far, in_file, Where{file, line});
    ++faces;
  });
  return faces;
}

// The text with every '#' comment cut off its line (lines stay where they are). tinyobjloader skips only
// whole-line comments and would read "f 1 2 3 # note" as a fourth, invalid corner.
std::string without_comments(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  bool in_comment = false;
  for (char c : text) {
    if (c == '\n') in_comment = false;
    if (c == '#') in_comment = true;
    if (!in_comment) out.push_back(c);
  }
  return out;
}

// tinyobjloader's warnings about geometry mean a broken mesh; those about materials (which gfxlab does not
// read) or empty group names do not.
void check_warnings(const std::string& warnings, const std::string& file) {
  std::istringstream lines(warnings);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.empty() || line == "." || line.find("aterial") != std::string::npos ||
        line.find("mtl") != std::string::npos || line.find("Empty group name") != std::string::npos) {
      continue;
    }
    throw InputError(file + ": tinyobjloader: " + line);
  }
}

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

// Reads one element of tinyobjloader's flat attribute arrays, checking the index.
int checked_index(int index, std::size_t count, const char* what, const std::string& file) {
  if (index < 0 || static_cast<std::size_t>(index) >= count) {
    throw InputError(file + ": a face names " + what + " " + std::to_string(index + 1) +
                     ", but the file has " + count_of(static_cast<long long>(count), what));
  }
  return index;
}

// One vertex per distinct (position, uv, normal) triple that a face corner names.
Mesh deindex(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes,
             const std::string& file) {
  const std::size_t position_count = attrib.vertices.size() / 3;
  const std::size_t uv_count = attrib.texcoords.size() / 2;
  const std::size_t normal_count = attrib.normals.size() / 3;

  Mesh mesh;
  std::map<std::array<int, 3>, std::uint32_t> vertex_of_corner;
  bool first = true, with_uvs = false, with_normals = false;
  for (const tinyobj::shape_t& shape : shapes) {
    for (const tinyobj::index_t& corner : shape.mesh.indices) {
      if (first) {
        with_uvs = corner.texcoord_index >= 0;
        with_normals = corner.normal_index >= 0;
        first = false;
      }
      if ((corner.texcoord_index >= 0) != with_uvs || (corner.normal_index >= 0) != with_normals) {
        throw InputError(file + ": some face corners name a " +
                         (with_uvs != (corner.texcoord_index >= 0) ? "uv" : "normal") +
                         " and others do not (a mesh has them for every vertex or for none)");
      }
      const std::array<int, 3> key{
          checked_index(corner.vertex_index, position_count, "vertex", file),
          with_uvs ? checked_index(corner.texcoord_index, uv_count, "uv", file) : -1,
          with_normals ? checked_index(corner.normal_index, normal_count, "normal", file) : -1};
      auto [it, is_new] =
          vertex_of_corner.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
      if (is_new) {
        if (mesh.positions.size() >= std::numeric_limits<std::uint32_t>::max()) {
          throw InputError(file + ": too many vertices for 32-bit indices");
        }
        const auto p = static_cast<std::size_t>(key[0]);
        mesh.positions.emplace_back(static_cast<float>(attrib.vertices[3 * p]),
                                    static_cast<float>(attrib.vertices[3 * p + 1]),
                                    static_cast<float>(attrib.vertices[3 * p + 2]));
        if (with_uvs) {
          const auto t = static_cast<std::size_t>(key[1]);
          mesh.uvs.emplace_back(static_cast<float>(attrib.texcoords[2 * t]),
                                static_cast<float>(attrib.texcoords[2 * t + 1]));
        }
        if (with_normals) {
          const auto n = static_cast<std::size_t>(key[2]);
          mesh.normals.emplace_back(static_cast<float>(attrib.normals[3 * n]),
                                    static_cast<float>(attrib.normals[3 * n + 1]),
                                    static_cast<float>(attrib.normals[3 * n + 2]));
        }
      }
      mesh.indices.push_back(it->second);
    }
  }
  return mesh;
}

}  // namespace

Mesh load_obj(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(file + ": OBJ file not found");
  if (!fs::is_regular_file(path, ec)) throw InputError(file + ": not a regular file");
  const std::string text = without_comments(read_text_file(path));

  if (check_obj_text(text, file) == 0) throw InputError(file + ": no faces (an OBJ mesh needs f lines)");

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warnings, errors;
  std::istringstream stream(text);
  const bool ok =
      tinyobj::LoadObj(&attrib, &shapes, &materials, &warnings, &errors, &stream,
                       /*readMatFn=*/nullptr, /*triangulate=*/true, /*default_vcols_fallback=*/false);
  if (!ok || !errors.empty()) {
    throw InputError(file + ": tinyobjloader: " + (errors.empty() ? "cannot parse" : trimmed(errors)));
  }
  check_warnings(warnings, file);

  Mesh mesh = deindex(attrib, shapes, file);
  if (mesh.indices.empty()) throw InputError(file + ": no faces left after triangulation (all degenerate)");
  validate_mesh(mesh, file);
  return mesh;
}

}  // namespace gfxlab
