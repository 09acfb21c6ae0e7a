#!/usr/bin/env bash
# README command 1: install what is missing, build gfxlab, and run the main job headless: grade the
# bundled reference solutions (every check in its own sandboxed child process, through OSMesa),
# writing gfxlab-out/grade/results.json (Gradescope's format) and gfxlab-out/grade/report.html.
# Then the module-01 comparison of both versions on its default scene, with run times and errors.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build --target gfxlab -j"$(nproc)"  # gfxlab, the grader and the check runner; the tests build in scripts/test.sh

echo
echo "== grading the student code this tree builds (default: the reference solutions) =="
./build/gfxlab grade --jobs "$(nproc)" --out gfxlab-out/grade  # hands over to build/gfxlab-grade
echo
echo "== module 01 (DDA lines), default scene: the CPU with GL's own rule against GL =="
./build/gfxlab compare 01 --set algorithm=diamond --tolerance 1 --out gfxlab-out/01_dda_lines
