#include "scene/gltf.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <string>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <nlohmann/json.hpp>

#include "core/errors.h"

namespace gfxlab {

namespace {

namespace fs = std::filesystem;

/// Reads one file's elements, naming the file and the element in every error.
class GltfReader {
 public:
  GltfReader(const tinygltf::Model& model, std::string file) : model_(model), file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& element, const std::string& message) const {
    throw InputError(file_ + ": " + element + ": " + message);
  }

  /// Image `index`'s encoded bytes (one the file holds), one copy however many materials use it.
  std::shared_ptr<const std::vector<unsigned char>> embedded_image(int index) const {
    std::shared_ptr<const std::vector<unsigned char>>& bytes = images_[index];
    if (!bytes)
      bytes = std::make_shared<const std::vector<unsigned char>>(
          model_.images[static_cast<std::size_t>(index)].image);
    return bytes;
  }

  /// Accessor `index`'s elements as `components` (1 to 4) floats each (FLOAT only), for `what`.
  std::vector<float> floats(int index, int components, const std::string& what) const {
    const tinygltf::Accessor& a = accessor(index, what);
    static const int kTypes[] = {TINYGLTF_TYPE_SCALAR, TINYGLTF_TYPE_VEC2, TINYGLTF_TYPE_VEC3,
                                 TINYGLTF_TYPE_VEC4};
    static const char* kTypeNames[] = {"SCALAR", "VEC2", "VEC3", "VEC4"};
    const auto k = static_cast<std::size_t>(components - 1);
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || a.type != kTypes[k] || a.normalized)
      fail(name(index), what + " must be " + kTypeNames[k] + " of FLOAT");
    const auto [data, stride] = elements(a, index, static_cast<std::size_t>(components) * 4);
    std::vector<float> out(a.count * static_cast<std::size_t>(components));
    for (std::size_t i = 0; i < a.count; ++i)
      std::memcpy(&out[i * static_cast<std::size_t>(components)], data + i * stride,
                  static_cast<std::size_t>(components) * 4);
    for (float v : out)
      if (!std::isfinite(v)) fail(name(index), what + " has a value that is not a finite number");
    return out;
  }

  /// Accessor `index`'s VEC4 elements as floats, for `what`: JOINTS_0 (`joints`: unsigned byte or
  /// short, whole numbers) or WEIGHTS_0 (FLOAT, or normalised unsigned byte or short, read as 0..1).
  std::vector<glm::vec4> vec4s(int index, bool joints, const std::string& what) const {
    const tinygltf::Accessor& a = accessor(index, what);
    const int type = a.componentType;
    const bool small =
        type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    const bool ok =
        a.type == TINYGLTF_TYPE_VEC4 &&
        (joints ? small && !a.normalized
                : (small && a.normalized) || (type == TINYGLTF_COMPONENT_TYPE_FLOAT && !a.normalized));
    if (!ok)
      fail(name(index), what + (joints ? " must be VEC4 of unsigned byte or short"
                                       : " must be VEC4 of FLOAT, or of normalised unsigned byte or short"));
    const std::size_t size = type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                             : type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                                                                              : 4;
    const auto [data, stride] = elements(a, index, 4 * size);
    const float scale = joints || size == 4 ? 1.0f : size == 1 ? 1.0f / 255.0f : 1.0f / 65535.0f;
    std::vector<glm::vec4> out(a.count);
    for (std::size_t i = 0; i < a.count; ++i)
      for (std::size_t k = 0; k < 4; ++k) {
        const unsigned char* p = data + i * stride + k * size;
        float v = 0;
        if (size == 1) v = p[0];
        if (size == 2) v = static_cast<float>(p[0] | (p[1] << 8));
        if (size == 4) std::memcpy(&v, p, 4);
        if (!std::isfinite(v)) fail(name(index), what + " has a value that is not a finite number");
        out[i][static_cast<int>(k)] = v * scale;
      }
    return out;
  }

