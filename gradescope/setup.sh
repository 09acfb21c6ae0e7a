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
# which recompiles only the student library and relinks the check runner (gfxlab-check).
# The build directory by its real path, as run_autograder names it: where build/ links into source/,
# the generated headers (glad) then lie inside the source tree, which ccache's base_dir makes relative,
# so the framework units are the ones a build of the same tree elsewhere compiled.
mkdir -p "$ROOT/build"
BUILD="$(cd -P "$ROOT/build" && pwd)"
cmake -S "$SOURCE" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DGFXLAB_IMPL=assignments \
  -DGFXLAB_BUILD_TESTS=OFF -DGFXLAB_BUILD_BENCHMARKS=OFF
cmake --build "$BUILD" --target gfxlab-grade gfxlab-check -j"$(nproc)"

# The grader links no student code; it is copied out of the build directory now, before any
# submission exists, so that no submission's build can touch the binary that scores it.
mkdir -p "$ROOT/grader"
cp "$BUILD/gfxlab-grade" "$ROOT/grader/gfxlab-grade"
chmod 755 "$ROOT/grader" "$ROOT/grader/gfxlab-grade"

# The toolchain, the sandbox and headless GL work: the stubs grade (and fail) without crashing.
GFXLAB_ROOT="$SOURCE" "$ROOT/grader/gfxlab-grade" --runner "$BUILD/gfxlab-check" \
  --student-dir "$SOURCE/assignments" --jobs 2 --out "$BUILD/setup-check" >/dev/null
echo "setup: gfxlab-grade in $ROOT/grader, gfxlab-check built in $ROOT/build; the stubs grade:" \
  "$(grep -m1 '"score"' "$BUILD/setup-check/results.json")"
