#pragma once
// Passing an Artifact from a check's child process to the grader: one byte stream, written to a pipe
// (file descriptor 3 in the child) and read by the grader as untrusted input.
//
// The stream is a text header, "GFXLAB-ARTIFACT 1\n", one JSON line naming the check, its values and its
// images (name, width, height), then each image's float RGBA pixels, bottom row first. The grader
// accepts it only when every part is there and well formed: the check it names is the one it ran,
// names are plain, counts and sizes are bounded, values are finite numbers, and the pixel bytes are
// exactly as many as the header says. A child that failed sends "GFXLAB-ERROR 1\n" and its message.

#include <string>

#include "module_api/check.h"

namespace gfxlab {

/// The stream for `artifact` of the check named `check`.
std::string encode_artifact(const std::string& check, const Artifact& artifact);

/// The stream that reports a failure of the code under test (`message`, up to 2000 bytes).
std::string encode_error(const std::string& message);

/// What a child sent: an artifact, or the message of an error it reported.
struct ChildResult {
  bool is_error = false;
  std::string error;  ///< is_error: the message
  Artifact artifact;  ///< otherwise
};

/// Reads the stream a child sent for the check named `check`; throws InputError saying what is wrong
/// for anything missing, partial, malformed, oversized or for another check.
ChildResult decode_result(const std::string& bytes, const std::string& check);

}  // namespace gfxlab
