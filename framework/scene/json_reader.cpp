#include "scene/json_reader.h"

#include <cmath>
#include <fstream>

#include "core/errors.h"

namespace gfxlab {

namespace {

std::string describe(const nlohmann::json& v) {
  std::string text = v.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

}  // namespace

JsonNode::JsonNode(const nlohmann::json& value, std::string file, std::string path)
    : value_(value), file_(std::move(file)), path_(std::move(path)) {}

nlohmann::json JsonNode::parse_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open file");
  try {
    return nlohmann::json::parse(in, nullptr, true, /*ignore_comments=*/true);
  } catch (const nlohmann::json::exception& e) {
    // A syntax error (parse_error, with its line and column) or a number past double's range
    // (out_of_range: "1e999"), which the parser would otherwise let escape unnamed.
    throw InputError(file.string() + ": invalid JSON: " + e.what());
  }
}

bool JsonNode::has(const char* key) const {
  return value_.is_object() && value_.contains(key);
}

void JsonNode::fail(const std::string& message) const {
  throw InputError(file_ + ": " + (path_.empty() ? std::string("(top level)") : path_) + ": " + message);
}

JsonNode JsonNode::operator[](const char* key) const {
  if (!value_.is_object()) fail("expected an object, got " + describe(value_));
  const std::string child = path_.empty() ? key : path_ + "." + key;
  auto it = value_.find(key);
  if (it == value_.end()) JsonNode(value_, file_, child).fail("missing");
  return JsonNode(*it, file_, child);
}

JsonNode JsonNode::at(std::size_t index) const {
  const std::string child = path_ + "[" + std::to_string(index) + "]";
  if (!value_.is_array()) fail("expected an array, got " + describe(value_));
  if (index >= value_.size()) JsonNode(value_, file_, child).fail("missing");
  return JsonNode(value_[index], file_, child);
}

std::size_t JsonNode::array_size() const {
  if (!value_.is_array()) fail("expected an array, got " + describe(value_));
  return value_.size();
}

double JsonNode::number() const {
  if (!value_.is_number()) fail("expected a number, got " + describe(value_));
  const double v = value_.get<double>();
  if (!std::isfinite(v)) fail("expected a finite number, got " + describe(value_));
  return v;
}

int JsonNode::integer(int lo, int hi) const {
  const double v = number();
  if (v != std::floor(v)) fail("expected an integer, got " + describe(value_));
  if (v < lo || v > hi)
    fail("expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
         describe(value_));
  return static_cast<int>(v);
}

std::string JsonNode::string() const {
  if (!value_.is_string()) fail("expected a string, got " + describe(value_));
  return value_.get<std::string>();
}

bool JsonNode::boolean() const {
  if (!value_.is_boolean()) fail("expected true or false, got " + describe(value_));
  return value_.get<bool>();
}

glm::vec2 JsonNode::vec2() const {
  if (array_size() != 2) fail("expected [x, y], got " + describe(value_));
  return {static_cast<float>(at(0).number()), static_cast<float>(at(1).number())};
}

glm::vec3 JsonNode::vec3() const {
  if (array_size() != 3) fail("expected [x, y, z], got " + describe(value_));
  return {static_cast<float>(at(0).number()), static_cast<float>(at(1).number()),
          static_cast<float>(at(2).number())};
}

glm::vec4 JsonNode::color() const {
  const std::size_t n = array_size();
  if (n != 3 && n != 4) fail("expected a colour [r, g, b] or [r, g, b, a], got " + describe(value_));
  glm::vec4 c(0, 0, 0, 1);
  for (std::size_t i = 0; i < n; ++i) c[static_cast<int>(i)] = static_cast<float>(at(i).number());
  return c;
}

void JsonNode::check_keys(std::initializer_list<const char*> allowed) const {
  check_keys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void JsonNode::check_keys(const std::vector<std::string>& allowed) const {
  if (!value_.is_object()) fail("expected an object, got " + describe(value_));
  for (const auto& [key, unused] : value_.items()) {
    bool known = false;
    for (const std::string& a : allowed) known = known || key == a;
    if (!known) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      JsonNode(unused, file_, path_.empty() ? key : path_ + "." + key)
          .fail("unknown key (expected one of: " + list + ")");
    }
  }
}

}  // namespace gfxlab