  /// Accessor `index`'s MAT4 FLOAT elements (column-major, as glTF), for `what`.
  std::vector<glm::mat4> mat4s(int index, const std::string& what) const {
    const tinygltf::Accessor& a = accessor(index, what);
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || a.type != TINYGLTF_TYPE_MAT4 || a.normalized)
      fail(name(index), what + " must be MAT4 of FLOAT");
    const auto [data, stride] = elements(a, index, 64);
    std::vector<glm::mat4> out(a.count);
    for (std::size_t i = 0; i < a.count; ++i) {
      std::memcpy(&out[i][0][0], data + i * stride, 64);
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
          if (!std::isfinite(out[i][c][r]))
            fail(name(index), what + " has a value that is not a finite number");
    }
    return out;
  }

  /// Accessor `index`'s indices (SCALAR, unsigned byte, short or int).
  std::vector<std::uint32_t> indices(int index) const {
    const tinygltf::Accessor& a = accessor(index, "indices");
    std::size_t size = 0;
    switch (a.componentType) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        size = 1;
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        size = 2;
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        size = 4;
        break;
      default:
        fail(name(index), "indices must be unsigned byte, short or int");
    }
    if (a.type != TINYGLTF_TYPE_SCALAR) fail(name(index), "indices must be SCALAR");
    const auto [data, stride] = elements(a, index, size);
    std::vector<std::uint32_t> out(a.count);
    for (std::size_t i = 0; i < a.count; ++i) {
      const unsigned char* p = data + i * stride;
      std::uint32_t v = 0;
      if (size == 1) v = p[0];
      if (size == 2) v = static_cast<std::uint32_t>(p[0] | (p[1] << 8));
      if (size == 4) std::memcpy(&v, p, 4);
      out[i] = v;
    }
    return out;
  }

  static std::string name(int accessor) { return "accessors[" + std::to_string(accessor) + "]"; }

 private:
  mutable std::map<int, std::shared_ptr<const std::vector<unsigned char>>> images_;

  const tinygltf::Accessor& accessor(int index, const std::string& what) const {
    if (index < 0 || static_cast<std::size_t>(index) >= model_.accessors.size())
      fail(what, "names accessor " + std::to_string(index) + ", the file has " +
                     std::to_string(model_.accessors.size()));
    const tinygltf::Accessor& a = model_.accessors[static_cast<std::size_t>(index)];
    if (a.sparse.isSparse) fail(name(index), "sparse accessors are not supported");
    return a;
  }

  /// The first element's bytes and the stride between elements, all checked to lie in the buffer.
  std::pair<const unsigned char*, std::size_t> elements(const tinygltf::Accessor& a, int index,
                                                        std::size_t element_size) const {
    if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= model_.bufferViews.size())
      fail(name(index), "names buffer view " + std::to_string(a.bufferView) + ", the file has " +
                            std::to_string(model_.bufferViews.size()));
    const tinygltf::BufferView& view = model_.bufferViews[static_cast<std::size_t>(a.bufferView)];
    const std::string view_name = "bufferViews[" + std::to_string(a.bufferView) + "]";
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model_.buffers.size())
      fail(view_name, "names buffer " + std::to_string(view.buffer) + ", the file has " +
                          std::to_string(model_.buffers.size()));
    const std::vector<unsigned char>& buffer = model_.buffers[static_cast<std::size_t>(view.buffer)].data;
    const std::size_t stride = view.byteStride > 0 ? view.byteStride : element_size;
    const std::size_t start = view.byteOffset + a.byteOffset;
    const std::size_t end = a.count == 0 ? start : start + stride * (a.count - 1) + element_size;
    if (end > view.byteOffset + view.byteLength || view.byteOffset + view.byteLength > buffer.size())
      fail(name(index), std::to_string(a.count) + " elements reach byte " + std::to_string(end) +
                            ", past the end of " + view_name + " or its buffer (" +
                            std::to_string(buffer.size()) + " bytes)");
    return {buffer.data() + start, stride};
  }

  const tinygltf::Model& model_;
  std::string file_;
};

