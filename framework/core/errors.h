#pragma once
// The two kinds of failure the command line tells apart (exit status 1 and 2).

#include <stdexcept>
#include <string>

namespace gfxlab {

/// Bad input: a malformed or missing scene, mesh, image or shader file, or a value out of range.
/// The message always names the input (a file, and where possible the JSON path or line).
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The command line itself was wrong: unknown module, unknown parameter, bad option value.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gfxlab
