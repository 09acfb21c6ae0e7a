// gfxlab: the command-line tool. See framework/cli/commands.h.
#include <iostream>

#include "cli/commands.h"

int main(int argc, char** argv) {
  return gfxlab::run_cli(argc, argv, std::cout, std::cerr);
}
