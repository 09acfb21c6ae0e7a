#!/usr/bin/env bash
# GitHub Classroom: grades the student repository this runs in, the way Gradescope does.
# The workflow (classroom/gfxlab-autograde.yml, copied into the student template as
# .github/workflows/) checks the student's repository out at $SUBMISSION and the instructor's tree
# (framework, stubs, every golden; no solutions) at $SOURCE, then runs this script, which:
#   1. lays out an autograder root like Gradescope's /autograder: source -> $SOURCE, submission ->
#      the student's assignments/ files;
#   2. runs gradescope/setup.sh from $SOURCE (installs the Debian packages, builds the grader and the
#      check runner against the stubs, copies the grader out of the build directory);
#   3. runs gradescope/run_autograder from $SOURCE: takes only the files named like a stub from the
#      submission, builds the check runner with them, and grades with the grader built in step 2;
#   4. copies results.json and report.html to $OUT (the workflow uploads them as artifacts) and prints
#      the score; exits 1 when the grader could not run, 0 otherwise (a low score is not a failure).
#
# Environment: SOURCE (the instructor tree), SUBMISSION (the student repository), OUT (default
# gfxlab-results), GFXLAB_AUTOGRADER_ROOT (default $RUNNER_TEMP/autograder or /tmp/gfxlab-autograder).
# Run locally to try it: SOURCE=/path/to/instructor/tree SUBMISSION=/path/to/student/repo bash grade.sh
set -euo pipefail

SOURCE="$(cd -P "${SOURCE:?set SOURCE to the instructor tree}" && pwd)"
SUBMISSION="$(cd -P "${SUBMISSION:?set SUBMISSION to the student repository}" && pwd)"
OUT="${OUT:-gfxlab-results}"
ROOT="${GFXLAB_AUTOGRADER_ROOT:-${RUNNER_TEMP:-/tmp}/gfxlab-autograder}"

# A submission is compiled against $SOURCE: it could #include anything in it, so no reference solutions.
if [ -d "$SOURCE/solutions" ]; then
  echo "classroom/grade.sh: $SOURCE holds solutions/, which a submission could #include; grade against" \
    "the instructor tree without them (as gradescope/make-zip.sh packs it)" >&2
  exit 1
fi

# Only the student's own files travel: assignments/ if the repository has it, else its top level.
mkdir -p "$ROOT"
rm -rf "$ROOT/submission" "$ROOT/results"
if [ -d "$SUBMISSION/assignments" ]; then
  cp -R "$SUBMISSION/assignments" "$ROOT/submission"
else
  mkdir -p "$ROOT/submission"
  find "$SUBMISSION" -mindepth 1 -maxdepth 1 ! -name .git -exec cp -R {} "$ROOT/submission/" \;
fi
ln -sfn "$SOURCE" "$ROOT/source"

export GFXLAB_AUTOGRADER_ROOT="$ROOT"
if [ ! -x "$ROOT/grader/gfxlab-grade" ] || [ ! -f "$ROOT/kit/compile.args" ]; then
  bash "$SOURCE/gradescope/setup.sh"
fi
bash "$SOURCE/gradescope/run_autograder"

mkdir -p "$OUT"
cp "$ROOT/results/results.json" "$OUT/"
[ -f "$ROOT/results/report.html" ] && cp "$ROOT/results/report.html" "$OUT/"
python3 - "$OUT/results.json" <<'PY'
import json, sys
results = json.load(open(sys.argv[1]))
tests = results.get("tests", [])
total = sum(t.get("max_score", 0) for t in tests)
print("gfxlab: score %g / %g (%d checks)" % (results.get("score", 0), total, len(tests)))
if not results.get("extra_data", {}).get("sandboxed", False):
    print("gfxlab: WARNING: the checks did not run in a sandbox")
PY
