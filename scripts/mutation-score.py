#!/usr/bin/env python3
"""Mutation score of the graded checks: do they catch the bugs students really make?

Each mutant is one realistic student bug, written as a source edit (find -> replace) applied to a copy
of solutions/; each module's are its folder's table, framework/modules/NN_x/mutants.json. For each one this script rebuilds the check runner against the mutated copy
(only the edited file recompiles; a GLSL edit needs no rebuild, GLSL is read at run time), grades the
mutant's module and calls the mutant killed when the module scores below 100. A mutant that keeps
100/100 SURVIVED: no check notices that bug, which is a hole in the checks. An edit that does not
compile counts as killed but is reported ("does not compile"): fix that table entry.

Run from anywhere (Python 3, standard library only; needs cmake, a compiler and the grader's deps):

    python3 scripts/mutation-score.py                        # every mutant, all modules
    python3 scripts/mutation-score.py --modules 05,08        # the mutants of modules 05 and 08
    python3 scripts/mutation-score.py --only 08-slerp-nlerp-not-renormalised
    python3 scripts/mutation-score.py --work /tmp/gfxlab-mutants --jobs 2 --json mutants.json

The copy, its build and every grading run live under --work (default /tmp/gfxlab-mutants, outside
the source tree); a second run reuses that build. The builds are incremental: do not edit framework/
or data/ while it runs, or the results mix versions. Exit status 1 if any mutant survived, else 0.
The full run takes well over 3 minutes (it prints its total wall time at the end), so CI runs it only
on demand, not on every push.
"""

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
SOLUTIONS = REPO / "solutions"
# Built once, and again per C++ mutant: the runner gets the mutated file; the grader (which links no
# student code) is a no-op then, unless the framework changed.
TARGETS = ["gfxlab-grade", "gfxlab-check"]

# The mutants live beside their module: framework/modules/NN_x/mutants.json, a table of {id, file
# (relative to solutions/NN_x/), the exact text to find (it must occur exactly once in that file), its
# replacement, and the bug in the lecture's words}. A new module's table is picked up by itself.
MODULES = REPO / "framework" / "modules"
FIELDS = ("id", "file", "find", "replace", "bug")


def load_mutants():
    """Every module folder's table, in module order, each mutant with its module and solutions/ path."""
    mutants = []
    for table in sorted(MODULES.glob("*/mutants.json")):
        folder = table.parent.name
        try:
            rows = json.loads(table.read_text())["mutants"]
        except (json.JSONDecodeError, KeyError, TypeError) as e:
            sys.exit(f"mutation-score: {table.relative_to(REPO)}: not a table of mutants ({e})")
        for row in rows:
            missing = [f for f in FIELDS if not isinstance(row.get(f), str) or (not row[f] and f != "replace")]
            if missing:
                sys.exit(f"mutation-score: {table.relative_to(REPO)}: {row.get('id', 'a mutant')} lacks "
                         f"{', '.join(missing)}")
            mutants.append(dict(row, module=folder.split("_")[0], file=f"{folder}/{row['file']}"))
    return mutants


MUTANTS = load_mutants()


def parse_args():
    p = argparse.ArgumentParser(description="Mutation score of gfxlab's graded checks (see the header).")
    p.add_argument("--modules", help="comma-separated modules, e.g. 05,08 (default: all)")
    p.add_argument("--only", help="run only the mutant with this id (or these, comma-separated)")
    p.add_argument("--work", default="/tmp/gfxlab-mutants", help="work directory (default: %(default)s)")
    p.add_argument("--jobs", type=int, default=2, help="build jobs and grader jobs (default: %(default)s)")
    p.add_argument("--json", help="write a JSON summary to this file")
    p.add_argument("--check", action="store_true",
                   help="only check the tables against solutions/ (each find text there exactly once; "
                        "every module with a table of at least MIN_MUTANTS) and exit: ctest's Mutants.Tables")
    return p.parse_args()


def select_mutants(args):
    mutants = MUTANTS
    if args.modules:
        wanted = {m.strip().zfill(2) for m in args.modules.split(",") if m.strip()}
        mutants = [m for m in mutants if m["module"] in wanted]
    if args.only:
        mutants = [m for m in mutants if m["id"] in args.only.split(",")]
    if not mutants:
        sys.exit("mutation-score: no mutant matches the selection")
    return mutants


