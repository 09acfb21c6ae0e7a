#!/usr/bin/env bash
# Gradescope: runs once, when the autograder image is built, with the instructor's zip unpacked at
# /autograder/source. Installs gfxlab's Debian packages and pre-builds the framework (against the
# stubs in assignments/) in /autograder/build, so each submission only compiles its own files.
# GFXLAB_AUTOGRADER_ROOT (default /autograder) moves everything, for tests.
set -euo pipefail

ROOT="${GFXLAB_AUTOGRADER_ROOT:-/autograder}"
SOURCE="$ROOT/source"

bash "$SOURCE/scripts/install-deps.sh"

# The same configuration run_autograder uses, except GFXLAB_IMPL: it points that at the submission,
# which recompiles only the student library and relinks gfxlab.
cmake -S "$SOURCE" -B "$ROOT/build" -DCMAKE_BUILD_TYPE=Release -DGFXLAB_IMPL=assignments \
  -DGFXLAB_BUILD_TESTS=OFF -DGFXLAB_BUILD_BENCHMARKS=OFF
cmake --build "$ROOT/build" --target gfxlab -j"$(nproc)"

# The toolchain and headless GL work: the stubs build grades (and fails) without crashing.
"$ROOT/build/gfxlab" list >/dev/null
GFXLAB_ROOT="$SOURCE" "$ROOT/build/gfxlab" grade --jobs 2 --out "$ROOT/build/setup-check" >/dev/null
echo "setup: gfxlab built in $ROOT/build; the stubs grade: $(grep -m1 '"score"' "$ROOT/build/setup-check/results.json")"
