#!/usr/bin/env bash
# README command 2: the whole test suite. Installs what is missing, checks formatting, then
#   1. builds the student stubs (GFXLAB_IMPL=assignments) and runs their module checks, which must
#      fail cleanly: failures, but no crash, hang or sanitizer report;
#   2. builds with AddressSanitizer + UndefinedBehaviorSanitizer and runs every test;
#   3. runs the window tests under a virtual X server (xvfb-run);
#   4. builds the reference solutions (Release, warnings as errors) and runs every test with ctest.
# Exits non-zero when anything fails.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"

bash scripts/install-deps.sh

step() { printf '\n==== %s ====\n' "$*"; }

step "format: every C++ file as .clang-format says"
git ls-files '*.cpp' '*.h' | xargs clang-format --dry-run --Werror
echo "ok: formatted"

step "student stubs (assignments): build, checks must fail cleanly"
cmake -S . -B build-assignments -DCMAKE_BUILD_TYPE=Release -DGFXLAB_IMPL=assignments -DGFXLAB_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-assignments -j"$jobs"
set +e
./build-assignments/tests/gfxlab_tests --gtest_filter='DdaLines*:Triangles*:Barycentrics*:Zbuffer*:Shading*:Texturing*:ShadowMaps*:Keyframing*' --gtest_brief=1 >build-assignments/stub-checks.log 2>&1
status=$?
set -e
tail -n 3 build-assignments/stub-checks.log
if [ "$status" -ne 1 ]; then
  echo "FAIL: the stub build's module checks (01-08) should fail cleanly (exit 1), got exit $status" >&2
  exit 1
fi
echo "ok: stub checks failed cleanly, as they should before the student's work"

step "sanitizers (ASan + UBSan): build and run every test"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGFXLAB_SANITIZE=ON -DGFXLAB_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-asan -j"$jobs"
(cd build-asan && ctest --output-on-failure -j"$jobs")

step "window tests under xvfb-run"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DGFXLAB_IMPL=solutions >/dev/null
cmake --build build -j"$jobs"
xvfb-run -a -s "-screen 0 1280x1024x24" ./build/tests/gfxlab_framework_tests --gtest_filter='*Window*'
xvfb-run -a -s "-screen 0 1920x1080x24" ./build/tests/gfxlab_tests --gtest_filter='Viewer*'

step "reference solutions: every test"
cd build
ctest --output-on-failure -j"$jobs"
