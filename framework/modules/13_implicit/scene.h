#pragma once
// Module 13: the scene's `implicit` section, a CSG tree of signed distance functions.
//
//   "implicit": {
//     "primitives": [                       at most 16, each named (the tree's leaves)
//       { "name": "body", "shape": "box", "center": [x, y, z], "half_size": [x, y, z] },
//       { "name": "hole", "shape": "sphere", "center": [..], "radius": r },
//       { "name": "ring", "shape": "torus", "radius": R, "minor": r },
//       { "name": "floor", "shape": "plane", "normal": [x, y, z], "offset": h },
//       { "name": "rod", "shape": "capsule", "a": [..], "b": [..], "radius": r },
//       ... any of them also "twist": radians per unit height, "displace": amplitude, "frequency": f
//     ],
//     "tree": { "op": "smooth_union", "k": 0.2, "of": ["body", { "op": "difference", "of": [..] }] },
//                  ops union, intersection, difference (the first minus the second) and smooth_union
//                  with two operands each; a leaf is a primitive's name. No tree: the union of every
//                  primitive in order.
//     "bounds": { "lo": [x, y, z], "hi": [x, y, z] },   where the surface is: the marching-cubes grid
//                  and the march's far end (a ray leaving the box misses)
//     "color": [r, g, b], "ks": [r, g, b], "shininess": s }
// A bad value (a radius <= 0, a zero normal, an unknown name, a tree the GL version cannot hold:
// more than 32 entries or a stack over 16) is an InputError naming the file and the JSON path;
// a primitive the tree does not use is said in one line (BodyScene::notes).

#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "contracts/implicit.h"
#include "scene/scene.h"

namespace gfxlab::implicit {

/// The GL version's limits (implicit_given.glsl's defines).
inline constexpr int kMaxPrimitives = 16;
inline constexpr int kMaxProgram = 32;
inline constexpr int kStackSize = 16;

/// What a scene's `implicit` section holds.
struct ImplicitScene {
  CsgTree tree;
  std::vector<std::string> names;  ///< each primitive's name
  Vec3 lo{-2.0}, hi{2.0};          ///< the bounds
  glm::vec3 color{0.75f, 0.6f, 0.45f};
  glm::vec3 ks{0.3f};
  float shininess = 32.0f;
  double lipschitz = 1;            ///< lipschitz_bound(tree, lo, hi)
  std::vector<std::string> notes;  ///< one line each for what is read and not used
};

/// The section of `scene`, parsed (remembered for the last few scenes). Throws InputError naming
/// the file and the JSON path of a bad value.
std::shared_ptr<const ImplicitScene> implicit_scene(const Scene& scene);

/// The operations' names in the file, in Operation's order ("primitive" is a leaf's, never written).
const std::vector<std::string>& operation_names();

/// The tree in postfix order for the GL version: each entry op + 8 * primitive (OP_PRIMITIVE's
/// entries) or the operation's code, with smooth union's k beside it.
struct PostfixProgram {
  std::vector<int> codes;
  std::vector<float> smoothness;
  int stack_depth = 0;  ///< the most values on the stack while it runs
};
PostfixProgram postfix_program(const CsgTree& tree);

/// An upper bound on how fast the tree's function changes inside the box lo..hi (its Lipschitz
/// constant): 1 for exact distances and their CSG (every operation is 1-Lipschitz in its operands);
/// a twist of rate k stretches space by at most x / 2 + sqrt(1 + x^2 / 4), x = |k| rho, rho the
/// box's largest distance from the shape's twist axis (the largest singular value of the twist's
/// Jacobian); a displacement multiplies by 1 + sqrt(3) |amplitude frequency|. A march with
/// safety 1 / L never oversteps inside the box.
double lipschitz_bound(const CsgTree& tree, const Vec3& lo, const Vec3& hi);

}  // namespace gfxlab::implicit
