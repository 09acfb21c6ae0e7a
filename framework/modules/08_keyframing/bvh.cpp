// Module 08's BVH reader and its conversion into nodes and tracks (see bvh.h).
#include "modules/08_keyframing/bvh.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string_view>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/errors.h"
#include "core/paths.h"

namespace gfxlab::keyframing {

namespace {

struct Token {
  std::string_view text;
  int line = 0;
};

std::vector<Token> tokens_of(const std::string& text) {
  std::vector<Token> tokens;
  int line = 1;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < text.size() && text[i] != ' ' && text[i] != '\t' && text[i] != '\r' && text[i] != '\n') ++i;
    tokens.push_back({std::string_view(text).substr(start, i - start), line});
  }
  return tokens;
}

/// Reads the tokens in order, naming the file and line in every error.
class Reader {
 public:
  Reader(std::vector<Token> tokens, const std::string& file) : tokens_(std::move(tokens)), file_(file) {}

  bool done() const { return next_ >= tokens_.size(); }
  const Token& peek() const { return tokens_.at(next_); }
  int line() const { return done() ? (tokens_.empty() ? 1 : tokens_.back().line) : peek().line; }

  /// Throws naming the line of the word read last (the one at fault).
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(file_ + ":" + std::to_string(last_line_ > 0 ? last_line_ : line()) + ": " + message);
  }
  std::string_view word(const char* what) {
    if (done()) fail(std::string("the file ends where ") + what + " should be");
    last_line_ = tokens_[next_].line;
    return tokens_[next_++].text;
  }
  void expect(std::string_view keyword) {
    const std::string_view w = word(std::string(keyword).c_str());
    if (w != keyword) {
      --next_;
      fail("expected " + std::string(keyword) + ", found '" + std::string(w) + "'");
    }
  }
  double number(const char* what) {
    const std::string_view w = word(what);
    double value = 0;
    const auto [end, error] = std::from_chars(w.data(), w.data() + w.size(), value);
    if (error != std::errc() || end != w.data() + w.size() || !std::isfinite(value)) {
      --next_;
      fail(std::string(what) + " '" + std::string(w) + "' is not a finite number");
    }
    return value;
  }

 private:
  std::vector<Token> tokens_;
  std::size_t next_ = 0;
  int last_line_ = 0;
  const std::string& file_;
};

BvhChannel channel_of(Reader& in) {
  static const std::pair<const char*, BvhChannel> kNames[] = {
      {"Xposition", BvhChannel::Xposition}, {"Yposition", BvhChannel::Yposition},
      {"Zposition", BvhChannel::Zposition}, {"Xrotation", BvhChannel::Xrotation},
      {"Yrotation", BvhChannel::Yrotation}, {"Zrotation", BvhChannel::Zrotation}};
  const std::string_view w = in.word("a channel");
  for (const auto& [name, channel] : kNames)
    if (w == name) return channel;
  in.fail("unknown channel '" + std::string(w) + "' (expected X/Y/Z position or rotation)");
}

glm::dvec3 offset_of(Reader& in) {
  in.expect("OFFSET");
  const double x = in.number("an OFFSET value"), y = in.number("an OFFSET value");
  return {x, y, in.number("an OFFSET value")};
}

/// One joint (after ROOT or JOINT): its name, block, and children, appended parents first.
void read_joint(Reader& in, int parent, BvhClip& clip) {
  BvhJoint joint;
  joint.name = std::string(in.word("a joint name"));
  joint.parent = parent;
  in.expect("{");
  joint.offset = offset_of(in);
  in.expect("CHANNELS");
  const double count = in.number("the channel count");
  if (count != std::floor(count) || count < 0 || count > 6) in.fail("a joint has 0 to 6 channels");
  for (int c = 0; c < static_cast<int>(count); ++c) joint.channels.push_back(channel_of(in));
  const int self = static_cast<int>(clip.joints.size());
  clip.joints.push_back(std::move(joint));
  while (true) {
    const std::string_view w = in.word("JOINT, End Site or }");
    if (w == "}") return;
    if (w == "JOINT") {
      read_joint(in, self, clip);
    } else if (w == "End") {
      in.expect("Site");
      in.expect("{");
      clip.joints[static_cast<std::size_t>(self)].end_sites.push_back(offset_of(in));  // no node
      in.expect("}");
    } else {
      in.fail("expected JOINT, End Site or }, found '" + std::string(w) + "'");
    }
  }
}

