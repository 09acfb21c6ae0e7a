// Module 08's GL host code: the key texture, the node uniforms, the draws and the pose pass
// (see keyframing_pipeline.h).
#include <glad/gl.h>

#include <algorithm>
#include <map>

#include "gl/shader.h"
#include "gl/vertex_buffer.h"
#include "module_api/implementation.h"
#include "modules/08_keyframing/pipeline.h"

namespace gfxlab::keyframing {

namespace {

/// A GL texture or framebuffer name, deleted with its owner.
class GlName {
 public:
  explicit GlName(bool framebuffer) : framebuffer_(framebuffer) {
    if (framebuffer_)
      glGenFramebuffers(1, &id_);
    else
      glGenTextures(1, &id_);
  }
  ~GlName() {
    if (framebuffer_)
      glDeleteFramebuffers(1, &id_);
    else
      glDeleteTextures(1, &id_);
  }
  GlName(const GlName&) = delete;
  GlName& operator=(const GlName&) = delete;
  GLuint id() const { return id_; }

 private:
  bool framebuffer_;
  GLuint id_ = 0;
};

/// The key texture of keyframing.h: one row a track (at least one row), each wrapped over as many
/// texture rows of at most kKeyTextureWidth texels as the longest track needs, RGBA32F. Returns the
/// texture rows a track takes (u_key_rows).
int upload_keys(const GlName& texture, const Animation& animation) {
  std::size_t columns = 1;
  for (const Track& track : animation.tracks) columns = std::max(columns, 1 + 4 * track.times.size());
  const auto full = static_cast<std::size_t>(kKeyTextureWidth);
  const std::size_t width = std::min(columns, full), wraps = (columns + full - 1) / full;
  const std::size_t rows = std::max<std::size_t>(1, animation.tracks.size()) * wraps;
  std::vector<float> texels(width * rows * 4, 0.0f);
  const auto put = [&](std::size_t row, std::size_t column, glm::vec4 v) {
    const std::size_t at = (row * wraps + column / full) * width + column % full;
    for (int k = 0; k < 4; ++k) texels[at * 4 + static_cast<std::size_t>(k)] = v[k];
  };
  for (std::size_t r = 0; r < animation.tracks.size(); ++r) {
    const Track& track = animation.tracks[r];
    const std::size_t n = track.times.size();
    put(r, 0,
        {static_cast<float>(n), static_cast<float>(track.interpolation), static_cast<float>(track.easing),
         static_cast<float>(track.path)});
    for (std::size_t k = 0; k < n; ++k) {
      put(r, 1 + k, {track.times[k], 0, 0, 0});
      put(r, 1 + n + k, track.values[k]);
      if (k < track.in_tangents.size()) put(r, 1 + 2 * n + k, track.in_tangents[k]);
      if (k < track.out_tangents.size()) put(r, 1 + 3 * n + k, track.out_tangents[k]);
    }
  }
  glBindTexture(GL_TEXTURE_2D, texture.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, static_cast<GLsizei>(width), static_cast<GLsizei>(rows), 0,
               GL_RGBA, GL_FLOAT, texels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  return static_cast<int>(wraps);
}

/// The node uniforms of keyframing.h, the key texture on unit 0, u_time and u_override.
void set_animation_uniforms(const ShaderProgram& program, const Animation& animation, float time,
                            std::optional<Interpolation> method, int key_rows) {
  const auto count = static_cast<GLsizei>(animation.nodes.size());
  glUniform1i(program.uniform("u_node_count"), count);
  glUniform1i(program.uniform("u_keys"), 0);
  glUniform1i(program.uniform("u_key_rows"), key_rows);
  glUniform1f(program.uniform("u_time"), time);
  glUniform1i(program.uniform("u_override"), method ? static_cast<int>(*method) : -1);
  if (count == 0) return;
  std::vector<GLint> parents, tracks(animation.nodes.size() * 4, -1);
  std::vector<float> translation, rotation, scale;
  for (const Node& node : animation.nodes) {
    parents.push_back(node.parent);
    for (int k = 0; k < 3; ++k) {
      translation.push_back(node.translation[k]);
      scale.push_back(node.scale[k]);
    }
    for (int k = 0; k < 4; ++k) rotation.push_back(node.rotation[k]);
  }
  for (std::size_t r = 0; r < animation.tracks.size(); ++r) {
    const Track& track = animation.tracks[r];
    tracks[static_cast<std::size_t>(track.node) * 4 + static_cast<std::size_t>(track.path)] =
        static_cast<GLint>(r);
  }
  glUniform1iv(program.uniform("u_parent"), count, parents.data());
  glUniform3fv(program.uniform("u_rest_translation"), count, translation.data());
  glUniform4fv(program.uniform("u_rest_rotation"), count, rotation.data());
  glUniform3fv(program.uniform("u_rest_scale"), count, scale.data());
  glUniform4iv(program.uniform("u_node_tracks"), count, tracks.data());
}

/// The student's program: `pass` 0 draws, 1 is the pose pass, 2 the skinning pass (POSE_PASS).
ShaderProgram& keyframing_program(GlSession& gl, const std::string& folder, int pass) {
  return gl.program(student_file(folder, "keyframing.vert").string(),
                    student_file(folder, "keyframing.frag").string(),
                    {{"MAX_NODES", std::to_string(kMaxNodes)},
                     {"MAX_JOINTS", std::to_string(kMaxJoints)},
                     {"KEY_TEXTURE_WIDTH", std::to_string(kKeyTextureWidth)},
                     {"POSE_PASS", std::to_string(pass)},
                     {"MIN_QUATERNION_LENGTH2", glsl_float(kMinQuaternionLength2)},
                     {"SLERP_DOT_THRESHOLD", glsl_float(kSlerpDotThreshold)},
                     {"MIN_WEIGHT_SUM", glsl_float(kMinWeightSum)}});
}

/// A skinned mesh's uniforms: its joints' nodes and inverse bind matrices (u_skinned 1); or u_skinned 0.
void set_skin_uniforms(const ShaderProgram& program, const SkinnedMesh* mesh) {
  glUniform1i(program.uniform("u_skinned"), mesh ? 1 : 0);
  glUniform1i(program.uniform("u_joint_count"), mesh ? static_cast<GLint>(mesh->skin.joints.size()) : 0);
  if (!mesh) return;
  const auto count = static_cast<GLsizei>(mesh->skin.joints.size());
  glUniform1iv(program.uniform("u_joint_nodes"), count, mesh->skin.joints.data());
  glUniformMatrix4fv(program.uniform("u_inverse_binds"), count, GL_FALSE, &mesh->skin.inverse_binds[0][0][0]);
}

/// The floats a vertex of keyframing.vert takes: position 3, normal 3, colour 4, and for a skinned
/// mesh joints 4 and weights 4.
constexpr int kVertexFloats = 10, kSkinnedVertexFloats = 18;

/// One object's vertices for keyframing.vert (with `skin`'s joints and weights when it is skinned).
std::vector<float> vertex_data(const SceneObject& object, const SkinnedMesh* skin) {
  std::vector<float> data;
  const bool normals = object.mesh.has_normals();
  for (std::size_t v = 0; v < object.mesh.positions.size(); ++v) {
    const glm::vec3 p = object.mesh.positions[v];
    const glm::vec3 n = normals ? object.mesh.normals[v] : glm::vec3(0.0f);
    const Color c = object.colors[v];
    const float vertex[kVertexFloats] = {p.x, p.y, p.z, n.x, n.y, n.z, c.r, c.g, c.b, c.a};
    data.insert(data.end(), vertex, vertex + kVertexFloats);
    if (!skin) continue;
    const VertexWeights& w = skin->weights[v];
    for (int k = 0; k < 4; ++k) data.push_back(static_cast<float>(w.joints[k]));
    for (int k = 0; k < 4; ++k) data.push_back(w.weights[k]);
  }
  return data;
}

}  // namespace

void draw_gl(const PreparedAnimation& prepared, float time, std::optional<Interpolation> method, int width,
             int height, GlSession& gl, const std::string& module_folder, StageLog& log) {
  const Animation& animation = prepared.animation.animation;
  ShaderProgram& program = keyframing_program(gl, module_folder, 0);
  program.use();
  const GlName keys(false);
  glActiveTexture(GL_TEXTURE0);
  int key_rows = 1;
  if (!animation.tracks.empty())
    key_rows = upload_keys(keys, animation);
  else
    log.skip("gl key texture: not created (the scene has no tracks)");
  set_animation_uniforms(program, animation, time, method, key_rows);
  const PipelineViewport viewport = pipeline_viewport(width, height);
  const glm::mat4 to_clip = clip_from_world(prepared.camera, width, height, viewport);
  glUniformMatrix4fv(program.uniform("u_clip_from_world"), 1, GL_FALSE, &to_clip[0][0]);
  glViewport(viewport.x, viewport.y, viewport.width, viewport.height);
  const std::vector<VertexAttribute> attributes = {{0, 3, 0}, {1, 3, 3}, {2, 4, 6}};
  const std::vector<VertexAttribute> skinned_attributes = {
      {0, 3, 0}, {1, 3, 3}, {2, 4, 6}, {3, 4, 10}, {4, 4, 14}};
  std::size_t skinned = 0;
  for (const DrawItem& item : prepared.draws) {
    const SceneObject& object = (*prepared.objects)[item.object];
    if (object.mesh.indices.empty()) continue;
    const SkinnedMesh* skin =
        item.skin >= 0 ? &prepared.animation.skins[static_cast<std::size_t>(item.skin)] : nullptr;
    glUniform1i(program.uniform("u_node"), item.node);
    glUniformMatrix4fv(program.uniform("u_model"), 1, GL_FALSE, &object.model[0][0]);
    set_skin_uniforms(program, skin);
    const VertexBuffer buffer(vertex_data(object, skin), skin ? kSkinnedVertexFloats : kVertexFloats,
                              skin ? skinned_attributes : attributes, object.mesh.indices);
    buffer.draw_triangles();
    skinned += skin ? 1 : 0;
  }
  if (skinned == 0) log.skip("gl skinning (08.8): no skinned mesh, no joint uniforms or weights uploaded");
  log.stage("gl keyframing: program keyframing.vert + keyframing.frag (" + student_directory().string() +
            "), key texture RGBA32F with " + std::to_string(animation.tracks.size()) + " track row(s) of " +
            std::to_string(key_rows) + " texture row(s), " + std::to_string(animation.nodes.size()) +
            " node(s) as uniforms, " + std::to_string(prepared.draws.size()) + " mesh draw(s) (" +
            std::to_string(skinned) +
            " skinned: joints and weights as vertex attributes), tracks evaluated per vertex at t = " +
            std::to_string(time));
  glBindTexture(GL_TEXTURE_2D, 0);
  glUseProgram(0);
  glViewport(0, 0, width, height);
}

namespace {

/// Draws `samples` (each `floats` floats, laid out by `attributes`) as points into a width x height
/// RGBA32F target with `program` (already in use, its uniforms set) and reads the texels back. The
/// caller's framebuffer, viewport and depth test are restored.
std::vector<glm::vec4> float_pass(GLsizei width, GLsizei height, const std::vector<float>& samples,
                                  int floats, const std::vector<VertexAttribute>& attributes) {
  GLint previous_fbo = 0, previous_viewport[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous_fbo);
  glGetIntegerv(GL_VIEWPORT, previous_viewport);
  const GLboolean depth_test = glIsEnabled(GL_DEPTH_TEST);
  glDisable(GL_DEPTH_TEST);
  const GlName target(false), fbo(true);
  glActiveTexture(GL_TEXTURE1);  // unit 0 holds the key texture
  glBindTexture(GL_TEXTURE_2D, target.id());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target.id(), 0);
  glViewport(0, 0, width, height);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glPointSize(1.0f);
  {
    std::vector<std::uint32_t> points(samples.size() / static_cast<std::size_t>(floats));
    for (std::size_t i = 0; i < points.size(); ++i) points[i] = static_cast<std::uint32_t>(i);
    const VertexBuffer buffer(samples, floats, attributes, points);
    buffer.draw_points();
  }
  std::vector<glm::vec4> out(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, out.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous_fbo));
  glViewport(previous_viewport[0], previous_viewport[1], previous_viewport[2], previous_viewport[3]);
  if (depth_test) glEnable(GL_DEPTH_TEST);
  return out;
}

}  // namespace

