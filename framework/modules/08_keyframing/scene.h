#pragma once
// Module 08: the scene's `animation` section (format: data/scenes/README.md), the analytic motions
// of the sweep scenes, and the module's parameters.
//
//   "animation": { "duration": 4,
//     "nodes":  [ { "name", "parent", "mesh", "translation", "rotation" [x, y, z, w], "scale" } ],
//     "skins":  [ { "mesh": OBJECT, "joints": [NODE, ...], "weight_sum": 1 } ]  (bone weights, bind = rest)
//     "tracks": [ { "node", "path", "interpolation", "easing", "times", "values",
//                   "in_tangents", "out_tangents" } ],
//     "motions": [ { "node", "kind": "circle" | "helix" | "spinning_top", ... } ] }
//   "animation": { "bvh": FILE | { "generated": "walk", "frames": N }, "mesh": OBJECT, "scale": S }
//   "animation": { "gltf": FILE, "clip": NAME | INDEX }
//
// A motion is an analytic pose the framework samples at keys_per_second into a track (with exact
// tangents for CUBICSPLINE); the sweep rebuilds it with each method and measures the error.

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "contracts/keyframing.h"
#include "core/enum_names.h"
#include "module_api/parameters.h"
#include "scene/objects.h"
#include "scene/scene.h"

namespace gfxlab::keyframing {

/// An analytic motion of one node (the sweep's ground truth).
struct Motion {
  enum class Kind { Circle, Helix, SpinningTop };
  Kind kind = Kind::Circle;
  int node = 0;
  glm::dvec3 center{0.0};
  double radius = 1;                                    ///< circle, helix
  double period = 4;                                    ///< circle, helix: seconds a turn
  double rise = 0;                                      ///< helix: units a second along +y
  double tilt_degrees = 20;                             ///< spinning top: the axis' tilt from +y
  double spin_period = 1;                               ///< spinning top: seconds a turn about its axis
  double precession_period = 4;                         ///< spinning top: seconds a turn of the axis about +y
  Interpolation interpolation = Interpolation::Linear;  ///< the generated track's
};

/// The motion's translation at time t (circle, helix; a spinning top stays at its centre).
glm::dvec3 motion_translation(const Motion& motion, double t);
/// The motion's rotation (x, y, z, w) at time t (the identity for circle and helix).
glm::dvec4 motion_rotation(const Motion& motion, double t);
/// True when the motion animates the rotation (a spinning top), else the translation.
bool motion_rotates(const Motion& motion);

/// A mesh drawn by a skin (08.8) instead of by one node's world matrix.
struct SkinnedMesh {
  int node = -1;           ///< the node that draws it (glTF; its colour track), or -1 (a scene's `skins`)
  std::size_t object = 0;  ///< the mesh: an index into the scene's objects, then the animation's
  Skin skin;
  std::vector<VertexWeights> weights;  ///< one a vertex of the object's mesh
};

/// The rest pose's world matrix of each node (parents first), as evaluate_pose gives it with no track.
std::vector<glm::mat4> rest_worlds(const Animation& animation);

/// A scene's parsed animation: its nodes and tracks (motions sampled into tracks) and the motions.
struct SceneAnimation {
  Animation animation;
  std::vector<Motion> motions;
  /// Objects the animation brings with it (a glTF file's meshes, one object a mesh): a node's `mesh`
  /// at or past the scene's object count names objects[mesh - scene object count].
  std::vector<SceneObject> objects;
  std::vector<SkinnedMesh> skins;  ///< meshes drawn by skins (08.8)
  std::string source;  ///< where the nodes and tracks come from, for --verbose ("" : the scene file)
  /// What the animation's file holds that module 08 does not use (GltfScene::notes): said as warnings.
  std::vector<std::string> notes;
};

/// Parses `scene.animation` against the scene's objects (a node's `mesh` names one). Motions become
/// tracks with keys at i / keys_per_second, i = 0 .. ceil(duration * keys_per_second). Throws
/// InputError naming the scene file and the JSON path (a BVH or glTF file's errors name that file and
/// its line or element): unknown keys, a parent that is not an earlier
/// node, a mesh the scene has no object for, a track's duplicate or unsorted key times (naming the
/// track and the key), counts that differ, a zero quaternion, CUBICSPLINE without tangents, more
/// than kMaxNodes nodes, a skin's mesh that a node also draws or another skin skins, a skin with no
/// joints or more than kMaxJoints, a joint named twice, and a joint's rest world matrix that has no
/// inverse.
SceneAnimation parse_animation(const Scene& scene, const std::vector<SceneObject>& objects,
                               int keys_per_second);

/// The interpolations' names in a scene's tracks and motions (glTF's STEP, LINEAR and CUBICSPLINE,
/// and the two Catmull-Rom variants), in the order the scene format lists them.
inline constexpr EnumName<Interpolation> kInterpolationNames[] = {
    {Interpolation::Step, "STEP"},
    {Interpolation::Linear, "LINEAR"},
    {Interpolation::CubicSpline, "CUBICSPLINE"},
    {Interpolation::CatmullRom, "CATMULL_ROM"},
    {Interpolation::Centripetal, "CATMULL_ROM_CENTRIPETAL"}};
static_assert(one_to_one(kInterpolationNames));

/// The interpolations' names as the `interpolation` parameter forces one on every track, in the
/// order of its choices (after "as_authored").
inline constexpr EnumName<Interpolation> kInterpolationParameterNames[] = {
    {Interpolation::Step, "step"},
    {Interpolation::Linear, "linear"},
    {Interpolation::CatmullRom, "catmull_rom"},
    {Interpolation::Centripetal, "centripetal"},
    {Interpolation::CubicSpline, "cubic"}};
static_assert(one_to_one(kInterpolationParameterNames));

/// "STEP", "LINEAR", "CUBICSPLINE", "CATMULL_ROM", "CATMULL_ROM_CENTRIPETAL" (kInterpolationNames).
inline const char* interpolation_name(Interpolation interpolation) {
  return name_of(kInterpolationNames, interpolation);
}

/// What the module's parameters ask for.
struct KeyframingSetup {
  float time = 0;
  std::optional<Interpolation> method;  ///< none: as authored
  int keys_per_second = 8;
};

/// The setup from the parameters `time`, `interpolation` and `keys_per_second`.
KeyframingSetup keyframing_setup(const ParameterValues& parameters);

}  // namespace gfxlab::keyframing
