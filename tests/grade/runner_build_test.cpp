// The autograder's sandboxed build (grade/runner_build.h): what a failed build shows the student, and
// which of a submission's symbols the build refuses. The build itself, end to end, is run by the
// Gradescope tests (gradescope_test.cpp) on the attack fixtures and the reference solutions.
#include "grade/runner_build.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace gfxlab {
namespace {

const std::string kStudent = "/ag/work/student";
const std::string kKit = "/ag/kit";

TEST(StudentDiagnostics, KeepsTheStudentsOwnDiagnosticsWithRelativePaths) {
  const std::string out = student_diagnostics(
      "/ag/work/student/01_dda_lines/dda.cpp: In function 'void f()':\n"
      "/ag/work/student/01_dda_lines/dda.cpp:4:3: error: 'g' was not declared in this scope\n"
      "    4 |   g();\n"
      "      |   ^\n",
      kStudent, kKit);
  EXPECT_EQ(out,
            "01_dda_lines/dda.cpp: In function 'void f()':\n"
            "01_dda_lines/dda.cpp:4:3: error: 'g' was not declared in this scope\n"
            "    4 |   g();\n"
            "      |   ^\n");
}

TEST(StudentDiagnostics, LeavesOutADiagnosticLocatedOutsideTheStudentsFilesWithTheLinesItQuotes) {
  const std::string out = student_diagnostics(
      "In file included from /ag/work/student/01_dda_lines/dda.cpp:4:\n"
      "/etc/shadow:1:5: error: 'root' does not name a type\n"
      "    1 | root:$y$j9T$secret:19000:0:99999:7:::\n"
      "      | ^~~~\n"
      "/ag/kit/include/contracts/dda_lines.h:22:6: note: declared here\n"
      "/ag/kit/link/libgfxlab_modules.a:1:1: error: stray '\\177' in program\n"
      "    1 | !<arch> reference bytes\n"
      "/usr/include/c++/12/bits/stl_vector.h:10:2: note: candidate\n",
      kStudent, kKit);
  EXPECT_EQ(out.find("secret"), std::string::npos) << out;
  EXPECT_EQ(out.find("shadow"), std::string::npos) << out;
  EXPECT_EQ(out.find("reference bytes"), std::string::npos) << out;
  EXPECT_EQ(out.find("/ag/"), std::string::npos) << "no host path: " << out;
  EXPECT_NE(out.find("In file included from 01_dda_lines/dda.cpp:4:"), std::string::npos) << out;
  EXPECT_NE(out.find("framework/contracts/dda_lines.h:22:6: note"), std::string::npos) << out;
  EXPECT_NE(out.find("/usr/include/c++/12/bits/stl_vector.h"), std::string::npos) << out;
}

TEST(ForbiddenUses, APlainAWeakAndAWeaklyDefinedUseAreRefusedAndOthersAreNot) {
  const std::string diffuse =
      "_ZN6gfxlab7shading17reference_diffuseEN3glm3vecILi3EdLNS1_9qualifierE0EEES4_S4_S4_";
  const std::string clip =
      "_ZN6gfxlab13clip_to_planeERKSt6vectorINS_10ClipVertexESaIS1_EEN3glm3vecILi4EfLNS6_9qualifierE0EEENS_"
      "12CrossingRuleE";
  const std::string nm =
      "/b/obj/05_shading/reflection.cpp.o:                 w " + diffuse + "\n" +
      "/b/obj/03_barycentrics/clipping.cpp.o:                 U " + clip + "\n" +
      "/b/obj/03_barycentrics/clipping.cpp.o:0000000000000000 W " + clip + "\n" +
      "/b/obj/01_dda_lines/dda.cpp.o:                 U _ZN6gfxlab11Framebuffer10drop_writeEii\n" +
      "/b/obj/01_dda_lines/dda.cpp.o:0000000000000000 T " + diffuse + "\n";
  const std::vector<std::string> uses = forbidden_uses(nm, {diffuse, clip}, "/b/obj");
  ASSERT_EQ(uses.size(), 3u);
  EXPECT_EQ(uses[0],
            "03_barycentrics/clipping.cpp: uses gfxlab::clip_to_plane(std::vector<gfxlab::ClipVertex, "
            "std::allocator<gfxlab::ClipVertex> > const&, glm::vec<4, float, (glm::qualifier)0>, "
            "gfxlab::CrossingRule)");
  EXPECT_NE(uses[1].find("(through a weak symbol)"), std::string::npos) << uses[1];
  EXPECT_EQ(uses[2].rfind("05_shading/reflection.cpp: uses gfxlab::shading::reference_diffuse(", 0), 0u)
      << uses[2];
  EXPECT_NE(uses[2].find("(through a weak symbol)"), std::string::npos) << uses[2];
}

}  // namespace
}  // namespace gfxlab
