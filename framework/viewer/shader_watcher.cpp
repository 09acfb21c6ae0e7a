#include "viewer/shader_watcher.h"

#include <system_error>

#include "core/paths.h"
#include "module_api/implementation.h"

namespace gfxlab::viewer {

namespace fs = std::filesystem;

bool is_shader_file(const fs::path& path) {
  const std::string ext = path.extension().string();
  return ext == ".vert" || ext == ".frag" || ext == ".geom" || ext == ".comp" || ext == ".glsl";
}

ShaderWatcher::ShaderWatcher(std::vector<fs::path> directories, std::chrono::milliseconds interval)
    : directories_(std::move(directories)),
      interval_(interval),
      last_scan_(std::chrono::steady_clock::now()) {
  known_ = read_stamps();
}

std::vector<fs::path> ShaderWatcher::project_shader_directories() {
  const fs::path root = project_root();
  std::vector<fs::path> dirs = {root / "shaders", root / "assignments", root / "solutions"};
  // A submission built with -DGFXLAB_IMPL=<dir> keeps its GLSL outside the tree.
  std::error_code ec;
  const fs::path student = fs::weakly_canonical(student_directory(), ec);
  bool inside = false;
  for (const fs::path& dir : dirs) inside = inside || fs::weakly_canonical(dir, ec) == student;
  if (!inside) dirs.push_back(student_directory());
  return dirs;
}

std::map<fs::path, ShaderWatcher::Stamp> ShaderWatcher::read_stamps() const {
  std::map<fs::path, Stamp> stamps;
  for (const fs::path& dir : directories_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    // A file saved half-way through the scan (editors write, rename, delete) is simply seen next time.
    for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (!it->is_regular_file(ec) || !is_shader_file(it->path())) continue;
      Stamp stamp;
      stamp.modified = it->last_write_time(ec);
      if (ec) continue;
      stamp.size = it->file_size(ec);
      if (ec) continue;
      stamps.emplace(it->path(), stamp);
    }
  }
  return stamps;
}

std::vector<fs::path> ShaderWatcher::poll() {
  if (std::chrono::steady_clock::now() - last_scan_ < interval_) return {};
  return scan();
}

std::vector<fs::path> ShaderWatcher::scan() {
  last_scan_ = std::chrono::steady_clock::now();
  std::map<fs::path, Stamp> now = read_stamps();
  std::vector<fs::path> changed;
  for (const auto& [path, stamp] : now) {
    const auto it = known_.find(path);
    if (it == known_.end() || !(it->second == stamp)) changed.push_back(path);
  }
  for (const auto& [path, stamp] : known_)
    if (now.find(path) == now.end()) changed.push_back(path);
  known_ = std::move(now);
  return changed;
}

}  // namespace gfxlab::viewer
