// Module 13: the scene's `implicit` section (see scene.h).
#include "modules/13_implicit/scene.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/recent_cache.h"
#include "scene/json_reader.h"
#include "scene/sections.h"

namespace gfxlab::implicit {

namespace {

const char* const kSection = "implicit";
[[maybe_unused]] const bool kDeclared =
    declare_module_section({kSection, "implicit surfaces (a CSG tree)", false});

/// The shapes' names in the file, in Shape's order.
const std::vector<std::string> kShapeNames = {"sphere", "box", "torus", "plane", "capsule"};

Vec3 vec_of(const JsonNode& node) {
  return Vec3(node.vec3());
}

double positive(const JsonNode& node) {
  const double v = node.number();
  if (!(v > 0)) node.fail("must be > 0, not " + std::to_string(v));
  return v;
}

Primitive primitive_of(const JsonNode& node) {
  node.check_keys({"name", "shape", "center", "half_size", "normal", "offset", "a", "b", "radius", "minor",
                   "twist", "displace", "frequency"});
  Primitive p;
  const std::string shape = node["shape"].string();
  const auto at = std::find(kShapeNames.begin(), kShapeNames.end(), shape);
  if (at == kShapeNames.end())
    node["shape"].fail("unknown shape \"" + shape + "\" (sphere, box, torus, plane or capsule)");
  p.shape = static_cast<Shape>(at - kShapeNames.begin());
  if (node.has("center")) p.center = vec_of(node["center"]);
  switch (p.shape) {
    case Shape::Sphere:
      p.radius = positive(node["radius"]);
      break;
    case Shape::Box: {
      p.half_size = vec_of(node["half_size"]);
      if (!(p.half_size.x > 0 && p.half_size.y > 0 && p.half_size.z > 0))
        node["half_size"].fail("a box's half sizes must be > 0");
      break;
    }
    case Shape::Torus:
      p.radius = positive(node["radius"]);
      p.minor = positive(node["minor"]);
      break;
    case Shape::Plane: {
      const Vec3 n = vec_of(node["normal"]);
      if (!(glm::length(n) > 1e-12)) node["normal"].fail("a plane's normal must not be zero");
      p.normal = glm::normalize(n);
      p.radius = node.has("offset") ? node["offset"].number() : 0.0;
      break;
    }
    case Shape::Capsule:
      p.end_a = vec_of(node["a"]);
      p.end_b = vec_of(node["b"]);
      p.radius = positive(node["radius"]);
      break;
  }
  if (node.has("twist")) p.twist = node["twist"].number();
  if (node.has("displace")) {
    p.displace = node["displace"].number();
    p.frequency = node.has("frequency") ? node["frequency"].number() : 1.0;
  }
  return p;
}

/// Adds the subtree of `node` to `tree`, returning its node index.
int add_node(CsgTree& tree, const std::map<std::string, int>& names, std::vector<bool>& used,
             const JsonNode& node, int depth) {
  if (depth > 64) node.fail("the tree is deeper than 64");
  if (node.value().is_string()) {
    const auto at = names.find(node.string());
    if (at == names.end()) node.fail("no primitive is named \"" + node.string() + "\"");
    used[static_cast<std::size_t>(at->second)] = true;
    tree.nodes.push_back({Operation::Primitive, at->second, -1, -1, 0.0});
    return static_cast<int>(tree.nodes.size()) - 1;
  }
  node.check_keys({"op", "of", "k"});
  const std::string op = node["op"].string();
  const auto at = std::find(operation_names().begin() + 1, operation_names().end(), op);
  if (at == operation_names().end())
    node["op"].fail("unknown operation \"" + op + "\" (union, intersection, difference or smooth_union)");
  if (node["of"].array_size() != 2) node["of"].fail("an operation takes two operands");
  CsgNode n;
  n.op = static_cast<Operation>(at - operation_names().begin());
  if (n.op == Operation::SmoothUnion)
    n.smoothness = positive(node["k"]);
  else if (node.has("k"))
    node["k"].fail("only smooth_union takes k");
  n.left = add_node(tree, names, used, node["of"].at(0), depth + 1);
  n.right = add_node(tree, names, used, node["of"].at(1), depth + 1);
  tree.nodes.push_back(n);
  return static_cast<int>(tree.nodes.size()) - 1;
}

ImplicitScene build(const Scene& scene) {
  if (scene.section(kSection)->is_null())
    throw InputError(scene.file + ": module 13 needs an \"implicit\" section (its primitives and tree)");
  const JsonNode section(scene.section(kSection), scene.file, kSection);
  section.check_keys({"primitives", "tree", "bounds", "color", "ks", "shininess"});
  ImplicitScene out;
  const JsonNode list = section["primitives"];
  if (list.array_size() < 1 || list.array_size() > static_cast<std::size_t>(kMaxPrimitives))
    list.fail("1 to " + std::to_string(kMaxPrimitives) +
              " primitives (the GL version's uniform arrays), not " + std::to_string(list.array_size()));
  std::map<std::string, int> names;
  for (std::size_t i = 0; i < list.array_size(); ++i) {
    const std::string name = list.at(i)["name"].string();
    if (!names.emplace(name, static_cast<int>(i)).second)
      list.at(i)["name"].fail("a second primitive named \"" + name + "\"");
    out.names.push_back(name);
    out.tree.primitives.push_back(primitive_of(list.at(i)));
  }
  std::vector<bool> used(out.tree.primitives.size(), false);
  if (section.has("tree")) {
    out.tree.root = add_node(out.tree, names, used, section["tree"], 0);
  } else {
    for (std::size_t i = 0; i < out.tree.primitives.size(); ++i) {
      used[i] = true;
      out.tree.nodes.push_back({Operation::Primitive, static_cast<int>(i), -1, -1, 0.0});
      const int leaf = static_cast<int>(out.tree.nodes.size()) - 1;
      if (i == 0) {
        out.tree.root = leaf;
        continue;
      }
      out.tree.nodes.push_back({Operation::Union, -1, out.tree.root, leaf, 0.0});
      out.tree.root = static_cast<int>(out.tree.nodes.size()) - 1;
    }
  }
  for (std::size_t i = 0; i < used.size(); ++i)
    if (!used[i]) out.notes.push_back("primitive \"" + out.names[i] + "\" is not in the tree: not drawn");
  const PostfixProgram program = postfix_program(out.tree);
  if (program.codes.size() > static_cast<std::size_t>(kMaxProgram) || program.stack_depth > kStackSize)
    section["tree"].fail("the tree has " + std::to_string(program.codes.size()) + " entries and a stack of " +
                         std::to_string(program.stack_depth) + ": the GL version holds " +
                         std::to_string(kMaxProgram) + " and " + std::to_string(kStackSize) +
                         " (put the larger operand first)");
  if (section.has("bounds")) {
    const JsonNode bounds = section["bounds"];
    bounds.check_keys({"lo", "hi"});
    out.lo = vec_of(bounds["lo"]);
    out.hi = vec_of(bounds["hi"]);
    if (!(out.lo.x < out.hi.x && out.lo.y < out.hi.y && out.lo.z < out.hi.z))
      bounds.fail("lo must be below hi on every axis");
  }
  if (section.has("color")) out.color = glm::vec3(section["color"].color());
  if (section.has("ks")) out.ks = glm::vec3(section["ks"].color());
  if (section.has("shininess")) out.shininess = static_cast<float>(section["shininess"].number());
  out.lipschitz = lipschitz_bound(out.tree, out.lo, out.hi);
  return out;
}

void append_postfix(const CsgTree& tree, int node, PostfixProgram& out, int& depth) {
  const CsgNode& n = tree.nodes[static_cast<std::size_t>(node)];
  if (n.op == Operation::Primitive) {
    out.codes.push_back(8 * n.primitive);
    out.smoothness.push_back(0.0f);
    out.stack_depth = std::max(out.stack_depth, ++depth);
    return;
  }
  append_postfix(tree, n.left, out, depth);
  append_postfix(tree, n.right, out, depth);
  out.codes.push_back(static_cast<int>(n.op));
  out.smoothness.push_back(static_cast<float>(n.smoothness));
  --depth;
}

}  // namespace

const std::vector<std::string>& operation_names() {
  static const std::vector<std::string> names = {"primitive", "union", "intersection", "difference",
                                                 "smooth_union"};
  return names;
}

PostfixProgram postfix_program(const CsgTree& tree) {
  PostfixProgram out;
  int depth = 0;
  if (tree.root >= 0) append_postfix(tree, tree.root, out, depth);
  return out;
}

double lipschitz_bound(const CsgTree& tree, const Vec3& lo, const Vec3& hi) {
  double bound = 1.0;
  for (const Primitive& p : tree.primitives) {
    double rho = 0;
    for (const double x : {lo.x, hi.x})
      for (const double z : {lo.z, hi.z}) rho = std::max(rho, std::hypot(x - p.center.x, z - p.center.z));
    const double x = std::abs(p.twist) * rho;
    const double stretch = x / 2.0 + std::sqrt(1.0 + x * x / 4.0);
    bound = std::max(bound, stretch * (1.0 + std::sqrt(3.0) * std::abs(p.displace * p.frequency)));
  }
  return bound;
}

std::shared_ptr<const ImplicitScene> implicit_scene(const Scene& scene) {
  static RecentCache<ImplicitScene> cache(8);
  const std::string key = scene.file + "\n" + scene.section(kSection)->dump();
  return cache.get(key, [&] { return build(scene); });
}

}  // namespace gfxlab::implicit
