#pragma once
// GLSL programs loaded from files, with compile and link errors reported as `file:line: message`.

#include <glad/gl.h>

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace gfxlab {

/// A shader compile or link failure. what() is one `file:line: message` line per error.
class ShaderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Turns a GL info log (Mesa's `0:12(5): error: ...`, or the NVIDIA/AMD `0(12) : error ...`
/// forms) into `file:line: message` lines, naming `file`. Lines it cannot parse are kept as `file: line`.
std::string format_shader_log(const std::string& file, const std::string& info_log);

/// The same for a stage built from a file and preludes (ShaderProgram::from_files): a line number of
/// prelude i's (numbered from (i + 1) * 100000 + 1) names files[i + 1] and its own line.
std::string format_shader_log(const std::vector<std::string>& files, const std::string& info_log);

/// `value` as a GLSL float literal, exact to float precision ("1.000000000e-09"): how a contract's
/// constant reaches a shader as a define (the C++ definition stays the one place it is written).
std::string glsl_float(double value);

/// GLSL text and the name it is reported under.
struct ShaderSource {
  std::string name;
  std::string text;
};

/// A linked GL program. Owns the program object; needs a current context.
class ShaderProgram {
 public:
  ShaderProgram() = default;
  /// Compiles and links a vertex and a fragment shader from files (resolved through resolve_path).
  /// `defines` are inserted after the #version line as `#define NAME VALUE` (shader variants), followed by
  /// a `#line` directive so messages keep the file's own line numbers. Files are named in messages by the
  /// path as passed. Both stages are compiled before an error is thrown, so what() lists every error.
  /// `preludes` (e.g. a module's lighting.glsl) are put into both stages after the defines, in order;
  /// messages about their lines name the prelude's file and its own line.
  /// `feedback` names the vertex shader outputs transform feedback captures, interleaved into one
  /// buffer in this order (glTransformFeedbackVaryings before the link; empty: none).
  /// Throws ShaderError (`file:line: message`; link errors `vertex + fragment: link: message`) or
  /// InputError (missing file).
  static ShaderProgram from_files(const std::filesystem::path& vertex, const std::filesystem::path& fragment,
                                  const std::map<std::string, std::string>& defines = {},
                                  const std::vector<std::filesystem::path>& preludes = {},
                                  const std::vector<std::string>& feedback = {});
  /// The same from source strings; `vertex_name` and `fragment_name` are used in messages.
  static ShaderProgram from_sources(const std::string& vertex_name, const std::string& vertex_source,
                                    const std::string& fragment_name, const std::string& fragment_source,
                                    const std::map<std::string, std::string>& defines = {},
                                    const std::vector<ShaderSource>& preludes = {},
                                    const std::vector<std::string>& feedback = {});
  /// Deletes the program (if any); needs the context it was made in to be current.
  ~ShaderProgram();
  /// Takes over `other`'s program; `other` is left empty (not valid()).
  ShaderProgram(ShaderProgram&& other) noexcept;
  /// Deletes this program, then takes over `other`'s; `other` is left empty.
  ShaderProgram& operator=(ShaderProgram&& other) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  /// The GL program name (0 when empty).
  GLuint id() const { return program_; }
  /// True when this object holds a linked program.
  bool valid() const { return program_ != 0; }
  /// Makes this the current program (glUseProgram).
  void use() const;
  /// The uniform's location, or -1 when the program has no such active uniform.
  GLint uniform(const char* name) const;
  /// The vertex attribute's location, or -1 when the program has no such active attribute.
  GLint attribute(const char* name) const;

 private:
  GLuint program_ = 0;
};

}  // namespace gfxlab
