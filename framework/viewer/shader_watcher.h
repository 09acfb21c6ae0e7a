#pragma once
// Shader hot reload: notices when a shader file is saved, added or removed, by polling modification
// times (portable, no inotify), so the viewer can drop its compiled programs and render again.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <vector>

namespace gfxlab::viewer {

/// Watches the shader files (.vert .frag .geom .comp .glsl) under some directories, recursively.
class ShaderWatcher {
 public:
  /// Watches `directories` (missing ones are skipped) and records their current state; at most one scan
  /// per `interval` in poll().
  explicit ShaderWatcher(std::vector<std::filesystem::path> directories,
                         std::chrono::milliseconds interval = std::chrono::milliseconds(250));

  /// The shader directories of the project: shaders/, assignments/ and solutions/ under project_root(),
  /// and the student directory this binary reads GLSL from when it lies elsewhere (a submission).
  static std::vector<std::filesystem::path> project_shader_directories();

  /// Scans when `interval` has passed since the last scan; returns the files that changed (modification
  /// time or size), appeared or disappeared since then. Empty when nothing changed or it is too early.
  std::vector<std::filesystem::path> poll();
  /// Scans now, whatever the interval; returns what changed as poll() does.
  std::vector<std::filesystem::path> scan();
  /// Number of shader files being watched.
  std::size_t file_count() const { return known_.size(); }

 private:
  struct Stamp {
    std::filesystem::file_time_type modified;
    std::uintmax_t size = 0;
    bool operator==(const Stamp&) const = default;
  };
  std::map<std::filesystem::path, Stamp> read_stamps() const;

  std::vector<std::filesystem::path> directories_;
  std::chrono::milliseconds interval_;
  std::chrono::steady_clock::time_point last_scan_;
  std::map<std::filesystem::path, Stamp> known_;
};

/// True for a file name with a shader extension (.vert .frag .geom .comp .glsl).
bool is_shader_file(const std::filesystem::path& path);

}  // namespace gfxlab::viewer
