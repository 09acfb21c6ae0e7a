#pragma once
// Which student code this binary was linked with, and where its GLSL files are.

#include <cstring>
#include <filesystem>
#include <string>

namespace gfxlab {

/// "solutions", "assignments", a submission directory, or "fixture:<name>" (grader tests).
const char* student_implementation();

/// The directory laid out like assignments/ that this binary's student code came from (solutions/,
/// assignments/, a submission). Student GLSL (the GL versions from module 05 on) is read from here at
/// run time, so editing a shader needs no rebuild and the viewer reloads it.
std::filesystem::path student_directory();

/// A student file by module folder and name, e.g. student_file("05_shading", "shading.frag").
inline std::filesystem::path student_file(const std::string& module_folder, const std::string& name) {
  return student_directory() / module_folder / name;
}

/// True when the linked student code is the reference solutions.
inline bool is_reference_build() {
  return std::strcmp(student_implementation(), "solutions") == 0;
}

}  // namespace gfxlab