bool is_rotation(BvhChannel c) {
  return c == BvhChannel::Xrotation || c == BvhChannel::Yrotation || c == BvhChannel::Zrotation;
}

/// Where joint j's channels start in a frame.
std::size_t first_channel(const BvhClip& clip, std::size_t joint) {
  std::size_t first = 0;
  for (std::size_t j = 0; j < joint; ++j) first += clip.joints[j].channels.size();
  return first;
}

/// Joint j's translation (offset + position channels) and rotation (the axis rotations in order).
void joint_pose(const BvhClip& clip, std::size_t joint, std::size_t frame, glm::dvec3& translation,
                glm::dquat& rotation) {
  const BvhJoint& j = clip.joints[joint];
  const std::vector<double>& values = clip.frames[frame];
  translation = j.offset;
  rotation = glm::dquat(1, 0, 0, 0);
  std::size_t k = first_channel(clip, joint);
  for (BvhChannel c : j.channels) {
    const double v = values[k++];
    glm::dvec3 axis(0.0);
    axis[static_cast<int>(c) % 3] = 1;  // X, Y, Z (the enum lists positions, then rotations, in that order)
    if (is_rotation(c))
      rotation = rotation * glm::angleAxis(glm::radians(v), axis);
    else
      translation += v * axis;
  }
}

}  // namespace

BvhClip parse_bvh(const std::string& text, const std::string& file) {
  Reader in(tokens_of(text), file);
  BvhClip clip;
  in.expect("HIERARCHY");
  in.expect("ROOT");
  read_joint(in, -1, clip);
  in.expect("MOTION");
  in.expect("Frames:");
  const int frames_line = in.line();
  const double frames = in.number("the frame count");
  if (frames != std::floor(frames) || frames < 1 || frames > kMaxBvhFrames)
    in.fail("Frames: expected a count from 1 to 1e7");
  in.expect("Frame");
  in.expect("Time:");
  clip.frame_time = in.number("the frame time");
  if (!(clip.frame_time > 0)) in.fail("Frame Time: must be > 0 seconds (a zero frame time has no motion)");
  std::size_t channels = 0;
  for (const BvhJoint& j : clip.joints) channels += j.channels.size();
  while (!in.done()) {
    const int line = in.line();
    std::vector<double> values;
    while (!in.done() && in.line() == line) values.push_back(in.number("a channel value"));
    if (values.size() != channels) {
      char message[160];
      std::snprintf(message, sizeof message, "frame %zu has %zu values, the hierarchy has %zu channels",
                    clip.frames.size() + 1, values.size(), channels);
      throw InputError(file + ":" + std::to_string(line) + ": " + message);
    }
    clip.frames.push_back(std::move(values));
  }
  if (clip.frames.empty()) in.fail("no frames after Frame Time:");
  if (clip.frames.size() > static_cast<std::size_t>(kMaxBvhFrames)) in.fail("more than 1e7 frames");
  if (clip.frames.size() != static_cast<std::size_t>(frames))
    clip.notes.push_back(file + ":" + std::to_string(frames_line) + ": Frames: says " +
                         std::to_string(static_cast<long long>(frames)) + ", the file has " +
                         std::to_string(clip.frames.size()) + ": the " + std::to_string(clip.frames.size()) +
                         " frames it has are played");
  return clip;
}

BvhClip load_bvh(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": BVH file not found");
  return parse_bvh(read_text_file(path), path);
}

glm::dmat4 bvh_local(const BvhClip& clip, std::size_t joint, std::size_t frame) {
  glm::dvec3 translation;
  glm::dquat rotation;
  joint_pose(clip, joint, frame, translation, rotation);
  return glm::translate(glm::dmat4(1.0), translation) * glm::mat4_cast(rotation);
}