std::vector<glm::vec4> gl_pose_pass(const PreparedAnimation& prepared, const std::vector<float>& times,
                                    std::optional<Interpolation> method, GlSession& gl,
                                    const std::string& module_folder) {
  const Animation& animation = prepared.animation.animation;
  const std::size_t nodes = animation.nodes.size();
  if (nodes == 0 || times.empty()) return {};
  const auto width = static_cast<GLsizei>(5 * nodes), height = static_cast<GLsizei>(times.size());
  ShaderProgram& program = keyframing_program(gl, module_folder, 1);
  program.use();
  const GlName keys(false);
  glActiveTexture(GL_TEXTURE0);
  const int key_rows = upload_keys(keys, animation);
  set_animation_uniforms(program, animation, 0.0f, method, key_rows);
  glUniform2f(program.uniform("u_pose_size"), static_cast<float>(width), static_cast<float>(height));
  std::vector<float> samples;
  for (std::size_t t = 0; t < times.size(); ++t)
    for (std::size_t n = 0; n < nodes; ++n)
      for (int c = 0; c < 5; ++c)
        samples.insert(samples.end(),
                       {times[t], static_cast<float>(n), static_cast<float>(c), static_cast<float>(t)});
  std::vector<glm::vec4> out = float_pass(width, height, samples, 4, {{0, 4, 0}});
  glUseProgram(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  return out;
}

std::vector<glm::mat4> gl_skin_pass(const PreparedAnimation& prepared, const SkinnedMesh& skin,
                                    const std::vector<float>& times,
                                    const std::vector<VertexWeights>& influences, GlSession& gl,
                                    const std::string& module_folder) {
  const Animation& animation = prepared.animation.animation;
  if (times.empty() || influences.empty()) return {};
  const auto width = static_cast<GLsizei>(4 * influences.size()), height = static_cast<GLsizei>(times.size());
  ShaderProgram& program = keyframing_program(gl, module_folder, 2);
  program.use();
  const GlName keys(false);
  glActiveTexture(GL_TEXTURE0);
  int key_rows = 1;
  if (!animation.tracks.empty()) key_rows = upload_keys(keys, animation);
  set_animation_uniforms(program, animation, 0.0f, std::nullopt, key_rows);
  set_skin_uniforms(program, &skin);
  glUniform2f(program.uniform("u_pose_size"), static_cast<float>(width), static_cast<float>(height));
  std::vector<float> samples;
  for (std::size_t t = 0; t < times.size(); ++t)
    for (std::size_t i = 0; i < influences.size(); ++i)
      for (int c = 0; c < 4; ++c) {
        const VertexWeights& w = influences[i];
        samples.insert(
            samples.end(),
            {times[t], static_cast<float>(i), static_cast<float>(c), static_cast<float>(t),
             static_cast<float>(w.joints.x), static_cast<float>(w.joints.y), static_cast<float>(w.joints.z),
             static_cast<float>(w.joints.w), w.weights.x, w.weights.y, w.weights.z, w.weights.w});
      }
  const std::vector<glm::vec4> columns =
      float_pass(width, height, samples, 12, {{0, 4, 0}, {3, 4, 4}, {4, 4, 8}});
  glUseProgram(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  std::vector<glm::mat4> out(times.size() * influences.size());
  for (std::size_t k = 0; k < out.size(); ++k)
    for (int c = 0; c < 4; ++c) out[k][c] = columns[k * 4 + static_cast<std::size_t>(c)];
  return out;
}

}  // namespace gfxlab::keyframing
