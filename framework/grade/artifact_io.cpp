#include "grade/artifact_io.h"

#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"

namespace gfxlab {

namespace {

namespace fs = std::filesystem;

constexpr char kImageMagic[8] = {'G', 'F', 'X', 'I', 'M', 'G', '1', '\n'};
constexpr int kMaxSide = 4096;
constexpr std::size_t kMaxImages = 16;

bool is_plain_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return false;
  return true;
}

void write_image(const fs::path& file, const Image& image) {
  std::ofstream out(file, std::ios::binary);
  const std::int32_t size[2] = {image.width(), image.height()};
  out.write(kImageMagic, sizeof kImageMagic);
  out.write(reinterpret_cast<const char*>(size), sizeof size);
  out.write(reinterpret_cast<const char*>(image.pixels().data()),
            static_cast<std::streamsize>(image.pixels().size() * sizeof(Color)));
  if (!out) throw InputError(file.string() + ": cannot write artifact image");
}

Image read_image(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[sizeof kImageMagic];
  std::int32_t size[2] = {0, 0};
  in.read(magic, sizeof magic);
  in.read(reinterpret_cast<char*>(size), sizeof size);
  if (!in || std::memcmp(magic, kImageMagic, sizeof magic) != 0)
    throw InputError(file.string() + ": not an artifact image");
  if (size[0] < 1 || size[1] < 1 || size[0] > kMaxSide || size[1] > kMaxSide)
    throw InputError(file.string() + ": artifact image size out of range");
  Image image(size[0], size[1]);
  std::vector<Color> pixels(static_cast<std::size_t>(size[0]) * size[1]);
  in.read(reinterpret_cast<char*>(pixels.data()),
          static_cast<std::streamsize>(pixels.size() * sizeof(Color)));
  if (!in) throw InputError(file.string() + ": artifact image is truncated");
  for (int y = 0; y < size[1]; ++y)
    for (int x = 0; x < size[0]; ++x) image.at(x, y) = pixels[static_cast<std::size_t>(y) * size[0] + x];
  return image;
}

}  // namespace

void write_artifact(const fs::path& dir, const Artifact& artifact) {
  nlohmann::json j;
  j["values"] = nlohmann::json::object();
  for (const auto& [name, value] : artifact.values) j["values"][name] = value;
  j["images"] = nlohmann::json::array();
  for (const auto& [name, image] : artifact.images) {
    if (!is_plain_name(name)) throw InputError("artifact image name '" + name + "' is not a plain name");
    write_image(dir / (name + ".f32"), image);
    j["images"].push_back(name);
  }
  std::ofstream(dir / "values.json") << j.dump();
}

Artifact read_artifact(const fs::path& dir) {
  const fs::path file = dir / "values.json";
  std::ifstream in(file);
  if (!in) throw InputError("the check wrote no result (" + file.string() + " is missing)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("the check's result is malformed: " + std::string(e.what()));
  }
  Artifact artifact;
  if (!j.is_object() || !j["values"].is_object() || !j["images"].is_array() ||
      j["images"].size() > kMaxImages)
    throw InputError("the check's result is malformed");
  for (const auto& [name, value] : j["values"].items()) {
    if (!value.is_number()) throw InputError("the check's value '" + name + "' is not a number");
    artifact.values[name] = value.get<double>();
  }
  for (const auto& name : j["images"]) {
    if (!name.is_string() || !is_plain_name(name.get<std::string>()))
      throw InputError("the check's result names a bad image");
    artifact.images[name.get<std::string>()] = read_image(dir / (name.get<std::string>() + ".f32"));
  }
  return artifact;
}

}  // namespace gfxlab