def check_table(mutants):
    """Every id unique, every file there, every find text in it exactly once."""
    ids = [m["id"] for m in MUTANTS]
    duplicates = {i for i in ids if ids.count(i) > 1}
    if duplicates:
        sys.exit(f"mutation-score: duplicate mutant ids: {', '.join(sorted(duplicates))}")
    for m in mutants:
        path = SOLUTIONS / m["file"]
        if not path.is_file():
            sys.exit(f"mutation-score: {m['id']}: no file solutions/{m['file']}")
        count = path.read_text().count(m["find"])
        if count != 1:
            sys.exit(f"mutation-score: {m['id']}: the text to find occurs {count} times in "
                     f"solutions/{m['file']} (must be exactly once):\n{m['find']}")


# What every module's table holds at least (02 and 03 have 6; 09 and 10, the newest, 24 and 25).
MIN_MUTANTS = 6


def check_counts():
    """Every module folder has a table with at least MIN_MUTANTS mutants, and one of GLSL where the student
    writes GLSL (its solutions/ folder holds a .vert, .frag or .glsl file: modules 05-10; 11 has none yet)."""
    problems = []
    for folder in sorted(p.name for p in MODULES.iterdir() if (p / "module.cpp").is_file()):
        rows = [m for m in MUTANTS if m["file"].startswith(folder + "/")]
        if len(rows) < MIN_MUTANTS:
            problems.append(f"{folder}: {len(rows)} mutants (at least {MIN_MUTANTS})")
        glsl = [m for m in rows if not m["file"].endswith(".cpp")]
        writes_glsl = any(f.suffix in (".vert", ".frag", ".glsl") for f in (SOLUTIONS / folder).glob("*"))
        if writes_glsl and not glsl:
            problems.append(f"{folder}: no GLSL mutant (its solutions hold GLSL)")
    for p in problems:
        print("mutation-score: " + p)
    print(f"ok: {len(MUTANTS)} mutants in {len({m['module'] for m in MUTANTS})} modules' tables match solutions/"
          if not problems else "FAIL: the mutant tables are incomplete")
    return 1 if problems else 0


def sync_copy(student):
    """student/ = solutions/, rewriting (and so touching) only files that differ: make rebuilds those."""
    for src in SOLUTIONS.rglob("*"):
        dst = student / src.relative_to(SOLUTIONS)
        if src.is_dir():
            dst.mkdir(parents=True, exist_ok=True)
        elif not dst.is_file() or dst.read_bytes() != src.read_bytes():
            write_touched(dst, src.read_bytes())


def write_touched(path, data):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(data)
    os.utime(path)  # a fresh mtime, so that make notices the change


def run_logged(cmd, log):
    with open(log, "w") as out:
        return subprocess.run(cmd, stdout=out, stderr=subprocess.STDOUT).returncode


def configure(work, jobs):
    build = work / "build"
    (work / "logs").mkdir(parents=True, exist_ok=True)
    cmd = ["cmake", "-S", str(REPO), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
           f"-DGFXLAB_IMPL={work / 'student'}", "-DGFXLAB_BUILD_TESTS=OFF", "-DGFXLAB_BUILD_BENCHMARKS=OFF"]
    if run_logged(cmd, work / "logs" / "configure.log") != 0:
        sys.exit(f"mutation-score: cmake configure failed, see {work / 'logs' / 'configure.log'}")
    print(f"building gfxlab-grade and gfxlab-check in {build} ...", flush=True)
    if not build_targets(work, jobs, TARGETS, work / "logs" / "build.log"):
        sys.exit(f"mutation-score: the unmutated build failed, see {work / 'logs' / 'build.log'}")


def build_targets(work, jobs, targets, log):
    cmd = ["cmake", "--build", str(work / "build"), "-j", str(jobs), "--target", *targets]
    return run_logged(cmd, log) == 0


def grade(work, modules, out, jobs):
    """Grades `modules`; returns {module: score} and the names of the checks that lost points."""
    build = work / "build"
    out.mkdir(parents=True, exist_ok=True)
    cmd = [str(build / "gfxlab-grade"), "--runner", str(build / "gfxlab-check"), "--student-dir",
           str(work / "student"), "--modules", ",".join(modules), "--jobs", str(jobs), "--out", str(out)]
    if run_logged(cmd, out / "grade.log") != 0:
        sys.exit(f"mutation-score: the grader failed, see {out / 'grade.log'}")
    results = json.loads((out / "results.json").read_text())
    scores = {m: 0.0 for m in modules}
    failed = []
    for test in results.get("tests", []):
        module = test["number"].split(".")[0]
        scores[module] = scores.get(module, 0.0) + test["score"]
        if test["score"] < test["max_score"]:
            failed.append(test["name"])
    if len(modules) == 1:
        scores[modules[0]] = results["score"]
    return scores, failed


