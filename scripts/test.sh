#!/usr/bin/env bash
# README command 2: the whole test suite. Installs what is missing, checks formatting, then
#   1. builds what a user runs (build/: the reference solutions, Release, GCC, warnings as errors, with
#      the benchmarks) and grades it: every check must score full marks;
#   2. builds the tests with clang, AddressSanitizer and UndefinedBehaviorSanitizer (build-asan/), and
#      the same tests linked with the student stubs (gfxlab_stub_tests, sharing every other object);
#   3. runs every test once, there (the handout's and the Gradescope tests' fresh Release builds reuse
#      what step 1 compiled, through ccache);
#   4. runs the stubs' module checks, which must fail cleanly: failures, but no crash or hang;
#   5. runs the window tests under a virtual X server (xvfb-run);
#   6. checks that the tests left the source tree as it was (git status is clean);
# and prints each step's wall time and what ccache reused (scripts/install-deps.sh installs it; a second
# run on the same machine reuses what the first compiled, and so does the handout's fresh build).
# Exits non-zero when anything fails.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"

bash scripts/install-deps.sh

# This run's compiler-cache hits and misses, printed at the end (ccache's own counters are machine-wide).
ccache_log="$(mktemp)"
export CCACHE_STATSLOG="$ccache_log"

# Each step's wall time, printed as a table when the run ends (also when it fails).
step_names=() step_seconds=() step_started=$SECONDS
step() {
  finish_step
  step_names+=("$*")
  step_started=$SECONDS
  printf '\n==== %s ====\n' "$*"
}
finish_step() {
  [ ${#step_names[@]} -gt ${#step_seconds[@]} ] && step_seconds+=($((SECONDS - step_started)))
  return 0
}
print_times() {
  finish_step
  printf '\n==== wall time per step ====\n'
  for i in "${!step_names[@]}"; do printf '%6d s  %s\n' "${step_seconds[$i]}" "${step_names[$i]}"; done
  printf '%6d s  in all\n' "$SECONDS"
  if command -v ccache >/dev/null 2>&1 && [ -s "$ccache_log" ]; then
    printf '\n==== ccache, this run ====\n'
    ccache --show-log-stats 2>/dev/null | grep -E 'Hits|Misses|calls' || true
  fi
  rm -f "$ccache_log"
}
trap print_times EXIT

step "format: every C++ file as .clang-format says"
git ls-files '*.cpp' '*.h' | xargs clang-format --dry-run --Werror
echo "ok: formatted"

step "main job: reference solutions, Release (GCC, warnings as errors): tools, grader, runner, benchmarks"
# The tests are built once, in the sanitizer tree below. This tree holds what a user runs, and the few
# tests whose full workload is too slow under the sanitizers (gfxlab_full_size_tests).
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DGFXLAB_IMPL=solutions -DGFXLAB_BUILD_TESTS=ON >/dev/null
cmake --build build -j"$jobs" --target gfxlab gfxlab_benchmarks gfxlab_full_size_tests

step "main job: grade the reference solutions (every check, sandboxed, full marks)"
./build/gfxlab grade --jobs "$jobs" --out build/grade >build/grade.log 2>&1 || { cat build/grade.log; exit 1; }
tail -n 2 build/grade.log
python3 - build/grade/results.json <<'PY'
import json, sys
results = json.load(open(sys.argv[1]))
got, of = results["score"], sum(t["max_score"] for t in results["tests"])
if got != of:
    sys.exit(f"FAIL: the reference solutions scored {got} of {of}")
# What the sanitizer build's Grader.ReferenceSolutions... test holds for the CPU checks only, for all.
per_module = {}
for t in results["tests"]:
    per_module[t["number"].split(".")[0]] = per_module.get(t["number"].split(".")[0], 0) + t["max_score"]
    if t["name"].endswith("(cpu)") and t["extra_data"].get("error") != 0:
        sys.exit(f"FAIL: {t['name']}: the reference's CPU image is not its golden bit for bit")
off = {m: p for m, p in per_module.items() if p != 100}
if off:
    sys.exit(f"FAIL: modules whose checks do not sum to 100 points: {off}")
print(f"ok: the reference solutions score {got:g} of {of:g}; CPU images bit for bit; 100 points a module")
PY

step "full-size workloads (Release): the tests the sanitizer build runs smaller"
./build/tests/gfxlab_full_size_tests --gtest_brief=1

step "sanitizers (clang, ASan + UBSan, warnings as errors): build the tests and the stubs' test binary"
# A second compiler for a second set of warnings, and clang compiles these units about twice as fast
# as GCC at the same -O1 (docs/DESIGN.md, "Builds and CI").
cmake -S . -B build-asan -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DGFXLAB_SANITIZE=ON -DGFXLAB_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-asan -j"$jobs" --target all gfxlab_stub_tests

step "every test, under the sanitizers (the handout and Gradescope builds reuse the Release objects)"
(cd build-asan && UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" ctest --output-on-failure -j"$jobs")

step "each module's share of CI, against its budget (scripts/ci-budget.py)"
./build/gfxlab list >build/module-list.txt
python3 scripts/ci-budget.py build/module-list.txt build-asan/Testing/Temporary/LastTest.log build/grade/results.json

step "student stubs (assignments): the module checks must fail cleanly"
# Every registered module's suites, found through the registry (`gfxlab list`: "01  dda_lines  ..."):
# a module's tests are named after its slug in CamelCase (DdaLines*, RayTracing*).
module_suites="$(./build-asan/gfxlab list | awk '/^[0-9]+  [a-z_0-9]+  /{print $2}' |
  sed -E 's/(^|_)([a-z])/\U\2/g; s/$/*/' | paste -sd: -)"
echo "module suites: $module_suites"
set +e
./build-asan/tests/gfxlab_stub_tests --gtest_filter="$module_suites" --gtest_brief=1 >build-asan/stub-checks.log 2>&1
status=$?
set -e
tail -n 3 build-asan/stub-checks.log
if [ "$status" -ne 1 ]; then
  echo "FAIL: the stub build's module checks should fail cleanly (exit 1), got exit $status" >&2
  exit 1
fi
echo "ok: stub checks failed cleanly, as they should before the student's work"

step "window tests under xvfb-run (sanitizer build)"
# The sanitizers' settings ctest gives every test (tests/CMakeLists.txt), and Mesa's GLX driver loaded up
# front: Mesa unloads it at exit otherwise, and LeakSanitizer could neither name its allocations nor
# match them to the suppressions (tests/lsan.supp).
window_env=(LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0"
            UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1")
dri_driver="/usr/lib/$(gcc -print-multiarch)/dri/swrast_dri.so"
[ -f "$dri_driver" ] && window_env+=(LD_PRELOAD="$dri_driver")
env "${window_env[@]}" xvfb-run -a -s "-screen 0 1280x1024x24" ./build-asan/tests/gfxlab_framework_tests --gtest_filter='*Window*'
env "${window_env[@]}" xvfb-run -a -s "-screen 0 1920x1080x24" ./build-asan/tests/gfxlab_tests --gtest_filter='Viewer*'

step "the tests wrote nothing into the source tree"
if [ -n "$(git status --porcelain 2>/dev/null)" ]; then
  git status --porcelain >&2
  echo "FAIL: the test run changed or left files in the source tree (above)" >&2
  exit 1
fi
echo "ok: git status is clean"
