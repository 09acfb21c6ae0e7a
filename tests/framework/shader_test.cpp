#include "gl/shader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>

#include "core/errors.h"
#include "gl/context.h"
#include "support/build_paths.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;

const char* const kVertex = R"(#version 330 core
layout(location = 0) in vec2 position;
void main() { gl_Position = vec4(position, 0.0, 1.0); }
)";

const char* const kFragment = R"(#version 330 core
out vec4 color;
void main() { color = vec4(1.0); }
)";

// Line 5 has the error (an undeclared identifier).
const char* const kBrokenFragment = R"(#version 330 core
// a comment on line 2
out vec4 color;
void main() {
  color = vec4(not_declared);
}
)";

// Compiles only when the defines reach it; with them the error sits on line 7.
const char* const kVariantFragment = R"(#version 330 core
out vec4 color;
void main() {
#ifdef USE_TINT
  color = vec4(TINT, 1.0);
#ifdef BREAK_ON_LINE_7
  color = missing_on_line_7;
#endif
#else
  this does not compile without USE_TINT;
#endif
}
)";

fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(testing::test_tmp()) / "shader_test";
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ShaderError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected ShaderError";
  return "";
}

TEST(ShaderLog, FormatsMesaLogs) {
  const std::string log =
      "0:12(5): error: syntax error, unexpected IDENTIFIER, expecting ',' or ';'\n"
      "0:20(13): warning: `x' used uninitialized\n";
  EXPECT_EQ(format_shader_log("lines.frag", log),
            "lines.frag:12: error: syntax error, unexpected IDENTIFIER, expecting ',' or ';'\n"
            "lines.frag:20: warning: `x' used uninitialized");
}

TEST(ShaderLog, FormatsNvidiaAndAmdLogs) {
  EXPECT_EQ(format_shader_log("lines.frag",
                              "0(12) : error C0000: syntax error, unexpected identifier at token \"x\"\n"),
            "lines.frag:12: error C0000: syntax error, unexpected identifier at token \"x\"");
  EXPECT_EQ(format_shader_log("a.vert", "ERROR: 0:7: 'foo' : undeclared identifier\n"),
            "a.vert:7: error: 'foo' : undeclared identifier");
}

TEST(ShaderLog, KeepsLinesItCannotParseAndDropsBlankOnes) {
  EXPECT_EQ(format_shader_log("a.frag", "\nsomething odd happened\r\n\n"), "a.frag: something odd happened");
  EXPECT_EQ(format_shader_log("a.frag", ""), "");
}

class ShaderProgramTest : public ::testing::Test {
 protected:
  std::unique_ptr<GlContext> context_ = create_headless_context();
};