def grade_baseline(work, modules, jobs):
    scores, failed = grade(work, modules, work / "out" / "unmutated", jobs)
    bad = {m: s for m, s in scores.items() if s < 100}
    if bad:
        sys.exit("mutation-score: the unmutated solutions do not score 100: "
                 + ", ".join(f"module {m}: {s:g}" for m, s in sorted(bad.items()))
                 + "\n  failing: " + "; ".join(failed))
    print("unmutated solutions: " + ", ".join(f"{m} {s:g}/100" for m, s in sorted(scores.items())),
          flush=True)


def run_mutant(work, m, jobs):
    """Applies the mutant, rebuilds what it needs, grades its module and restores the file."""
    path = work / "student" / m["file"]
    original = path.read_bytes()
    out = work / "out" / m["id"]
    out.mkdir(parents=True, exist_ok=True)
    is_glsl = path.suffix in (".frag", ".vert")  # read at run time: no rebuild
    start = time.monotonic()
    result = dict(id=m["id"], module=m["module"], file=m["file"], bug=m["bug"], score=None, failed=[])
    try:
        write_touched(path, original.replace(m["find"].encode(), m["replace"].encode(), 1))
        if not is_glsl and not build_targets(work, jobs, TARGETS, out / "build.log"):
            result["status"] = "does not compile"
        else:
            scores, result["failed"] = grade(work, [m["module"]], out, jobs)
            result["score"] = scores[m["module"]]
            result["status"] = "killed" if result["score"] < 100 else "SURVIVED"
    finally:
        write_touched(path, original)
    # Rebuild the restored file now, so that the runner is unmutated for the next (maybe GLSL) mutant.
    if not is_glsl and not build_targets(work, jobs, TARGETS, out / "restore.log"):
        sys.exit(f"mutation-score: rebuilding the restored {m['file']} failed, see {out / 'restore.log'}")
    result["killed"] = result["status"] != "SURVIVED"
    result["seconds"] = round(time.monotonic() - start, 1)
    return result


def print_result(r):
    score = "-" if r["score"] is None else f"{r['score']:g}"
    print(f"{r['id']:<36} {r['module']}  {score:>6}  {r['status']:<16} {r['seconds']:6.1f}s  {r['bug']}",
          flush=True)


def summarise(results):
    modules = {}
    for r in results:
        s = modules.setdefault(r["module"], dict(mutants=0, killed=0))
        s["mutants"] += 1
        s["killed"] += r["killed"]
    total = dict(mutants=len(results), killed=sum(r["killed"] for r in results))
    for s in [*modules.values(), total]:
        s["score_percent"] = round(100.0 * s["killed"] / s["mutants"], 1)
    return modules, total


def print_table(modules, total, seconds):
    print(f"\n{'module':<8}{'mutants':>8}{'killed':>8}{'score':>9}")
    for number, s in sorted(modules.items()):
        print(f"{number:<8}{s['mutants']:>8}{s['killed']:>8}{s['score_percent']:>8.1f}%")
    print(f"{'total':<8}{total['mutants']:>8}{total['killed']:>8}{total['score_percent']:>8.1f}%")
    print(f"\ntotal wall time: {seconds:.0f} s ({seconds / 60:.1f} min)")


def main():
    args = parse_args()
    mutants = select_mutants(args)
    check_table(mutants)
    if args.check:
        return check_counts()
    started = time.monotonic()
    work = Path(args.work).resolve()
    sync_copy(work / "student")
    configure(work, args.jobs)
    grade_baseline(work, sorted({m["module"] for m in mutants}), args.jobs)
    print(f"\n{'mutant':<36} mod  {'score':>6}  {'status':<16} {'time':>7}  bug", flush=True)
    results = []
    for m in mutants:
        results.append(run_mutant(work, m, args.jobs))
        print_result(results[-1])
    seconds = time.monotonic() - started
    modules, total = summarise(results)
    print_table(modules, total, seconds)
    survivors = [r["id"] for r in results if not r["killed"]]
    if survivors:
        print("survived: " + ", ".join(survivors))
    broken = [r["id"] for r in results if r["status"] == "does not compile"]
    if broken:
        print("does not compile (fix these table entries): " + ", ".join(broken))
    if args.json:
        summary = dict(seconds=round(seconds, 1), modules=modules, total=total, mutants=results)
        Path(args.json).write_text(json.dumps(summary, indent=2) + "\n")
    return 1 if survivors else 0


if __name__ == "__main__":
    sys.exit(main())
