#!/usr/bin/env bash
# Builds the Gradescope autograder zip from this instructor tree:
#   bash gradescope/make-zip.sh [OUT.zip]        (default: gfxlab-autograder.zip)
# The zip holds setup.sh and run_autograder at its root (where Gradescope looks for them) beside
# the tree the build needs: CMakeLists.txt, cmake/, framework/, assignments/ (the stubs that
# unsubmitted files fall back to), shaders/, data/ (scenes and every golden, hidden ones included:
# the checks compare against them), scripts/, docs/, classroom/ (so the unpacked zip is also the
# instructor repository of the GitHub Classroom workflow) and README.md. Left out: solutions/ (grading never
# needs them, and a submission could #include them), tests/, bench/, build directories, outputs.
set -euo pipefail
cd "$(dirname "$0")/.."
out="$(realpath -m "${1:-gfxlab-autograder.zip}")"
mkdir -p "$(dirname "$out")"

if [ -z "$(find data/golden -name '*.png' -print -quit 2>/dev/null)" ]; then
  echo "make-zip: no goldens under data/golden; make them with a solutions build:" >&2
  echo "  build/gfxlab grade --update-golden" >&2
  exit 1
fi

stage="$(mktemp -d)"
trap 'rm -rf "$stage"' EXIT
for item in CMakeLists.txt README.md .clang-format cmake framework assignments shaders data scripts docs classroom; do
  [ -e "$item" ] && cp -R "$item" "$stage/"
done
mkdir -p "$stage/gradescope"
cp gradescope/README.md gradescope/setup.sh gradescope/run_autograder "$stage/gradescope/"
cp gradescope/setup.sh gradescope/run_autograder "$stage/"
chmod +x "$stage/setup.sh" "$stage/run_autograder"

rm -f "$out"
if command -v zip >/dev/null 2>&1; then
  (cd "$stage" && zip -qr -X "$out" .)
else  # Python's zipfile keeps the executable bits too
  (cd "$stage" && python3 -m zipfile -c "$out" $(ls -A))
fi
echo "make-zip: wrote $out ($(du -h "$out" | cut -f1))"