TEST_F(ShaderProgramTest, CompilesAndLinksFromFiles) {
  const ShaderProgram program =
      ShaderProgram::from_files(write_temp("ok.vert", kVertex), write_temp("ok.frag", kFragment));
  EXPECT_TRUE(program.valid());
  EXPECT_EQ(program.attribute("position"), 0);
  EXPECT_EQ(program.attribute("no_such_input"), -1);
  EXPECT_EQ(program.uniform("no_such_uniform"), -1);
  program.use();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(ShaderProgramTest, ACompileErrorNamesTheFileAndLine) {
  const fs::path vertex = write_temp("ok.vert", kVertex);
  const fs::path broken = write_temp("broken.frag", kBrokenFragment);
  const std::string what = error_of([&] { ShaderProgram::from_files(vertex, broken); });
  EXPECT_EQ(what.rfind(broken.string() + ":5: ", 0), 0u) << what;
  EXPECT_NE(what.find("not_declared"), std::string::npos) << what;
}

TEST_F(ShaderProgramTest, ErrorsInBothStagesAreAllReported) {
  const std::string what =
      error_of([] { ShaderProgram::from_sources("bad.vert", kBrokenFragment, "bad.frag", kBrokenFragment); });
  EXPECT_NE(what.find("bad.vert:5: "), std::string::npos) << what;
  EXPECT_NE(what.find("bad.frag:5: "), std::string::npos) << what;
}

TEST_F(ShaderProgramTest, APreludeGoesIntoBothStagesAndItsErrorsNameItsOwnFileAndLine) {
  // Both stages call the prelude's function; each stage's own error keeps its file and line.
  const fs::path vertex = write_temp("prelude.vert", R"(#version 330 core
layout(location = 0) in vec2 position;
void main() { gl_Position = vec4(half_of(vec3(position, 0.0)), 1.0); }
)");
  const fs::path fragment = write_temp("prelude.frag", R"(#version 330 core
out vec4 color;
void main() { color = vec4(half_of(TINT), 1.0); }
)");
  const fs::path prelude =
      write_temp("lighting.glsl", "// the shared model\nvec3 half_of(vec3 c) { return 0.5 * c; }\n");
  const ShaderProgram program =
      ShaderProgram::from_files(vertex, fragment, {{"TINT", "vec3(1.0)"}}, {prelude});
  EXPECT_TRUE(program.valid());
  EXPECT_THROW(ShaderProgram::from_files(vertex, fragment, {{"TINT", "vec3(1.0)"}}), ShaderError)
      << "without the prelude half_of is undeclared";

  const fs::path broken =
      write_temp("broken.glsl", "vec3 half_of(vec3 c) {\n  return 0.5 * not_declared;\n}\n");
  const std::string what = error_of([&] {
    ShaderProgram::from_files(vertex, fragment, {{"TINT", "vec3(1.0)"}}, {broken});
  });
  EXPECT_NE(what.find(broken.string() + ":2: "), std::string::npos) << what;
  EXPECT_EQ(what.find(vertex.string() + ":"), std::string::npos) << "the error is the prelude's: " << what;

  const fs::path wrong_stage = write_temp("wrong.frag", R"(#version 330 core
out vec4 color;
void main() { color = vec4(half_of(TINT), missing_on_line_3); }
)");
  const std::string stage_error = error_of([&] {
    ShaderProgram::from_files(vertex, wrong_stage, {{"TINT", "vec3(1.0)"}}, {prelude});
  });
  EXPECT_EQ(stage_error.rfind(wrong_stage.string() + ":3: ", 0), 0u) << stage_error;
}

TEST_F(ShaderProgramTest, DefinesMakeVariantsAndKeepLineNumbers) {
  const fs::path vertex = write_temp("ok.vert", kVertex);
  const fs::path variant = write_temp("variant.frag", kVariantFragment);
  // Without the define the variant's #else branch (line 10) is compiled and fails there.
  std::string what = error_of([&] { ShaderProgram::from_files(vertex, variant); });
  EXPECT_EQ(what.rfind(variant.string() + ":10: ", 0), 0u) << what;

  const ShaderProgram program =
      ShaderProgram::from_files(vertex, variant, {{"USE_TINT", ""}, {"TINT", "vec3(0.5, 0.25, 1.0)"}});
  EXPECT_TRUE(program.valid());

  what = error_of([&] {
    ShaderProgram::from_files(vertex, variant,
                              {{"USE_TINT", "1"}, {"TINT", "vec3(1.0)"}, {"BREAK_ON_LINE_7", "1"}});
  });
  EXPECT_EQ(what.rfind(variant.string() + ":7: ", 0), 0u) << what;
}

TEST_F(ShaderProgramTest, BadDefineNamesAreRejected) {
  EXPECT_THROW(ShaderProgram::from_sources("a.vert", kVertex, "a.frag", kFragment, {{"1BAD", "1"}}),
               ShaderError);
  EXPECT_THROW(ShaderProgram::from_sources("a.vert", kVertex, "a.frag", kFragment, {{"OK", "1\n#error"}}),
               ShaderError);
}

TEST_F(ShaderProgramTest, ALinkErrorNamesBothFiles) {
  const char* const vertex_vec3 = R"(#version 330 core
layout(location = 0) in vec2 position;
out vec3 v_color;
void main() { v_color = vec3(position, 0.0); gl_Position = vec4(position, 0.0, 1.0); }
)";
  const char* const fragment_vec4 = R"(#version 330 core
in vec4 v_color;
out vec4 color;
void main() { color = v_color; }
)";
  const std::string what =
      error_of([&] { ShaderProgram::from_sources("color.vert", vertex_vec3, "color.frag", fragment_vec4); });
  EXPECT_EQ(what.rfind("color.vert + color.frag: link: ", 0), 0u) << what;
  EXPECT_NE(what.find("v_color"), std::string::npos) << what;
}

TEST_F(ShaderProgramTest, AMissingFileGivesAnInputErrorNamingIt) {
  const fs::path vertex = write_temp("ok.vert", kVertex);
  try {
    ShaderProgram::from_files(vertex, "shaders/does_not_exist.frag");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does_not_exist.frag"), std::string::npos) << e.what();
  }
}

TEST_F(ShaderProgramTest, MovingHandsOverTheProgramAndDeletesItOnce) {
  ShaderProgram first = ShaderProgram::from_sources("a.vert", kVertex, "a.frag", kFragment);
  const GLuint id = first.id();
  ASSERT_NE(id, 0u);
  ShaderProgram second(std::move(first));
  EXPECT_FALSE(first.valid());  // NOLINT(bugprone-use-after-move): moved-from state is part of the contract
  EXPECT_EQ(second.id(), id);

  ShaderProgram third;
  third = std::move(second);
  EXPECT_FALSE(second.valid());  // NOLINT(bugprone-use-after-move)
  EXPECT_EQ(third.id(), id);
  EXPECT_EQ(glIsProgram(id), GL_TRUE);

  third = ShaderProgram();  // deletes the program
  EXPECT_EQ(glIsProgram(id), GL_FALSE);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
}  // namespace gfxlab