std::vector<glm::dvec3> bvh_joint_positions(const BvhClip& clip, std::size_t frame, double scale) {
  std::vector<glm::dmat4> world(clip.joints.size());
  std::vector<glm::dvec3> positions(clip.joints.size());
  const glm::dmat4 scaling = glm::scale(glm::dmat4(1.0), glm::dvec3(scale));
  for (std::size_t j = 0; j < clip.joints.size(); ++j) {
    const glm::dmat4 local = bvh_local(clip, j, frame);
    const int parent = clip.joints[j].parent;
    world[j] = parent < 0 ? local : world[static_cast<std::size_t>(parent)] * local;
    positions[j] = glm::dvec3(scaling * world[j][3]);
  }
  return positions;
}

Animation bvh_animation(const BvhClip& clip, int mesh, double scale, const std::string& file) {
  if (clip.joints.size() > static_cast<std::size_t>(kMaxNodes))
    throw InputError(file + ": " + std::to_string(clip.joints.size()) + " joints, module 08 takes at most " +
                     std::to_string(kMaxNodes));
  Animation animation;
  animation.duration = static_cast<float>(clip.frame_time * static_cast<double>(clip.frames.size() - 1));
  for (std::size_t j = 0; j < clip.joints.size(); ++j) {
    const BvhJoint& joint = clip.joints[j];
    bool rotates = false, moves = false;
    for (BvhChannel c : joint.channels) (is_rotation(c) ? rotates : moves) = true;
    Track rotations, translations;
    rotations.name = joint.name + ".rotation";
    rotations.path = Path::Rotation;
    translations.name = joint.name + ".translation";
    translations.path = Path::Translation;
    glm::dquat previous(1, 0, 0, 0);
    for (std::size_t f = 0; f < clip.frames.size(); ++f) {
      glm::dvec3 translation;
      glm::dquat rotation;
      joint_pose(clip, j, f, translation, rotation);
      if (glm::dot(rotation, previous) < 0) rotation = -rotation;  // the short way for slerp
      previous = rotation;
      const float time = static_cast<float>(clip.frame_time * static_cast<double>(f));
      rotations.times.push_back(time);
      rotations.values.push_back(glm::vec4(rotation.x, rotation.y, rotation.z, rotation.w));
      translations.times.push_back(time);
      translations.values.push_back(glm::vec4(glm::vec3(translation * scale), 0.0f));
    }
    Node node;  // its rest pose: the first frame's
    node.name = joint.name;
    node.parent = joint.parent;
    node.mesh = mesh;
    node.translation = glm::vec3(translations.values.front());
    node.rotation = rotations.values.front();
    animation.nodes.push_back(node);
    for (Track* track : {&rotations, &translations}) {
      track->node = static_cast<int>(j);
      track->interpolation = Interpolation::Linear;
    }
    if (rotates) animation.tracks.push_back(std::move(rotations));
    if (moves) animation.tracks.push_back(std::move(translations));
  }
  return animation;
}

std::vector<Bone> bvh_bones(const BvhClip& clip, double scale) {
  std::vector<glm::dmat4> world(clip.joints.size());
  std::vector<Bone> bones;
  for (std::size_t j = 0; j < clip.joints.size(); ++j) {
    const glm::dmat4 local = bvh_local(clip, j, 0);
    const int parent = clip.joints[j].parent;
    world[j] = parent < 0 ? local : world[static_cast<std::size_t>(parent)] * local;
  }
  const auto at = [&](std::size_t j, glm::dvec3 local) {
    return glm::vec3(scale * glm::dvec3(world[j] * glm::dvec4(local, 1.0)));
  };
  for (std::size_t j = 0; j < clip.joints.size(); ++j) {
    const glm::vec3 head = at(j, glm::dvec3(0.0));
    for (std::size_t c = j + 1; c < clip.joints.size(); ++c)
      if (clip.joints[c].parent == static_cast<int>(j))
        bones.push_back({static_cast<int>(j), head, at(j, clip.joints[c].offset)});
    for (const glm::dvec3& end : clip.joints[j].end_sites)
      bones.push_back({static_cast<int>(j), head, at(j, end)});
  }
  return bones;
}