glm::dmat4 local_matrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());  // column-major, as glTF
  glm::dmat4 m(1.0);
  if (node.translation.size() == 3)
    m = glm::translate(m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
  if (node.rotation.size() == 4)
    m *= glm::mat4_cast(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
  if (node.scale.size() == 3) m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  return m;
}

/// The primitive's material as a mesh file material (base colour factor and, with `textures`, the
/// texture file).
std::optional<MeshFileMaterial> primitive_material(const tinygltf::Model& model, int index,
                                                   const fs::path& path, const GltfReader& reader,
                                                   bool textures) {
  if (index < 0) return std::nullopt;
  const std::string element = "materials[" + std::to_string(index) + "]";
  if (static_cast<std::size_t>(index) >= model.materials.size())
    reader.fail("a primitive",
                "names " + element + ", the file has " + std::to_string(model.materials.size()));
  const tinygltf::Material& m = model.materials[static_cast<std::size_t>(index)];
  MeshFileMaterial out;
  out.name = m.name.empty() ? element : m.name;
  out.used_at = path.string() + ": " + element;
  const std::vector<double>& f = m.pbrMetallicRoughness.baseColorFactor;
  if (f.size() >= 3)
    out.kd = glm::vec3(static_cast<float>(f[0]), static_cast<float>(f[1]), static_cast<float>(f[2]));
  const int texture = m.pbrMetallicRoughness.baseColorTexture.index;
  if (textures && texture >= 0) {
    if (static_cast<std::size_t>(texture) >= model.textures.size())
      reader.fail(element, "names textures[" + std::to_string(texture) + "], the file has " +
                               std::to_string(model.textures.size()));
    const int source = model.textures[static_cast<std::size_t>(texture)].source;
    if (source < 0 || static_cast<std::size_t>(source) >= model.images.size())
      reader.fail("textures[" + std::to_string(texture) + "]", "names image " + std::to_string(source));
    const tinygltf::Image& image = model.images[static_cast<std::size_t>(source)];
    const std::string image_name = "images[" + std::to_string(source) + "]";
    if (!image.uri.empty()) {  // a file beside the glTF: read (and checked) by the module that draws it
      out.map_kd = path.parent_path() / image.uri;
    } else {  // a .glb's buffer view or a data URI: the bytes tinygltf holds, decoded when drawn
      if (image.image.empty()) reader.fail(image_name, "an embedded image with no bytes");
      out.map_kd = path.string() + "#" + image_name;
      out.map_kd_bytes = reader.embedded_image(source);
    }
  }
  return out;
}

/// One primitive as a part: its triangles taken to `world` (the identity: the mesh's own space).
MeshFilePart primitive_part(const tinygltf::Model& model, const tinygltf::Primitive& p,
                            const glm::dmat4& world, const std::string& element, const fs::path& path,
                            const GltfReader& reader, bool textures = true) {
  if (p.mode != -1 && p.mode != TINYGLTF_MODE_TRIANGLES)
    reader.fail(element, "mode " + std::to_string(p.mode) + " is not supported (triangles only, mode 4)");
  const auto attribute = [&](const char* key) {
    const auto it = p.attributes.find(key);
    return it == p.attributes.end() ? -1 : it->second;
  };
  if (attribute("POSITION") < 0) reader.fail(element, "has no POSITION");
  MeshFilePart part;
  Mesh& mesh = part.mesh;
  const std::vector<float> positions = reader.floats(attribute("POSITION"), 3, element + " POSITION");
  const std::size_t n = positions.size() / 3;
  const glm::dmat3 normal_matrix = glm::inverseTranspose(glm::dmat3(world));
  for (std::size_t i = 0; i < n; ++i)
    mesh.positions.push_back(
        glm::vec3(world * glm::dvec4(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2], 1)));
  if (attribute("NORMAL") >= 0) {
    const std::vector<float> normals = reader.floats(attribute("NORMAL"), 3, element + " NORMAL");
    if (normals.size() != positions.size()) reader.fail(element, "NORMAL and POSITION counts differ");
    for (std::size_t i = 0; i < n; ++i) {
      const glm::dvec3 normal =
          normal_matrix * glm::dvec3(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
      const double length = glm::length(normal);
      mesh.normals.push_back(length > 0 ? glm::vec3(normal / length) : glm::vec3(0, 0, 1));
    }
  }
  if (attribute("TEXCOORD_0") >= 0) {
    const std::vector<float> uvs = reader.floats(attribute("TEXCOORD_0"), 2, element + " TEXCOORD_0");
    if (uvs.size() / 2 != n) reader.fail(element, "TEXCOORD_0 and POSITION counts differ");
    // glTF's uv origin is the image's top left; gfxlab's textures (as GL's) start at the bottom row.
    for (std::size_t i = 0; i < n; ++i) mesh.uvs.emplace_back(uvs[2 * i], 1.0f - uvs[2 * i + 1]);
  }
  if ((attribute("JOINTS_0") >= 0) != (attribute("WEIGHTS_0") >= 0))
    reader.fail(element, "has JOINTS_0 or WEIGHTS_0 without the other");
  if (attribute("JOINTS_0") >= 0) {
    part.joints = reader.vec4s(attribute("JOINTS_0"), true, element + " JOINTS_0");
    part.weights = reader.vec4s(attribute("WEIGHTS_0"), false, element + " WEIGHTS_0");
    if (part.joints.size() != n || part.weights.size() != n)
      reader.fail(element, "JOINTS_0, WEIGHTS_0 and POSITION counts differ");
  }
  if (p.indices >= 0) {
    mesh.indices = reader.indices(p.indices);
    for (std::uint32_t index : mesh.indices)
      if (index >= n)
        reader.fail(GltfReader::name(p.indices),
                    "index " + std::to_string(index) + " is past the " + std::to_string(n) + " vertices");
  } else {
    for (std::uint32_t i = 0; i < n; ++i) mesh.indices.push_back(i);
  }
  if (mesh.indices.size() % 3 != 0) reader.fail(element, "the index count is not a multiple of 3");
  if (glm::determinant(glm::dmat3(world)) < 0)  // a mirror: keep the front faces counter-clockwise
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
      std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
  part.material = primitive_material(model, p.material, path, reader, textures);
  return part;
}

/// The JSON of a .gltf file, or of a .glb's first chunk; null when it cannot be read.
nlohmann::json gltf_json(const fs::path& path, bool binary) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  if (binary) {  // header: magic, version, length; then the JSON chunk: length, type, data
    std::uint32_t length = 0;
    if (bytes.size() < 20) return nullptr;
    std::memcpy(&length, bytes.data() + 12, 4);
    if (bytes.size() < 20 + static_cast<std::size_t>(length)) return nullptr;
    bytes = bytes.substr(20, length);
  }
  return nlohmann::json::parse(bytes, nullptr, false);
}

