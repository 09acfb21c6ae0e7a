#pragma once
// Reading JSON values with errors that name the file and the JSON path of the bad value,
// e.g. `data/scenes/01_dda_lines/star.json: lines[3].from[1]: expected a number, got "abc"`.

#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

namespace gfxlab {

/// A JSON value together with its file and its path inside the document.
class JsonNode {
 public:
  JsonNode(const nlohmann::json& value, std::string file, std::string path);

  /// Parses a whole file; a syntax error names the file, line and column.
  static nlohmann::json parse_file(const std::filesystem::path& file);

  const nlohmann::json& value() const { return value_; }
  const std::string& path() const { return path_; }
  bool has(const char* key) const;

  /// The member `key` of an object (throws when this is not an object or `key` is missing).
  JsonNode operator[](const char* key) const;
  /// Element `index` of an array.
  JsonNode at(std::size_t index) const;
  /// The number of elements; throws when this is not an array.
  std::size_t array_size() const;

  /// A finite number (throws for strings, null, non-finite values).
  double number() const;
  /// An integer in [lo, hi].
  int integer(int lo, int hi) const;
  std::string string() const;
  bool boolean() const;
  /// A 2-vector of finite numbers, [x, y].
  glm::vec2 vec2() const;
  /// A 3-vector of finite numbers, [x, y, z].
  glm::vec3 vec3() const;
  /// A colour [r, g, b] (alpha 1) or [r, g, b, a]; components finite.
  glm::vec4 color() const;

  /// Throws InputError "file: path: message".
  [[noreturn]] void fail(const std::string& message) const;

  /// Rejects object members not in `allowed` (catches typos such as "colour"), naming the member.
  void check_keys(std::initializer_list<const char*> allowed) const;
  /// The same for a list made at run time (a scene's own keys and the modules' sections).
  void check_keys(const std::vector<std::string>& allowed) const;

 private:
  const nlohmann::json& value_;
  std::string file_;
  std::string path_;
};

}  // namespace gfxlab
