#include "scene/obj.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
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

// The words of one OBJ statement (comments are already cut off), into `words` (cleared first: one
// vector serves every line of a big file).
void words_of(std::string_view line, std::vector<std::string_view>& words) {
  words.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i >= line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    words.push_back(line.substr(start, i - start));
  }
}

// Calls visit(line_number, words) for every non-empty statement of the file.
template <class Visit>
void for_each_statement(std::string_view text, Visit visit) {
  int line_number = 0;
  std::size_t start = 0;
  std::vector<std::string_view> words;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    ++line_number;
    words_of(text.substr(start, end - start), words);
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

// An OBJ's mtllib and usemtl statements: (line, the name as written; a name may hold spaces).
struct MaterialStatements {
  std::vector<std::pair<int, std::string>> mtllibs;  ///< (line, .mtl file name)
  std::vector<std::pair<int, std::string>> usemtls;  ///< (line, material name)
};

// The words after the first, joined by single spaces.
std::string rest_of(const std::vector<std::string_view>& words) {
  std::string rest;
  for (std::size_t i = 1; i < words.size(); ++i) rest.append(i > 1 ? " " : "").append(words[i]);
  return rest;
}

// Checks what tinyobjloader would accept silently; returns the number of faces. Collects the material
// statements into `materials` when given.
long long check_obj_text(std::string_view text, const std::string& file, MaterialStatements* materials) {
  AttributeCounts in_file;
  for_each_statement(text, [&](int line, const std::vector<std::string_view>& words) {
    const Where where{file, line};
    if (materials && words.size() >= 2 && words[0] == "mtllib")
      materials->mtllibs.emplace_back(line, rest_of(words));
    if (materials && words.size() >= 2 && words[0] == "usemtl")
      materials->usemtls.emplace_back(line, rest_of(words));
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
std::string without_comments(std::string text) {
  std::size_t out = text.find('#');
  if (out == std::string::npos) return text;
  for (std::size_t in = out; in < text.size();) {
    if (text[in] == '#') {
      in = std::min(text.find('\n', in), text.size());  // drop the comment, keep its newline
      continue;
    }
    const std::size_t next = std::min(text.find('#', in), text.size());
    std::copy(text.begin() + static_cast<std::ptrdiff_t>(in),
              text.begin() + static_cast<std::ptrdiff_t>(next),
              text.begin() + static_cast<std::ptrdiff_t>(out));  // moves left: a forward copy is safe
    out += next - in;
    in = next;
  }
  text.resize(out);
  return text;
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

struct CornerHash {
  std::size_t operator()(const std::array<int, 3>& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (int i : k) h = (h ^ static_cast<std::uint32_t>(i)) * 1099511628211ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

// One vertex per distinct (position, uv, normal) triple that a face corner names.
/// deindex's material filter: every face, whatever its material.
constexpr int kEveryMaterial = -2;

Mesh deindex(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes,
             const std::string& file, int material = kEveryMaterial) {
  const std::size_t position_count = attrib.vertices.size() / 3;
  const std::size_t uv_count = attrib.texcoords.size() / 2;
  const std::size_t normal_count = attrib.normals.size() / 3;

  Mesh mesh;
  std::size_t corners = 0;
  for (const tinyobj::shape_t& shape : shapes) corners += shape.mesh.indices.size();
  mesh.indices.reserve(corners);
  // One vertex per distinct corner: by its position alone when the file has no uvs and normals (a
  // table), else by the triple (a hash map).
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> vertex_of_position;
  std::unordered_map<std::array<int, 3>, std::uint32_t, CornerHash> vertex_of_corner;
  bool first = true, with_uvs = false, with_normals = false;
  for (const tinyobj::shape_t& shape : shapes) {
    for (std::size_t c = 0; c < shape.mesh.indices.size(); ++c) {
      const tinyobj::index_t& corner = shape.mesh.indices[c];
      if (material != kEveryMaterial && shape.mesh.material_ids[c / 3] != material) continue;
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
      const auto next = static_cast<std::uint32_t>(mesh.positions.size());
      std::uint32_t vertex = next;
      if (!with_uvs && !with_normals) {
        if (vertex_of_position.empty()) vertex_of_position.assign(position_count, kNone);
        std::uint32_t& slot = vertex_of_position[static_cast<std::size_t>(key[0])];
        if (slot == kNone) slot = next;
        vertex = slot;
      } else {
        vertex = vertex_of_corner.try_emplace(key, next).first->second;
      }
      if (vertex == next) {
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
      mesh.indices.push_back(vertex);
    }
  }
  return mesh;
}

/// An OBJ as tinyobjloader parsed it (after gfxlab's own checks), with its mtllib and usemtl lines.
struct ParsedObj {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  MaterialStatements statements;
  std::vector<std::string> notes;  ///< signs of a file cut short (cut_short_notes)
};

// The count a comment states for `noun` ("# 34834 vertices", "# Vertices: 34834"), or -1.
long long stated_count(const std::string& comment, const std::string& noun) {
  std::string lower = comment;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const std::size_t at = lower.find(noun);
  if (at == std::string::npos) return -1;
  std::size_t end = at;  // "N noun": the number before
  while (end > 0 && lower[end - 1] == ' ') --end;
  std::size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(lower[begin - 1]))) --begin;
  if (begin < end) return std::stoll(lower.substr(begin, end - begin));
  std::size_t after = at + noun.size();  // "noun: N": the number after
  while (after < lower.size() && (lower[after] == ':' || lower[after] == ' ' || lower[after] == '=')) ++after;
  std::size_t last = after;
  while (last < lower.size() && std::isdigit(static_cast<unsigned char>(lower[last]))) ++last;
  return last > after ? std::stoll(lower.substr(after, last - after)) : -1;
}

// Signs that an OBJ was cut short, which a cut at a line end leaves no other trace of: its last
// statement without a line end, or fewer vertices or faces than a comment of the exporter says.
std::vector<std::string> cut_short_notes(const std::string& text, const std::string& file) {
  std::vector<std::string> notes;
  long long vertices = 0, faces = 0, stated_vertices = -1, stated_faces = -1;
  int line_number = 0;
  std::size_t start = 0;
  std::string last;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string line = text.substr(start, end - start);
    ++line_number;
    if (line.rfind("v ", 0) == 0) ++vertices;
    if (line.rfind("f ", 0) == 0) ++faces;
    if (line.rfind("#", 0) == 0) {
      for (const char* noun : {"vertices"})
        if (stated_vertices < 0) stated_vertices = stated_count(line, noun);
      for (const char* noun : {"faces", "triangles", "polygons"})
        if (stated_faces < 0) stated_faces = stated_count(line, noun);
    }
    if (!line.empty()) last = line;
    start = end + 1;
  }
  if (!text.empty() && text.back() != '\n' && (last.rfind("v", 0) == 0 || last.rfind("f", 0) == 0))
    notes.push_back(file + ":" + std::to_string(line_number) +
                    ": the last line has no line end: the file may be cut short");
  if (stated_vertices > vertices)
    notes.push_back(file + ": a comment says " + std::to_string(stated_vertices) +
                    " vertices, the file has " + std::to_string(vertices) + ": cut short?");
  if (stated_faces > faces)
    notes.push_back(file + ": a comment says " + std::to_string(stated_faces) + " faces, the file has " +
                    std::to_string(faces) + ": cut short?");
  return notes;
}

ParsedObj parse_obj(const fs::path& path, bool with_materials) {
  const std::string file = path.string();
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(file + ": OBJ file not found");
  if (!fs::is_regular_file(path, ec)) throw InputError(file + ": not a regular file");
  const std::string raw = read_text_file(path);
  std::string text = without_comments(raw);
  ParsedObj out;
  out.notes = cut_short_notes(raw, file);
  if (check_obj_text(text, file, with_materials ? &out.statements : nullptr) == 0)
    throw InputError(file + ": no faces (an OBJ mesh needs f lines)");

  const fs::path folder = path.parent_path();
  if (with_materials) {
    for (const auto& [line, name] : out.statements.mtllibs)
      if (!fs::is_regular_file(folder / name, ec))
        throw InputError(file + ":" + std::to_string(line) + ": mtllib " + name +
                         ": no such file (looked for " + (folder / name).string() + ")");
  }
  std::string warnings, errors;
  std::istringstream stream(std::move(text));  // (C++20: the text is moved in, not copied)
  tinyobj::MaterialFileReader reader(folder.empty() ? std::string("./") : folder.string() + "/");
  const bool ok = tinyobj::LoadObj(&out.attrib, &out.shapes, &out.materials, &warnings, &errors, &stream,
                                   with_materials ? &reader : nullptr, /*triangulate=*/true,
                                   /*default_vcols_fallback=*/false);
  if (!ok || !errors.empty()) {
    throw InputError(file + ": tinyobjloader: " + (errors.empty() ? "cannot parse" : trimmed(errors)));
  }
  check_warnings(warnings, file);
  return out;
}

/// Marks the parts whose material an .mtl file gives Ks or Ns (tinyobjloader fills in defaults
/// without saying).
void mark_given(const fs::path& mtl, std::vector<MeshFilePart>& parts) {
  std::string current;
  for_each_statement(read_text_file(mtl), [&](int, const std::vector<std::string_view>& words) {
    if (words[0] == "newmtl") current = rest_of(words);
    for (MeshFilePart& part : parts) {
      if (!part.material || part.material->name != current) continue;
      if (words[0] == "Ks") part.material->has_ks = true;
      if (words[0] == "Ns") part.material->has_ns = true;
    }
  });
}

/// The used material `id` as gfxlab reads it, its texture looked for beside each mtllib file.
MeshFileMaterial file_material(const ParsedObj& obj, int id, const fs::path& path, int used_line) {
  const tinyobj::material_t& m = obj.materials[static_cast<std::size_t>(id)];
  MeshFileMaterial out;
  out.name = m.name;
  out.kd = {m.diffuse[0], m.diffuse[1], m.diffuse[2]};
  out.ks = {m.specular[0], m.specular[1], m.specular[2]};
  out.ns = m.shininess;
  out.used_at = path.string() + ":" + std::to_string(used_line);
  if (!m.diffuse_texname.empty()) {
    // Files exported on Windows write `map_Kd .\textures\skin.jpg`: the separators as '/'.
    std::string texture = m.diffuse_texname;
    std::replace(texture.begin(), texture.end(), '\\', '/');
    std::vector<std::string> looked;
    for (const auto& [line, mtl] : obj.statements.mtllibs) {
      const fs::path candidate = (path.parent_path() / mtl).parent_path() / texture;
      looked.push_back(candidate.string());
      std::error_code ec;
      if (out.map_kd.empty() && fs::is_regular_file(candidate, ec)) out.map_kd = candidate;
    }
    if (out.map_kd.empty()) {
      std::string where;
      for (const std::string& l : looked) where += (where.empty() ? "" : ", ") + l;
      throw InputError(out.used_at + ": usemtl " + m.name + ": its map_Kd " + m.diffuse_texname +
                       " is not found (looked for " + where + ")");
    }
  }
  return out;
}

}  // namespace

Mesh load_obj(const std::filesystem::path& path) {
  const ParsedObj obj = parse_obj(path, false);
  const std::string file = path.string();
  Mesh mesh = deindex(obj.attrib, obj.shapes, file);
  if (mesh.indices.empty()) throw InputError(file + ": no faces left after triangulation (all degenerate)");
  validate_mesh(mesh, file);
  return mesh;
}

std::vector<MeshFilePart> load_obj_parts(const std::filesystem::path& path) {
  const ParsedObj obj = parse_obj(path, true);
  const std::string file = path.string();
  std::map<std::string, int> id_of;
  for (std::size_t i = 0; i < obj.materials.size(); ++i)
    id_of.emplace(obj.materials[i].name, static_cast<int>(i));
  std::map<int, int> first_use;  // material id -> its first usemtl line
  for (const auto& [line, name] : obj.statements.usemtls) {
    const auto it = id_of.find(name);
    if (it == id_of.end()) {
      std::string known;
      for (const auto& [n, id] : id_of) known += (known.empty() ? "" : ", ") + n;
      throw InputError(file + ":" + std::to_string(line) + ": usemtl " + name + ": no mtllib defines it" +
                       (known.empty() ? std::string(" (none is loaded)") : " (defined: " + known + ")"));
    }
    first_use.emplace(it->second, line);
  }

  std::vector<int> order;  // material ids in the order of first use (-1: faces before any usemtl)
  for (const tinyobj::shape_t& shape : obj.shapes)
    for (int id : shape.mesh.material_ids)
      if (std::find(order.begin(), order.end(), id) == order.end()) order.push_back(id);
  std::vector<MeshFilePart> parts;
  for (int id : order) {
    MeshFilePart part;
    part.mesh = deindex(obj.attrib, obj.shapes, file, id);
    if (part.mesh.indices.empty()) continue;
    validate_mesh(part.mesh, file);
    if (id >= 0) part.material = file_material(obj, id, path, first_use.count(id) ? first_use.at(id) : 0);
    parts.push_back(std::move(part));
  }
  if (parts.empty()) throw InputError(file + ": no faces left after triangulation (all degenerate)");
  for (const auto& [line, mtl] : obj.statements.mtllibs) mark_given(path.parent_path() / mtl, parts);
  parts.front().notes = obj.notes;
  return parts;
}

}  // namespace gfxlab