/// What the extensions gfxlab meets in real files do, for the messages that name them.
std::string extension_meaning(const std::string& extension) {
  static const std::map<std::string, std::string> meanings = {
      {"KHR_draco_mesh_compression", "Draco-compressed geometry: export without compression"},
      {"EXT_meshopt_compression", "meshopt-compressed buffers: export without compression"},
      {"KHR_mesh_quantization", "quantized vertex attributes: export them as floats"},
      {"KHR_texture_basisu", "Basis Universal (KTX2) textures: export PNG or JPEG"},
      {"EXT_texture_webp", "WebP textures: export PNG or JPEG"},
      {"KHR_materials_pbrSpecularGlossiness", "the specular-glossiness material model"},
      {"KHR_lights_punctual", "lights: give the scene's own `lights`"},
      {"KHR_texture_transform", "texture coordinate transforms"},
      {"KHR_materials_unlit", "unlit materials"},
      {"KHR_materials_emissive_strength", "emissive strength"}};
  const auto it = meanings.find(extension);
  return it == meanings.end() ? extension : extension + " (" + it->second + ")";
}

/// The refusal of a file that requires extensions: each named, with what it is.
[[noreturn]] void refuse_required(const std::string& file, const std::vector<std::string>& required) {
  std::string list;
  for (const std::string& e : required) list += (list.empty() ? "" : ", ") + extension_meaning(e);
  throw InputError(file +
                   ": extensionsRequired: gfxlab reads no glTF extension, and this file cannot be read "
                   "without: " +
                   list);
}

/// What the file holds that gfxlab does not use, one line each (MeshFilePart::notes).
std::vector<std::string> unused_in(const tinygltf::Model& model, const std::string& file, bool skins_used) {
  std::vector<std::string> notes;
  for (const std::string& e : model.extensionsUsed)
    if (std::find(model.extensionsRequired.begin(), model.extensionsRequired.end(), e) ==
        model.extensionsRequired.end())
      notes.push_back(file + ": extension " + extension_meaning(e) +
                      " ignored (optional: the file reads without it)");
  for (std::size_t s = 0; s < model.skins.size() && !skins_used; ++s)
    notes.push_back(file + ": skins[" + std::to_string(s) + "] (" +
                    std::to_string(model.skins[s].joints.size()) +
                    " joints) ignored: the meshes are drawn in their bind pose (module 08 plays skins)");
  std::size_t morphed = 0;
  for (const tinygltf::Mesh& mesh : model.meshes)
    for (const tinygltf::Primitive& p : mesh.primitives) morphed += p.targets.empty() ? 0 : 1;
  if (morphed > 0)
    notes.push_back(file + ": morph targets of " + std::to_string(morphed) +
                    " primitive(s) ignored: the base shapes are drawn");
  if (!model.cameras.empty())
    notes.push_back(file + ": " + std::to_string(model.cameras.size()) +
                    " camera(s) ignored: the scene's own `camera` is used");
  return notes;
}

