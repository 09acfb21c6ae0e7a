// gfxlab-check: the check runner. The only binary that holds student code and is run for grading,
// always by the grader (gfxlab-grade), in its sandbox; it holds no judge and no expected value
// (module_api/check.h). It runs one check and sends the artifact to the grader on file descriptor 3.
//
//   gfxlab-check CHECK-NAME [INPUT=VALUE]...   run one check (inputs: numbers the grader passes)
//   gfxlab-check --probe                       exit 0: the grader's test that the sandbox can run it
#include <fcntl.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "grade/check_runner.h"
#include "modules/registry.h"

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--probe") return 0;
  if (argc < 2 || fcntl(3, F_GETFD) < 0) {
    std::cerr << "gfxlab-check: the grader's check runner; run `gfxlab grade` (or gfxlab-grade) instead\n";
    return 2;
  }
  gfxlab::CheckInputs inputs;
  for (int i = 2; i < argc; ++i) {
    const std::string assignment = argv[i];
    const std::size_t eq = assignment.find('=');
    char* end = nullptr;
    const double value = eq == std::string::npos ? 0 : std::strtod(assignment.c_str() + eq + 1, &end);
    if (eq == std::string::npos || end == nullptr || *end != '\0') {
      std::cerr << "gfxlab-check: bad input '" << assignment << "' (expected NAME=NUMBER)\n";
      return 2;
    }
    inputs[assignment.substr(0, eq)] = value;
  }
  return gfxlab::produce_check(gfxlab::module_registry(), argv[1], inputs, 3);
}
