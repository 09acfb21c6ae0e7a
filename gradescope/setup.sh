#!/usr/bin/env bash
# Gradescope: runs once, when the autograder image is built, with the instructor's zip unpacked at
# /autograder/source. Installs gfxlab's Debian packages, builds the grader and the framework (against
# the stubs in assignments/) in /autograder/build, and makes the build kit (/autograder/kit) that each
# submission's own files are compiled with, inside the sandbox (grade/runner_build.h).
# GFXLAB_AUTOGRADER_ROOT (default /autograder) moves everything, for tests.
set -euo pipefail

ROOT="${GFXLAB_AUTOGRADER_ROOT:-/autograder}"
SOURCE="$ROOT/source"

bash "$SOURCE/scripts/install-deps.sh"

# The framework, the grader and the stubs' runner, built once (Release; tests and benchmarks off), and
# from them the build kit each submission is compiled with, in the sandbox (cmake/CheckKit.cmake).
# The build directory by its real path, as run_autograder names it: where build/ links into source/,
# the generated headers (glad) then lie inside the source tree, which ccache's base_dir makes relative,
# so the framework units are the ones a build of the same tree elsewhere compiled.
mkdir -p "$ROOT/build" "$ROOT/work"
BUILD="$(cd -P "$ROOT/build" && pwd)"
STUDENT="$(cd -P "$ROOT/work" && pwd)/student"  # where run_autograder lays each submission
cmake -S "$SOURCE" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DGFXLAB_IMPL=assignments \
  -DGFXLAB_BUILD_TESTS=OFF -DGFXLAB_BUILD_BENCHMARKS=OFF -DGFXLAB_KIT_STUDENT_DIR="$STUDENT"
cmake --build "$BUILD" --target gfxlab-grade gfxlab-check-kit -j"$(nproc)"

# The grader links no student code; it and the kit are copied out of the build directory now, before
# any submission exists, so that no submission's build can touch the binary that scores it or what
# the next submission is compiled with.
rm -rf "$ROOT/grader" "$ROOT/kit"
mkdir -p "$ROOT/grader"
cp "$BUILD/gfxlab-grade" "$ROOT/grader/gfxlab-grade"
cp -R "$BUILD/check-kit" "$ROOT/kit"
chmod 755 "$ROOT/grader" "$ROOT/grader/gfxlab-grade"
chmod -R u=rwX,go=rX "$ROOT/kit"

# The toolchain, the sandboxed build and headless GL work: the stubs, laid out as run_autograder lays
# a submission, build in the sandbox (nothing to compile: every file is the kit's prebuilt one) and
# grade (and fail) without crashing.
rm -rf "$STUDENT"
mkdir -p "$STUDENT"
cp -R "$SOURCE/assignments/." "$STUDENT/"
"$ROOT/grader/gfxlab-grade" build --kit "$ROOT/kit" --student-dir "$STUDENT" --out "$BUILD/setup-runner" >/dev/null
GFXLAB_ROOT="$SOURCE" "$ROOT/grader/gfxlab-grade" --runner "$BUILD/setup-runner/gfxlab-check" \
  --student-dir "$STUDENT" --jobs 2 --out "$BUILD/setup-check" >/dev/null
echo "setup: gfxlab-grade in $ROOT/grader, the build kit in $ROOT/kit; the stubs grade:" \
  "$(grep -m1 '"score"' "$BUILD/setup-check/results.json")"