/// Reads a .gltf or .glb file with tinygltf (images kept encoded, as tinygltf read them: module 06
/// decodes a base colour texture when it draws) and rejects files that require extensions, by name.
tinygltf::Model read_model(const fs::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(file + ": glTF file not found");
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(
      [](tinygltf::Image* image, const int, std::string*, std::string*, int, int, const unsigned char* bytes,
         int size, void*) {
        if (!image->uri.empty()) return true;  // a file beside the glTF: module 06 reads it by its name
        image->image.assign(bytes, bytes + std::max(size, 0));
        image->as_is = true;
        return true;
      },
      nullptr);
  tinygltf::Model model;
  std::string errors, warnings;
  const bool binary = lower_extension(path) == ".glb";
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &errors, &warnings, file)
                         : loader.LoadASCIIFromFile(&model, &errors, &warnings, file);
  if (!ok || !errors.empty()) {
    // tinygltf meets a required extension's data before it checks extensionsRequired (a Draco
    // accessor has no buffer view): name the extension instead of what failed after it.
    const nlohmann::json json = gltf_json(path, binary);
    if (json.is_object() && json.contains("extensionsRequired") && json["extensionsRequired"].is_array() &&
        !json["extensionsRequired"].empty()) {
      std::vector<std::string> required;
      for (const auto& e : json["extensionsRequired"])
        if (e.is_string()) required.push_back(e.get<std::string>());
      if (!required.empty()) refuse_required(file, required);
    }
    // A buffer file that is not there: say where it was looked for.
    if (json.is_object() && json.contains("buffers") && json["buffers"].is_array())
      for (std::size_t b = 0; b < json["buffers"].size(); ++b) {
        const auto& buffer = json["buffers"][b];
        if (!buffer.is_object() || !buffer.contains("uri") || !buffer["uri"].is_string()) continue;
        const std::string uri = buffer["uri"].get<std::string>();
        const fs::path where = path.parent_path() / uri;
        if (uri.rfind("data:", 0) != 0 && !fs::exists(where, ec))
          throw InputError(file + ": buffers[" + std::to_string(b) + "]: no such file " + where.string() +
                           " (the glTF's buffer \"" + uri + "\", beside the glTF)");
      }
    while (!errors.empty() && (errors.back() == '\n' || errors.back() == ' ')) errors.pop_back();
    throw InputError(file + ": tinygltf: " + (errors.empty() ? "cannot read the file" : errors));
  }
  if (!model.extensionsRequired.empty()) refuse_required(file, model.extensionsRequired);
  return model;
}

std::string node_element(int index) {
  return "nodes[" + std::to_string(index) + "]";
}

/// Visits the default scene's nodes depth first, each after its parent: visit(node index, parent
/// index or -1). Without scenes, every node that is no node's child is a root. A node index out of
/// range, or a node reached twice (two parents, a cycle), is an error.
template <class Visit>
void walk_scene(const tinygltf::Model& model, const GltfReader& reader, Visit visit) {
  std::vector<int> roots;
  if (!model.scenes.empty()) {
    const std::size_t scene = model.defaultScene >= 0 ? static_cast<std::size_t>(model.defaultScene) : 0;
    if (scene >= model.scenes.size()) reader.fail("scene", "names scenes[" + std::to_string(scene) + "]");
    roots = model.scenes[scene].nodes;
  } else {
    std::vector<bool> child(model.nodes.size(), false);
    for (const tinygltf::Node& node : model.nodes)
      for (int c : node.children)
        if (c >= 0 && static_cast<std::size_t>(c) < child.size()) child[static_cast<std::size_t>(c)] = true;
    for (std::size_t i = 0; i < model.nodes.size(); ++i)
      if (!child[i]) roots.push_back(static_cast<int>(i));
  }
  std::vector<bool> seen(model.nodes.size(), false);
  const auto descend = [&](auto&& self, int index, int parent) -> void {
    if (index < 0 || static_cast<std::size_t>(index) >= model.nodes.size())
      reader.fail(
          parent < 0 ? "scene" : node_element(parent),
          "names nodes[" + std::to_string(index) + "], the file has " + std::to_string(model.nodes.size()));
    if (seen[static_cast<std::size_t>(index)])
      reader.fail(node_element(index), "is reached twice (a second parent or a cycle)");
    seen[static_cast<std::size_t>(index)] = true;
    visit(index, parent);
    for (int child : model.nodes[static_cast<std::size_t>(index)].children) self(self, child, index);
  };
  for (int root : roots) descend(descend, root, -1);
}

