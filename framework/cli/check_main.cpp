// gfxlab-check: the check runner. The only binary that holds student code and is run for grading,
// always by the grader (gfxlab-grade), in its sandbox; it holds no judge, no expected value
// (module_api/check.h) and no reference (module_api/ground_truth.h). It runs one check and sends
// the artifact to the grader on file descriptor 3.
//
//   gfxlab-check CHECK-NAME [--given=FILE] [INPUT=VALUE]...
//                                              run one check (inputs: numbers the grader passes; the
//                                              file: what the grader made for it, Check::given)
//   gfxlab-check --probe                       exit 0: the grader's test that the sandbox can run it
#include <fcntl.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "core/paths.h"
#include "grade/artifact_io.h"
#include "grade/check_runner.h"
#include "modules/registry.h"

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--probe") return 0;
  if (argc < 2 || fcntl(3, F_GETFD) < 0) {
    std::cerr << "gfxlab-check: the grader's check runner; run `gfxlab grade` (or gfxlab-grade) instead\n";
    return 2;
  }
  gfxlab::CheckInputs inputs;
  gfxlab::Artifact given;
  const std::string given_option = "--given=";
  for (int i = 2; i < argc; ++i) {
    const std::string assignment = argv[i];
    if (assignment.rfind(given_option, 0) == 0) {
      try {
        const gfxlab::ChildResult made =
            gfxlab::decode_result(gfxlab::read_text_file(assignment.substr(given_option.size())), argv[1]);
        given = made.artifact;
      } catch (const std::exception& e) {
        std::cerr << "gfxlab-check: the grader's input file: " << e.what() << "\n";
        return 2;
      }
      continue;
    }
    const std::size_t eq = assignment.find('=');
    char* end = nullptr;
    const double value = eq == std::string::npos ? 0 : std::strtod(assignment.c_str() + eq + 1, &end);
    if (eq == std::string::npos || end == nullptr || *end != '\0') {
      std::cerr << "gfxlab-check: bad input '" << assignment << "' (expected NAME=NUMBER)\n";
      return 2;
    }
    inputs[assignment.substr(0, eq)] = value;
  }
  return gfxlab::produce_check(gfxlab::module_registry(), argv[1], inputs, given, 3);
}
