#!/usr/bin/env python3
"""Each module's share of CI, against its budget (docs/DESIGN.md, "Builds and CI").

    ci-budget.py MODULE_LIST CTEST_LOG GRADE_RESULTS [--budget S] [--limit S]

MODULE_LIST is `gfxlab list`'s output ("09  ray_tracing  Ray tracing  (100 points)" lines), CTEST_LOG
the sanitizer tree's Testing/Temporary/LastTest.log, GRADE_RESULTS the main job's `gfxlab grade`
results.json (each check's extra_data.seconds). A test belongs to a module when its suite (after a
parameterised instantiation's "Prefix/") starts with the module's slug in CamelCase (RayTracing,
RayTracingStability, ShadingScenes/ShadingGlMatch), or when a parameterised test over every module
names it ("/module_09_ray_tracing"). Prints a table of test seconds and check seconds per module, and
the seconds no module owns (the framework's, the grader's and the fixtures' tests). Each check's
seconds are its own child's, summed: the grader runs two at once.

A module over --budget seconds (default 60) is named as a warning; over --limit (default 90: the
budget with this shared machine's noise) the script exits 1, so a module that outgrows its share
fails CI instead of eating the next module's.
"""
import argparse
import json
import os
import re
import sys


def camel(slug):
    return "".join(part.capitalize() for part in slug.split("_"))


def modules_of(listing):
    """[(number, slug)] from `gfxlab list`."""
    return re.findall(r"^(\d+)  ([a-z0-9_]+)  ", listing, re.M)


def test_seconds(log):
    """{test name: seconds} from ctest's LastTest.log."""
    seconds, name = {}, None
    for line in log.splitlines():
        m = re.match(r"^\d+/\d+ Testing: (\S+)", line)
        if m:
            name = m.group(1)
            continue
        m = re.match(r"^Test time =\s*([0-9.]+) sec", line)
        if m and name:
            seconds[name] = float(m.group(1))
            name = None
    return seconds


def check_seconds(results):
    """[(module number, seconds)] from the grader's results.json."""
    return [(t["number"].split(".")[0], float(t["extra_data"]["seconds"])) for t in results.get("tests", [])]


def owner(test, modules):
    """The module number a test belongs to, or None."""
    m = re.search(r"/module_(\d+)_", test)
    if m:
        return m.group(1)
    suite = test.split(".")[0].split("/")[-1]
    best = None
    for number, slug in modules:  # the longest matching prefix (Triangles, not a shorter slug)
        if suite.startswith(camel(slug)) and (best is None or len(camel(slug)) > len(camel(best[1]))):
            best = (number, slug)
    return best[0] if best else None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("module_list")
    parser.add_argument("ctest_log")
    parser.add_argument("grade_results")
    parser.add_argument("--budget", type=float, default=60)
    parser.add_argument("--limit", type=float, default=90)
    args = parser.parse_args()
    modules = modules_of(open(args.module_list).read())
    if not modules:
        sys.exit(f"ci-budget: no module in {args.module_list}")
    tests = test_seconds(open(args.ctest_log).read())
    if not tests:
        sys.exit(f"ci-budget: no test time in {args.ctest_log}")
    checks = check_seconds(json.load(open(args.grade_results)))
    if not checks:
        sys.exit(f"ci-budget: no check in {args.grade_results}")

    per_test = {number: 0.0 for number, _ in modules}
    count = {number: 0 for number, _ in modules}
    shared = 0.0
    for name, s in tests.items():
        number = owner(name, modules)
        if number is None:
            shared += s
        else:
            per_test[number] += s
            count[number] += 1
    per_check = {number: 0.0 for number, _ in modules}
    for number, s in checks:
        per_check[number] = per_check.get(number, 0.0) + s

    lines = ["| module | tests | test s (sanitizers) | check s (grade) | total s | budget |",
             "| --- | ---: | ---: | ---: | ---: | --- |"]
    over, failed = [], []
    for number, slug in modules:
        total = per_test[number] + per_check.get(number, 0.0)
        mark = "ok"
        if total > args.limit:
            mark = f"OVER the {args.limit:g} s limit"
            failed.append(f"{number} {slug}")
        elif total > args.budget:
            mark = f"over {args.budget:g} s"
            over.append(f"{number} {slug}")
        lines.append(f"| {number} {slug} | {count[number]} | {per_test[number]:.1f} | "
                     f"{per_check.get(number, 0.0):.1f} | {total:.1f} | {mark} |")
    module_total = sum(per_test.values()) + sum(per_check.values())
    lines.append(f"| (no module: framework, grader, fixtures) | "
                 f"{len(tests) - sum(count.values())} | {shared:.1f} | | {shared:.1f} | |")
    lines.append(f"| all | {len(tests)} | {sum(tests.values()):.1f} | {sum(per_check.values()):.1f} | "
                 f"{module_total + shared:.1f} | |")
    table = "\n".join(lines)
    print(table)
    summary = os.environ.get("GITHUB_STEP_SUMMARY")
    if summary:
        with open(summary, "a") as out:
            out.write("\n### CI seconds per module (test seconds summed; two run at once)\n\n" + table + "\n")
    if over:
        print(f"warning: over the {args.budget:g} s budget: " + ", ".join(over))
    if failed:
        print(f"FAIL: over the {args.limit:g} s limit: " + ", ".join(failed), file=sys.stderr)
        return 1
    print(f"ok: every module within {args.limit:g} s (budget {args.budget:g} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