/// Node `index`'s mesh, checked to be in range (nullptr: none).
const tinygltf::Mesh* node_mesh(const tinygltf::Model& model, const GltfReader& reader, int index) {
  const int mesh = model.nodes[static_cast<std::size_t>(index)].mesh;
  if (mesh < 0) return nullptr;
  if (static_cast<std::size_t>(mesh) >= model.meshes.size())
    reader.fail(node_element(index), "names meshes[" + std::to_string(mesh) + "], the file has " +
                                         std::to_string(model.meshes.size()));
  return &model.meshes[static_cast<std::size_t>(mesh)];
}

/// Mesh `mesh`'s primitives as parts taken to `world` (primitives without triangles left out).
std::vector<MeshFilePart> mesh_parts(const tinygltf::Model& model, int mesh, const glm::dmat4& world,
                                     const fs::path& path, const GltfReader& reader, bool textures) {
  std::vector<MeshFilePart> parts;
  const tinygltf::Mesh& m = model.meshes[static_cast<std::size_t>(mesh)];
  for (std::size_t k = 0; k < m.primitives.size(); ++k) {
    const std::string element = "meshes[" + std::to_string(mesh) + "].primitives[" + std::to_string(k) + "]";
    MeshFilePart part = primitive_part(model, m.primitives[k], world, element, path, reader, textures);
    if (!part.mesh.indices.empty()) parts.push_back(std::move(part));
  }
  return parts;
}

/// A node's rest pose as T, R, S: its own, or its matrix split into them (an error for a matrix with
/// shear or perspective, which T R S cannot give).
void rest_pose(const tinygltf::Node& node, GltfNode& out, const GltfReader& reader) {
  if (node.matrix.size() != 16) {
    if (node.translation.size() == 3)
      out.translation = glm::vec3(glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4) {
      const glm::dvec4 q(node.rotation[0], node.rotation[1], node.rotation[2], node.rotation[3]);
      const double length = glm::length(q);
      if (!(length > 1e-10)) reader.fail(node_element(out.index), "the zero quaternion is no rotation");
      out.rotation = glm::vec4(q / length);
    }
    if (node.scale.size() == 3)
      out.scale = glm::vec3(glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
    return;
  }
  const glm::dmat4 m = glm::make_mat4(node.matrix.data());
  glm::dvec3 scale(glm::length(glm::dvec3(m[0])), glm::length(glm::dvec3(m[1])),
                   glm::length(glm::dvec3(m[2])));
  if (glm::determinant(glm::dmat3(m)) < 0) scale.x = -scale.x;
  if (!(scale.x != 0 && scale.y != 0 && scale.z != 0))
    reader.fail(node_element(out.index), "a matrix with a zero scale cannot be split into T R S");
  const glm::dmat3 rotation{glm::dvec3(m[0]) / scale.x, glm::dvec3(m[1]) / scale.y,
                            glm::dvec3(m[2]) / scale.z};
  const glm::dquat q = glm::normalize(glm::quat_cast(rotation));
  out.translation = glm::vec3(glm::dvec3(m[3]));
  out.rotation = glm::vec4(glm::dvec4(q.x, q.y, q.z, q.w));
  out.scale = glm::vec3(scale);
  const glm::dmat4 trs =
      glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(m[3])) * glm::mat4_cast(q), scale);
  double error = 0, size = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      error = std::max(error, std::abs(trs[c][r] - m[c][r]));
      size = std::max(size, std::abs(m[c][r]));
    }
  if (!(error <= 1e-5 * std::max(size, 1.0)))
    reader.fail(node_element(out.index),
                "the matrix is not translation * rotation * scale (it shears or projects)");
}

