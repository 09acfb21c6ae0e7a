#pragma once
// Motion capture in module 08: Biovision hierarchy (BVH) files, the notes' second way to animate.
//
//   HIERARCHY
//   ROOT Hips { OFFSET 0 0 0  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
//     JOINT LeftUpLeg { OFFSET 9 0 0  CHANNELS 3 Zrotation Xrotation Yrotation  End Site { OFFSET 0 -40 0 } }
//     }
//   MOTION
//   Frames: 2
//   Frame Time: 0.0333333
//   0 90 0 0 0 0  0 0 0       (one line a frame: every joint's channels, in the hierarchy's order)
//
// Each joint becomes a node of 08's scene graph (End Sites carry no channels and are left out) and
// its channels become tracks keyed at frame k * frame_time: a rotation track (LINEAR: slerp) when it
// has rotation channels, a translation track when it has position channels. A joint's local
// transform is translate(offset + positions) * R, where R multiplies the axis rotations in the order
// the CHANNELS line gives them (Zrotation Xrotation Yrotation: R = Rz Rx Ry), angles in degrees.
// Consecutive quaternions are kept in one hemisphere, so slerp takes the short way.
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "contracts/keyframing.h"
#include "modules/08_keyframing/body.h"

namespace gfxlab::keyframing {

/// One BVH channel (in this order: each kind's X, Y, Z; bvh.cpp reads the axis from it).
enum class BvhChannel { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

/// A joint of the hierarchy (parents first).
struct BvhJoint {
  std::string name;
  int parent = -1;
  glm::dvec3 offset{0.0};
  std::vector<BvhChannel> channels;
  std::vector<glm::dvec3> end_sites;  ///< its End Sites' offsets (where a bone ends with no joint)
};

/// A parsed BVH file.
struct BvhClip {
  std::vector<BvhJoint> joints;
  double frame_time = 0;                    ///< seconds, > 0
  std::vector<std::vector<double>> frames;  ///< each: every joint's channels in order
  /// What the file says that does not hold but can be read past ("Frames: says 3069, the file has
  /// 3070"), one line each naming the file and line: said as warnings.
  std::vector<std::string> notes;
};

/// The most frames a clip may have (a sanity bound: 1e7 frames of a 31-joint capture take 7 GB).
inline constexpr double kMaxBvhFrames = 1e7;

/// Parses BVH text (`file` names it in messages). Throws InputError "file:line: ..." for a missing
/// or unknown keyword, a bad number, an unknown channel, a frame with the wrong count of values, no
/// frames, more than kMaxBvhFrames, or a frame time that is not > 0 and finite. A Frames: count that
/// differs from the frames the file holds is a note, and the frames held are used.
BvhClip parse_bvh(const std::string& text, const std::string& file);

/// Reads and parses a BVH file. Throws InputError naming it when it is missing.
BvhClip load_bvh(const std::string& path);

/// Joint j's local transform at frame f, in double precision (see the file comment).
glm::dmat4 bvh_local(const BvhClip& clip, std::size_t joint, std::size_t frame);

/// Every joint's world position at frame f, each offset and channel scaled by `scale` (the ground
/// truth of the tests, computed straight from the file's numbers).
std::vector<glm::dvec3> bvh_joint_positions(const BvhClip& clip, std::size_t frame, double scale = 1);

/// The clip as 08's animation: one node a joint (each drawing object `mesh`, -1 for none), a
/// rotation track for every joint with rotation channels and a translation track for every joint
/// with position channels, keyed at every frame; lengths scaled by `scale`; duration the last
/// frame's time. Throws InputError naming `file` when the clip has more than kMaxNodes joints.
Animation bvh_animation(const BvhClip& clip, int mesh, double scale, const std::string& file);

/// The clip's bones at its first frame (08's rest pose), lengths scaled by `scale`: one from each
/// joint to each child joint and to each End Site, `Bone::joint` the joint's index (its node).
std::vector<Bone> bvh_bones(const BvhClip& clip, double scale);

/// A walk-like BVH the project makes itself (no capture data is bundled): 15 joints (hips, spine,
/// chest, neck, head, and per side shoulder, upper arm, forearm, thigh, shin), the legs swinging
/// opposite to the arms, the hips bobbing, `frames` frames at 30 per second over one stride, all
/// rotation channels in the order Zrotation Xrotation Yrotation. Lengths in centimetres.
std::string walk_bvh(int frames = 32);

}  // namespace gfxlab::keyframing