std::string walk_bvh(int frames) {
  struct Limb {
    const char* name;
    int parent;  // index into this table
    double x, y, z;
  };
  // The skeleton in centimetres, hips at the root, y up, facing +z.
  static const Limb kLimbs[] = {
      {"Hips", -1, 0, 0, 0},           {"Spine", 0, 0, 10, 0},         {"Chest", 1, 0, 20, 0},
      {"Neck", 2, 0, 22, 0},           {"Head", 3, 0, 10, 0},          {"LeftShoulder", 2, 8, 18, 0},
      {"LeftUpperArm", 5, 10, 0, 0},   {"LeftForearm", 6, 0, -28, 0},  {"RightShoulder", 2, -8, 18, 0},
      {"RightUpperArm", 8, -10, 0, 0}, {"RightForearm", 9, 0, -28, 0}, {"LeftThigh", 0, 9, -4, 0},
      {"LeftShin", 11, 0, -42, 0},     {"RightThigh", 0, -9, -4, 0},   {"RightShin", 13, 0, -42, 0}};
  constexpr int kCount = sizeof kLimbs / sizeof kLimbs[0];
  std::string text = "HIERARCHY\n";
  char line[256];
  std::vector<int> order;  // the joints in the order written: their channels' order in a frame
  // Writes joint i and its children, indented by depth.
  const auto write = [&](auto&& self, int i, int depth) -> void {
    order.push_back(i);
    const std::string pad(static_cast<std::size_t>(2 * depth), ' ');
    std::snprintf(line, sizeof line, "%s%s %s\n%s{\n%s  OFFSET %g %g %g\n", pad.c_str(),
                  i == 0 ? "ROOT" : "JOINT", kLimbs[i].name, pad.c_str(), pad.c_str(), kLimbs[i].x,
                  kLimbs[i].y, kLimbs[i].z);
    text += line;
    text += pad + (i == 0 ? "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                          : "  CHANNELS 3 Zrotation Xrotation Yrotation\n");
    bool leaf = true;
    for (int c = 0; c < kCount; ++c)
      if (kLimbs[c].parent == i) self(self, c, depth + 1), leaf = false;
    if (leaf) text += pad + "  End Site\n" + pad + "  {\n" + pad + "    OFFSET 0 -10 0\n" + pad + "  }\n";
    text += pad + "}\n";
  };
  write(write, 0, 0);
  std::snprintf(line, sizeof line, "MOTION\nFrames: %d\nFrame Time: %.8f\n", frames, 1.0 / 30.0);
  text += line;
  for (int f = 0; f < frames; ++f) {
    const double phase = glm::two_pi<double>() * f / frames;  // one stride
    const double swing = 30 * std::sin(phase), knee = 25 * (1 - std::cos(phase));
    for (int i : order) {
      const std::string name = kLimbs[i].name;
      double z = 0, x = 0, y = 0;  // Zrotation Xrotation Yrotation
      if (name == "Hips") {
        std::snprintf(line, sizeof line, "%.4f %.4f %.4f ", 0.0, 90 + 2 * std::cos(2 * phase),
                      60.0 * f / frames);
        text += line;
        y = 5 * std::sin(phase);
      } else if (name == "LeftThigh") {
        x = -swing;
      } else if (name == "RightThigh") {
        x = swing;
      } else if (name == "LeftShin") {
        x = std::max(0.0, knee * std::sin(phase + 1));
      } else if (name == "RightShin") {
        x = std::max(0.0, knee * std::sin(phase + 1 + glm::pi<double>()));
      } else if (name == "LeftUpperArm") {
        z = 75, x = 0.6 * swing;
      } else if (name == "RightUpperArm") {
        z = -75, x = -0.6 * swing;
      } else if (name == "LeftForearm" || name == "RightForearm") {
        x = -15;
      }
      std::snprintf(line, sizeof line, "%.4f %.4f %.4f ", z, x, y);
      text += line;
    }
    text.back() = '\n';
  }
  return text;
}

}  // namespace gfxlab::keyframing