/// What a channel's target path can be (morph target weights are not read).
const char* channel_path(const tinygltf::AnimationChannel& channel, const std::string& element,
                         const GltfReader& reader) {
  for (const char* path : {"translation", "rotation", "scale"})
    if (channel.target_path == path) return path;
  if (channel.target_path == "weights") reader.fail(element, "morph target weights are not supported");
  reader.fail(element, "unknown target path \"" + channel.target_path + "\"");
}

/// Animation `a`'s channels with their samplers' keys; `node_of` maps a file node index to its place
/// in GltfScene::nodes (-1: not in the default scene).
GltfAnimation read_animation(const tinygltf::Model& model, std::size_t a, const std::vector<int>& node_of,
                             const GltfReader& reader) {
  const tinygltf::Animation& animation = model.animations[a];
  const std::string name = "animations[" + std::to_string(a) + "]";
  GltfAnimation out;
  out.name = animation.name.empty() ? name : animation.name;
  for (std::size_t c = 0; c < animation.channels.size(); ++c) {
    const tinygltf::AnimationChannel& channel = animation.channels[c];
    GltfChannel ch;
    ch.element = name + ".channels[" + std::to_string(c) + "]";
    ch.path = channel_path(channel, ch.element, reader);
    const int node = channel.target_node;
    if (node < 0 || static_cast<std::size_t>(node) >= model.nodes.size())
      reader.fail(ch.element, "targets nodes[" + std::to_string(node) + "], the file has " +
                                  std::to_string(model.nodes.size()));
    ch.node = node_of[static_cast<std::size_t>(node)];
    if (ch.node < 0)
      reader.fail(ch.element, "targets " + node_element(node) + ", which is not in the default scene");
    if (model.nodes[static_cast<std::size_t>(node)].matrix.size() == 16)
      reader.fail(ch.element,
                  "targets " + node_element(node) + ", which has a matrix (glTF: animated nodes have T R S)");
    if (channel.sampler < 0 || static_cast<std::size_t>(channel.sampler) >= animation.samplers.size())
      reader.fail(ch.element, "names samplers[" + std::to_string(channel.sampler) + "], the animation has " +
                                  std::to_string(animation.samplers.size()));
    const tinygltf::AnimationSampler& sampler = animation.samplers[static_cast<std::size_t>(channel.sampler)];
    const std::string sampler_name = name + ".samplers[" + std::to_string(channel.sampler) + "]";
    ch.interpolation = sampler.interpolation.empty() ? "LINEAR" : sampler.interpolation;
    if (ch.interpolation != "STEP" && ch.interpolation != "LINEAR" && ch.interpolation != "CUBICSPLINE")
      reader.fail(sampler_name,
                  "unknown interpolation \"" + ch.interpolation + "\" (STEP, LINEAR or CUBICSPLINE)");
    ch.times = reader.floats(sampler.input, 1, sampler_name + " input (key times)");
    const int components = ch.path == std::string("rotation") ? 4 : 3;
    const std::vector<float> output =
        reader.floats(sampler.output, components, sampler_name + " output (" + ch.path + ")");
    const bool cubic = ch.interpolation == "CUBICSPLINE";
    const std::size_t keys = ch.times.size(), per_key = cubic ? 3 : 1;
    if (keys == 0) reader.fail(sampler_name, "has no keys");
    if (output.size() != keys * per_key * static_cast<std::size_t>(components))
      reader.fail(sampler_name, std::to_string(output.size() / static_cast<std::size_t>(components)) +
                                    " output values for " + std::to_string(keys) + " key times (expected " +
                                    std::to_string(keys * per_key) +
                                    (cubic ? ": in-tangent, value and out-tangent a key)" : ")"));
    const auto value = [&](std::size_t i) {
      glm::vec4 v(0.0f);
      for (int k = 0; k < components; ++k)
        v[k] = output[i * static_cast<std::size_t>(components) + static_cast<std::size_t>(k)];
      return v;
    };
    for (std::size_t k = 0; k < keys; ++k) {
      if (!cubic) {
        ch.values.push_back(value(k));
        continue;
      }
      ch.in_tangents.push_back(value(3 * k));
      ch.values.push_back(value(3 * k + 1));
      ch.out_tangents.push_back(value(3 * k + 2));
    }
    out.channels.push_back(std::move(ch));
  }
  return out;
}

}  // namespace

bool is_gltf_path(const fs::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".gltf" || ext == ".glb";
}

