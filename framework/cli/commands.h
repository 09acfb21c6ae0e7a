#pragma once
// The `gfxlab` command line: list, render, compare, sweep, grade (handed over to gfxlab-grade, which links
// no student code; --update-golden stays here), view, handout.
//
// Exit status: 0 on success, 1 for bad input (a scene, mesh or shader file; the message names it),
// 2 for a usage error (unknown module, option or parameter).

#include <ostream>

namespace gfxlab {

/// Runs the command line with `argc`/`argv`; normal output goes to `out`, messages to `err`.
/// Returns the exit status.
int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace gfxlab
