#pragma once
// Passing an Artifact from a check's child process to the grader through a private directory.
// The grader reads it as untrusted input: sizes and counts are bounded, anything malformed is an error.

#include <filesystem>

#include "module/check.h"

namespace gfxlab {

/// Writes `artifact` into `dir` (values.json and one .f32 file per image, float RGBA, bottom row first).
void write_artifact(const std::filesystem::path& dir, const Artifact& artifact);

/// Reads an artifact written by write_artifact; throws InputError for anything malformed or oversized.
Artifact read_artifact(const std::filesystem::path& dir);

}  // namespace gfxlab
