#pragma once
// Small glTF files the tests write themselves (no asset is bundled): a unit quad drawn by two nodes,
// as a .gltf with a base64 buffer or as a .glb.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gfxlab::testing {

namespace fs = std::filesystem;
using json = nlohmann::json;

inline std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = (std::uint32_t{bytes[i]} << 16) | (i + 1 < bytes.size() ? bytes[i + 1] << 8 : 0) |
                            (i + 2 < bytes.size() ? bytes[i + 2] : 0);
    out += kDigits[(n >> 18) & 63];
    out += kDigits[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[n & 63] : '=';
  }
  return out;
}

template <class T>
inline void append(std::vector<std::uint8_t>& bytes, const std::vector<T>& values) {
  const std::size_t at = bytes.size();
  bytes.resize(at + values.size() * sizeof(T));
  std::memcpy(bytes.data() + at, values.data(), values.size() * sizeof(T));
}

/// A unit quad in z = 0 (positions, +z normals, uvs, six unsigned short indices): 140 bytes.
inline std::vector<std::uint8_t> quad_buffer() {
  std::vector<std::uint8_t> bytes;
  append<float>(bytes, {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
  append<float>(bytes, {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});
  append<float>(bytes, {0, 0, 1, 0, 1, 1, 0, 1});
  append<std::uint16_t>(bytes, {0, 1, 2, 0, 2, 3});
  return bytes;
}

/// Node 0 moves the quad by (1, 0, 0); its child, node 1, draws it again twice the size.
inline json quad_document() {
  return json::parse(R"({
    "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"translation": [1, 0, 0], "children": [1], "mesh": 0}, {"scale": [2, 2, 2], "mesh": 0}],
    "meshes": [{"name": "quad", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                                "indices": 3, "material": 0}]}],
    "materials": [{"name": "paint", "pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.4, 0.6, 1]}}],
    "buffers": [{"byteLength": 140}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 128}, {"buffer": 0, "byteOffset": 128, "byteLength": 12}],
    "accessors": [
      {"bufferView": 0, "byteOffset": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
      {"bufferView": 0, "byteOffset": 48, "componentType": 5126, "count": 4, "type": "VEC3"},
      {"bufferView": 0, "byteOffset": 96, "componentType": 5126, "count": 4, "type": "VEC2"},
      {"bufferView": 1, "byteOffset": 0, "componentType": 5123, "count": 6, "type": "SCALAR"}]})");
}

inline fs::path write_gltf(const fs::path& path, json doc) {
  doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(quad_buffer());
  std::ofstream(path) << doc.dump();
  return path;
}

/// `doc` as a binary glTF with `bin` as its buffer: header, JSON chunk (padded with spaces), BIN
/// chunk (padded with zeros).
inline fs::path write_glb(const fs::path& path, json doc, std::vector<std::uint8_t> bin) {
  while (bin.size() % 4 != 0) bin.push_back(0);
  doc["buffers"][0]["byteLength"] = bin.size();
  std::string text = doc.dump();
  while (text.size() % 4 != 0) text += ' ';
  const auto u32 = [](std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
  };
  std::vector<std::uint8_t> file;
  u32(file, 0x46546C67);  // "glTF"
  u32(file, 2);
  u32(file, static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
  u32(file, static_cast<std::uint32_t>(text.size()));
  u32(file, 0x4E4F534A);  // "JSON"
  file.insert(file.end(), text.begin(), text.end());
  u32(file, static_cast<std::uint32_t>(bin.size()));
  u32(file, 0x004E4942);  // "BIN"
  file.insert(file.end(), bin.begin(), bin.end());
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(file.data()), static_cast<std::streamsize>(file.size()));
  return path;
}

/// The quad document as a binary glTF.
inline fs::path write_glb(const fs::path& path) {
  return write_glb(path, quad_document(), quad_buffer());
}

/// The quad document with a white base colour factor and a base colour texture whose image is
/// `image` (an encoded PNG): in the
/// buffer after the quad (a .glb's buffer view) when `data_uri` is false, else as a data URI. Its
/// buffer: quad_buffer() and the image (write it with write_glb).
inline json textured_quad_document(const std::vector<std::uint8_t>& image, bool data_uri,
                                   std::vector<std::uint8_t>& buffer) {
  json doc = quad_document();
  buffer = quad_buffer();
  doc["materials"][0]["pbrMetallicRoughness"] = {{"baseColorFactor", {1, 1, 1, 1}},
                                                 {"baseColorTexture", {{"index", 0}}}};
  doc["textures"] = json::array({{{"source", 0}}});
  if (data_uri) {
    doc["images"] = json::array({{{"uri", "data:image/png;base64," + base64(image)}}});
  } else {
    doc["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", buffer.size()}, {"byteLength", image.size()}});
    doc["images"] = json::array({{{"bufferView", 2}, {"mimeType", "image/png"}}});
    buffer.insert(buffer.end(), image.begin(), image.end());
  }
  return doc;
}

/// Builds a glTF document around one buffer: each add_* call appends the values to the buffer as a
/// buffer view of their own with one accessor, and returns the accessor's index.
class GltfBuilder {
 public:
  json doc = {{"asset", {{"version", "2.0"}}}, {"accessors", json::array()}, {"bufferViews", json::array()}};

  /// `values.size() / components` elements of FLOAT, as SCALAR, VEC2, VEC3 or VEC4.
  int add_floats(const std::vector<float>& values, int components) {
    static const char* kTypes[] = {"SCALAR", "VEC2", "VEC3", "VEC4"};
    json accessor = {{"componentType", 5126},
                     {"count", values.size() / static_cast<std::size_t>(components)},
                     {"type", kTypes[components - 1]}};
    if (components == 1 && !values.empty())  // glTF asks for min and max of animation inputs
      accessor.update({{"min", {values.front()}}, {"max", {values.back()}}});
    return add(values, accessor);
  }

  /// Skin joints (JOINTS_0): four unsigned shorts a vertex, VEC4.
  int add_joints(const std::vector<std::uint16_t>& values) {
    return add(values, {{"componentType", 5123}, {"count", values.size() / 4}, {"type", "VEC4"}});
  }

  /// Matrices (inverseBindMatrices): sixteen floats each, column-major, MAT4.
  int add_mat4s(const std::vector<float>& values) {
    return add(values, {{"componentType", 5126}, {"count", values.size() / 16}, {"type", "MAT4"}});
  }

  /// Triangle indices as unsigned int.
  int add_indices(const std::vector<std::uint32_t>& values) {
    return add(values, {{"componentType", 5125}, {"count", values.size()}, {"type", "SCALAR"}});
  }

  /// Writes the document with its buffer as a base64 data URI.
  fs::path write(const fs::path& path) {
    if (!bytes_.empty())  // glTF allows no empty buffer
      doc["buffers"] = {
          {{"byteLength", bytes_.size()}, {"uri", "data:application/octet-stream;base64," + base64(bytes_)}}};
    std::ofstream(path) << doc.dump();
    return path;
  }

 private:
  template <class T>
  int add(const std::vector<T>& values, json accessor) {
    doc["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", bytes_.size()}, {"byteLength", values.size() * sizeof(T)}});
    append(bytes_, values);
    accessor["bufferView"] = doc["bufferViews"].size() - 1;
    doc["accessors"].push_back(accessor);
    return static_cast<int>(doc["accessors"].size()) - 1;
  }

  std::vector<std::uint8_t> bytes_;
};

}  // namespace gfxlab::testing
