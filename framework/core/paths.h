#pragma once
// Data and shader files are found from one root, never from the working directory.
//
// The root is the source tree the binary was built from (compiled in), unless the environment
// variable GFXLAB_ROOT names another one (an installed copy, a Gradescope image).

#include <filesystem>
#include <string>

namespace gfxlab {

/// The root that data/ and shaders/ are resolved against: $GFXLAB_ROOT if set, else the compiled-in tree.
std::filesystem::path project_root();

/// Resolves `relative` (e.g. "shaders/blit.vert") against project_root().
/// Absolute paths are returned as they are. Throws InputError naming the file and every place
/// it was looked for when it does not exist.
std::filesystem::path resolve_path(const std::filesystem::path& relative);

/// Like resolve_path, but a relative path that exists from the working directory wins (for files
/// a user names on the command line, such as `gfxlab render 01 my_scene.json`).
std::filesystem::path resolve_user_path(const std::filesystem::path& path);

/// The path of the running executable (/proc/self/exe).
std::filesystem::path current_executable();

/// Reads a whole text file; throws InputError naming the file when it cannot be read.
std::string read_text_file(const std::filesystem::path& path);

/// Writes `bytes` as the whole of file `path` (replacing it); throws InputError naming the file when
/// it cannot be written.
void write_text_file(const std::filesystem::path& path, const std::string& bytes);

}  // namespace gfxlab
