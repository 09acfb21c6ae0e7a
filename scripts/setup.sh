#!/usr/bin/env bash
# README command 1: install what is missing, build gfxlab, and run the main job headless.
# Main job (for now): render module 01 on its default scene with both versions and compare them,
# writing PNGs to gfxlab-out/01_dda_lines and printing run times and errors.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DGFXLAB_IMPL=solutions
cmake --build build -j"$(nproc)"

echo
echo "== module 01 (DDA lines), default scene, GL's own rule on the CPU =="
./build/gfxlab compare 01 --set algorithm=diamond --tolerance 1 --out gfxlab-out/01_dda_lines
echo
echo "== the same scene with the lecture's DDA =="
./build/gfxlab compare 01 --set algorithm=dda --tolerance 1 --out gfxlab-out/01_dda_lines_dda
