#include "core/paths.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/errors.h"

namespace gfxlab {

namespace fs = std::filesystem;

fs::path project_root() {
  if (const char* env = std::getenv("GFXLAB_ROOT"); env != nullptr && *env != '\0') return fs::path(env);
  return fs::path(GFXLAB_SOURCE_ROOT);
}

fs::path resolve_path(const fs::path& relative) {
  if (relative.is_absolute()) {
    if (!fs::exists(relative)) throw InputError(relative.string() + ": file not found");
    return relative;
  }
  const fs::path candidate = project_root() / relative;
  if (fs::exists(candidate)) return candidate;
  throw InputError(relative.string() + ": file not found (looked in " + candidate.string() +
                   "; set GFXLAB_ROOT to the gfxlab tree to look elsewhere)");
}

fs::path resolve_user_path(const fs::path& path) {
  if (path.is_relative() && fs::exists(path)) return path;
  if (path.is_absolute()) {
    if (!fs::exists(path)) throw InputError(path.string() + ": file not found");
    return path;
  }
  const fs::path candidate = project_root() / path;
  if (fs::exists(candidate)) return candidate;
  throw InputError(path.string() + ": file not found (looked in " + fs::absolute(path).string() + " and " +
                   candidate.string() + ")");
}

std::string read_text_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open file");
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) {  // not a regular file (a pipe): read it as a stream
    std::ostringstream text;
    text << in.rdbuf();
    return std::move(text).str();
  }
  // One read into a string of the file's size (a 40 MB OBJ: no regrowing, no second copy).
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

fs::path current_executable() {
  return fs::read_symlink("/proc/self/exe");
}

void write_text_file(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw InputError(path.string() + ": cannot write file");
}

}  // namespace gfxlab
