#include "grade/artifact_io.h"

#include <cmath>
#include <cstring>

#include <nlohmann/json.hpp>

#include "core/errors.h"

namespace gfxlab {

namespace {

const std::string kArtifactMagic = "GFXLAB-ARTIFACT 1\n";
const std::string kErrorMagic = "GFXLAB-ERROR 1\n";
constexpr int kMaxSide = 2048;
constexpr std::size_t kMaxImages = 16;
constexpr std::size_t kMaxValues = 4096;
constexpr std::size_t kMaxHeaderBytes = 1 << 20;

/// An image name: letters, digits, '_' and '-'.
bool is_plain_name(const std::string& name, std::size_t max_size) {
  if (name.empty() || name.size() > max_size) return false;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return false;
  return true;
}

/// A value name: printable ASCII (the checks name values like "shade_point(N.L < 0).r").
bool is_printable_name(const std::string& name, std::size_t max_size) {
  if (name.empty() || name.size() > max_size) return false;
  for (char c : name)
    if (c < 0x20 || c > 0x7e) return false;
  return true;
}

[[noreturn]] void malformed(const std::string& what) {
  throw InputError("the check's result is malformed: " + what);
}

}  // namespace

std::string encode_artifact(const std::string& check, const Artifact& artifact) {
  nlohmann::json j;
  j["check"] = check;
  j["values"] = nlohmann::json::object();
  for (const auto& [name, value] : artifact.values) j["values"][name] = value;
  j["images"] = nlohmann::json::array();
  for (const auto& [name, image] : artifact.images)
    j["images"].push_back({{"name", name}, {"width", image.width()}, {"height", image.height()}});
  std::string out = kArtifactMagic + j.dump() + "\n";
  for (const auto& [name, image] : artifact.images)
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x)
        out.append(reinterpret_cast<const char*>(&image.at(x, y)), sizeof(Color));
  return out;
}

std::string encode_error(const std::string& message) {
  return kErrorMagic + message.substr(0, 2000);
}

ChildResult decode_result(const std::string& bytes, const std::string& check) {
  ChildResult result;
  if (bytes.empty()) throw InputError("the check sent no result");
  if (bytes.compare(0, kErrorMagic.size(), kErrorMagic) == 0) {
    result.is_error = true;
    result.error = bytes.substr(kErrorMagic.size(), 2000);
    return result;
  }
  if (bytes.compare(0, kArtifactMagic.size(), kArtifactMagic) != 0)
    malformed("it does not start as a result");
  const std::size_t line_end = bytes.find('\n', kArtifactMagic.size());
  if (line_end == std::string::npos || line_end - kArtifactMagic.size() > kMaxHeaderBytes)
    malformed("its header is missing or too long");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(bytes.begin() + static_cast<std::ptrdiff_t>(kArtifactMagic.size()),
                              bytes.begin() + static_cast<std::ptrdiff_t>(line_end));
  } catch (const nlohmann::json::exception& e) {
    malformed(e.what());
  }
  if (!j.is_object() || !j.contains("check") || !j["check"].is_string() || !j.contains("values") ||
      !j["values"].is_object() || !j.contains("images") || !j["images"].is_array())
    malformed("its header lacks check, values or images");
  if (j["check"].get<std::string>() != check)
    throw InputError("the check's result is for another check ('" +
                     j["check"].get<std::string>().substr(0, 80) + "', not '" + check + "')");
  if (j["values"].size() > kMaxValues || j["images"].size() > kMaxImages)
    malformed("too many values or images");
  Artifact& artifact = result.artifact;
  for (const auto& [name, value] : j["values"].items()) {
    if (!is_printable_name(name, 200)) malformed("a value has a bad name");
    if (!value.is_number() || !std::isfinite(value.get<double>()))
      malformed("the value '" + name + "' is not a finite number");
    artifact.values[name] = value.get<double>();
  }
  std::size_t offset = line_end + 1;
  for (const auto& entry : j["images"]) {
    if (!entry.is_object() || !entry.contains("name") || !entry["name"].is_string() ||
        !entry.contains("width") || !entry["width"].is_number_integer() || !entry.contains("height") ||
        !entry["height"].is_number_integer())
      malformed("an image entry lacks name, width or height");
    const std::string name = entry["name"];
    const long long width = entry["width"], height = entry["height"];
    if (!is_plain_name(name, 64) || artifact.images.count(name))
      malformed("an image has a bad or repeated name");
    if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
      malformed("the image '" + name + "' has a size out of range");
    const std::size_t size = static_cast<std::size_t>(width * height) * sizeof(Color);
    if (bytes.size() - offset < size) malformed("the image '" + name + "' is truncated");
    Image image(static_cast<int>(width), static_cast<int>(height));
    const char* pixels = bytes.data() + offset;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x)
        std::memcpy(&image.at(x, y),
                    pixels + (static_cast<std::size_t>(y) * image.width() + x) * sizeof(Color),
                    sizeof(Color));
    offset += size;
    artifact.images.emplace(name, std::move(image));
  }
  if (offset != bytes.size()) malformed("it has bytes after its last image");
  return result;
}

}  // namespace gfxlab