std::vector<MeshFilePart> load_gltf_parts(const fs::path& path) {
  const tinygltf::Model model = read_model(path);
  const GltfReader reader(model, path.string());
  std::vector<glm::dmat4> world(model.nodes.size(), glm::dmat4(1.0));
  std::vector<MeshFilePart> parts;
  walk_scene(model, reader, [&](int index, int parent) {
    const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(index)];
    const glm::dmat4 above = parent < 0 ? glm::dmat4(1.0) : world[static_cast<std::size_t>(parent)];
    world[static_cast<std::size_t>(index)] = above * local_matrix(node);
    if (!node_mesh(model, reader, index)) return;
    for (MeshFilePart& part :
         mesh_parts(model, node.mesh, world[static_cast<std::size_t>(index)], path, reader, true))
      parts.push_back(std::move(part));
  });
  if (parts.empty()) throw InputError(path.string() + ": no triangles (no node of the scene has a mesh)");
  parts.front().notes = unused_in(model, path.string(), false);
  return parts;
}

/// Skin `k`: its joints as GltfScene nodes (`node_of`) and its inverse bind matrices.
GltfSkin read_skin(const tinygltf::Model& model, std::size_t k, const std::vector<int>& node_of,
                   const GltfReader& reader) {
  const tinygltf::Skin& skin = model.skins[k];
  const std::string element = "skins[" + std::to_string(k) + "]";
  GltfSkin out;
  out.name = skin.name.empty() ? element : skin.name;
  for (const int joint : skin.joints) {
    if (joint < 0 || static_cast<std::size_t>(joint) >= node_of.size() ||
        node_of[static_cast<std::size_t>(joint)] < 0)
      reader.fail(element, "joint nodes[" + std::to_string(joint) + "] is not in the default scene");
    out.joints.push_back(node_of[static_cast<std::size_t>(joint)]);
  }
  if (skin.inverseBindMatrices >= 0) {
    out.inverse_binds = reader.mat4s(skin.inverseBindMatrices, element + " inverseBindMatrices");
    if (out.inverse_binds.size() != out.joints.size())
      reader.fail(element, std::to_string(out.inverse_binds.size()) + " inverse bind matrices for " +
                               std::to_string(out.joints.size()) + " joints");
  } else {
    out.inverse_binds.assign(out.joints.size(), glm::mat4(1.0f));
  }
  return out;
}

GltfScene load_gltf_scene(const fs::path& path) {
  const tinygltf::Model model = read_model(path);
  const GltfReader reader(model, path.string());
  GltfScene out;
  std::vector<int> node_of(model.nodes.size(), -1), mesh_of(model.meshes.size(), -1);
  walk_scene(model, reader, [&](int index, int parent) {
    const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(index)];
    GltfNode n;
    n.index = index;
    n.name = node.name.empty() ? node_element(index) : node.name;
    n.parent = parent < 0 ? -1 : node_of[static_cast<std::size_t>(parent)];
    rest_pose(node, n, reader);
    if (node_mesh(model, reader, index)) {
      int& mesh = mesh_of[static_cast<std::size_t>(node.mesh)];
      if (mesh < 0) {  // each mesh once, however many nodes draw it
        mesh = static_cast<int>(out.meshes.size());
        out.meshes.push_back(mesh_parts(model, node.mesh, glm::dmat4(1.0), path, reader, false));
        const std::string& name = model.meshes[static_cast<std::size_t>(node.mesh)].name;
        out.mesh_names.push_back(name.empty() ? "meshes[" + std::to_string(node.mesh) + "]" : name);
      }
      n.mesh = mesh;
    }
    node_of[static_cast<std::size_t>(index)] = static_cast<int>(out.nodes.size());
    out.nodes.push_back(std::move(n));
  });
  for (std::size_t a = 0; a < model.animations.size(); ++a)
    out.animations.push_back(read_animation(model, a, node_of, reader));
  for (std::size_t k = 0; k < model.skins.size(); ++k)
    out.skins.push_back(read_skin(model, k, node_of, reader));
  for (GltfNode& n : out.nodes) {
    const int skin = model.nodes[static_cast<std::size_t>(n.index)].skin;
    if (skin >= static_cast<int>(model.skins.size()))
      reader.fail(node_element(n.index), "names skins[" + std::to_string(skin) + "], the file has " +
                                             std::to_string(model.skins.size()));
    if (n.mesh >= 0) n.skin = skin;
  }
  out.notes = unused_in(model, path.string(), true);
  return out;
}

}  // namespace gfxlab
