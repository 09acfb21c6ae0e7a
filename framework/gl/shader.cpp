#include "gl/shader.h"

#include <cctype>
#include <iomanip>
#include <regex>
#include <sstream>
#include <utility>

#include "core/paths.h"

namespace gfxlab {

std::string glsl_float(double value) {
  std::ostringstream out;
  out << std::scientific << std::setprecision(9) << value;
  return out.str();
}

namespace {

bool is_identifier(const std::string& name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

/// Prelude i's lines are numbered from (i + 1) * kPreludeLines + 1, so a message's line number alone
/// says whose line it is (Mesa does not report `#line`'s source-string number for every message).
constexpr int kPreludeLines = 100000;

/// Inserts `#define NAME VALUE` lines right after the #version line, then each prelude (its lines
/// numbered as kPreludeLines says), then a `#line` so the compiler still reports the file's own line
/// numbers. Without a #version line they go first.
std::string assemble_stage(const std::string& name, const std::string& source,
                           const std::map<std::string, std::string>& defines,
                           const std::vector<ShaderSource>& preludes) {
  if (defines.empty() && preludes.empty()) return source;
  std::string block;
  for (const auto& [define, value] : defines) {
    if (!is_identifier(define)) throw ShaderError(name + ": bad define name '" + define + "'");
    if (value.find_first_of("\r\n") != std::string::npos)
      throw ShaderError(name + ": the value of define " + define + " spans lines");
    block += "#define " + define + (value.empty() ? "" : " " + value) + "\n";
  }
  for (std::size_t i = 0; i < preludes.size(); ++i) {
    block += "#line " + std::to_string(static_cast<int>(i + 1) * kPreludeLines + 1) + "\n" + preludes[i].text;
    if (!preludes[i].text.empty() && preludes[i].text.back() != '\n') block += "\n";
  }

  // Find the #version line: the first line whose first non-blank text is "#version".
  std::size_t line_start = 0;
  int line_number = 1;
  while (line_start < source.size()) {
    const std::size_t text = source.find_first_not_of(" \t", line_start);
    const std::size_t line_end = source.find('\n', line_start);
    if (text != std::string::npos && source.compare(text, 8, "#version") == 0) {
      const std::size_t after = line_end == std::string::npos ? source.size() : line_end + 1;
      std::string head = source.substr(0, after);
      if (line_end == std::string::npos) head += "\n";
      // GLSL 3.30 and later: the line after `#line N` is line N.
      return head + block + "#line " + std::to_string(line_number + 1) + "\n" + source.substr(after);
    }
    if (line_end == std::string::npos) break;
    line_start = line_end + 1;
    ++line_number;
  }
  return block + "#line 1\n" + source;
}

/// Compiles one shader stage; on failure returns 0 and appends the formatted log to `errors`.
GLuint compile_stage(GLenum stage, const std::vector<std::string>& names, const std::string& source,
                     std::string& errors) {
  const std::string& name = names.front();
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  const auto length = static_cast<GLint>(source.size());
  glShaderSource(shader, 1, &text, &length);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;

  GLint log_length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &log_length);
  std::string log(static_cast<std::size_t>(log_length > 0 ? log_length : 0), '\0');
  if (log_length > 0) glGetShaderInfoLog(shader, log_length, nullptr, log.data());
  glDeleteShader(shader);
  std::string formatted = format_shader_log(names, log.c_str());
  if (formatted.empty()) formatted = name + ": compile failed (the driver gave no log)";
  if (!errors.empty()) errors += "\n";
  errors += formatted;
  return 0;
}

std::string program_log(GLuint program) {
  GLint log_length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &log_length);
  std::string log(static_cast<std::size_t>(log_length > 0 ? log_length : 0), '\0');
  if (log_length > 0) glGetProgramInfoLog(program, log_length, nullptr, log.data());
  return log.c_str();
}

std::string trim(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const std::size_t last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

std::string format_shader_log(const std::string& file, const std::string& info_log) {
  return format_shader_log(std::vector<std::string>{file}, info_log);
}

std::string format_shader_log(const std::vector<std::string>& files, const std::string& info_log) {
  // Mesa:          0:12(5): error: syntax error, unexpected ...
  static const std::regex mesa(R"(^(\d+):(\d+)\(\d+\)\s*:\s*(.*)$)");
  // NVIDIA:        0(12) : error C0000: syntax error, unexpected ...
  static const std::regex nvidia(R"(^(\d+)\((\d+)\)\s*:\s*(.*)$)");
  // AMD, Intel, Apple:  ERROR: 0:12: 'x' : undeclared identifier
  static const std::regex amd(R"(^(ERROR|WARNING|INFO):\s*(\d+):(\d+)\s*:\s*(.*)$)", std::regex::icase);
  // "12" -> "main.frag:12", "100003" -> "lighting.glsl:3" (kPreludeLines).
  const auto where = [&](const std::string& line_text) {
    const long line = line_text.size() < 10 ? std::stol(line_text) : 0;
    const std::size_t i = static_cast<std::size_t>(line / kPreludeLines);
    if (i == 0 || i >= files.size()) return files.front() + ":" + line_text;
    return files[i] + ":" + std::to_string(line % kPreludeLines);
  };
  const std::string& file = files.front();

  std::ostringstream out;
  bool first = true;
  std::istringstream lines(info_log);
  std::string raw;
  while (std::getline(lines, raw)) {
    const std::string line = trim(raw);
    if (line.empty()) continue;
    std::smatch m;
    std::string formatted;
    if (std::regex_match(line, m, mesa) || std::regex_match(line, m, nvidia)) {
      formatted = where(m[2].str()) + ": " + m[3].str();
    } else if (std::regex_match(line, m, amd)) {
      formatted = where(m[3].str()) + ": " + lower(m[1].str()) + ": " + m[4].str();
    } else {
      formatted = file + ": " + line;
    }
    if (!first) out << '\n';
    out << formatted;
    first = false;
  }
  return out.str();
}

ShaderProgram ShaderProgram::from_files(const std::filesystem::path& vertex,
                                        const std::filesystem::path& fragment,
                                        const std::map<std::string, std::string>& defines,
                                        const std::vector<std::filesystem::path>& preludes,
                                        const std::vector<std::string>& feedback) {
  const std::string vertex_source = read_text_file(resolve_path(vertex));
  const std::string fragment_source = read_text_file(resolve_path(fragment));
  std::vector<ShaderSource> prelude_sources;
  for (const std::filesystem::path& prelude : preludes)
    prelude_sources.push_back({prelude.string(), read_text_file(resolve_path(prelude))});
  return from_sources(vertex.string(), vertex_source, fragment.string(), fragment_source, defines,
                      prelude_sources, feedback);
}

ShaderProgram ShaderProgram::from_sources(const std::string& vertex_name, const std::string& vertex_source,
                                          const std::string& fragment_name,
                                          const std::string& fragment_source,
                                          const std::map<std::string, std::string>& defines,
                                          const std::vector<ShaderSource>& preludes,
                                          const std::vector<std::string>& feedback) {
  const std::string vertex_text = assemble_stage(vertex_name, vertex_source, defines, preludes);
  const std::string fragment_text = assemble_stage(fragment_name, fragment_source, defines, preludes);
  std::vector<std::string> vertex_files{vertex_name}, fragment_files{fragment_name};
  for (const ShaderSource& prelude : preludes) {
    vertex_files.push_back(prelude.name);
    fragment_files.push_back(prelude.name);
  }

  // Both stages are compiled before giving up, so one run shows every error.
  std::string errors;
  const GLuint vertex_shader = compile_stage(GL_VERTEX_SHADER, vertex_files, vertex_text, errors);
  const GLuint fragment_shader = compile_stage(GL_FRAGMENT_SHADER, fragment_files, fragment_text, errors);
  if (!errors.empty()) {
    glDeleteShader(vertex_shader);
    glDeleteShader(fragment_shader);
    throw ShaderError(errors);
  }

  ShaderProgram result;
  result.program_ = glCreateProgram();
  glAttachShader(result.program_, vertex_shader);
  glAttachShader(result.program_, fragment_shader);
  if (!feedback.empty()) {
    std::vector<const char*> names;
    for (const std::string& name : feedback) names.push_back(name.c_str());
    glTransformFeedbackVaryings(result.program_, static_cast<GLsizei>(names.size()), names.data(),
                                GL_INTERLEAVED_ATTRIBS);
  }
  glLinkProgram(result.program_);
  glDetachShader(result.program_, vertex_shader);
  glDetachShader(result.program_, fragment_shader);
  glDeleteShader(vertex_shader);
  glDeleteShader(fragment_shader);

  GLint ok = GL_FALSE;
  glGetProgramiv(result.program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string prefix = vertex_name + " + " + fragment_name + ": link: ";
    std::string message;
    std::istringstream lines(program_log(result.program_));
    std::string line;
    while (std::getline(lines, line)) {
      line = trim(line);
      if (line.empty()) continue;
      if (!message.empty()) message += "\n";
      message += prefix + line;
    }
    if (message.empty()) message = prefix + "failed (the driver gave no log)";
    throw ShaderError(message);  // `result` deletes the program
  }
  return result;
}

ShaderProgram::~ShaderProgram() {
  if (program_ != 0) glDeleteProgram(program_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept : program_(std::exchange(other.program_, 0)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
  if (this != &other) {
    if (program_ != 0) glDeleteProgram(program_);
    program_ = std::exchange(other.program_, 0);
  }
  return *this;
}

void ShaderProgram::use() const {
  glUseProgram(program_);
}

GLint ShaderProgram::uniform(const char* name) const {
  return glGetUniformLocation(program_, name);
}

GLint ShaderProgram::attribute(const char* name) const {
  return glGetAttribLocation(program_, name);
}

}  // namespace gfxlab
