#!/usr/bin/python3
"""A benchmark smoke run for CI: a few seconds of kinelab-bench (FK, Jacobians and the seed CLIK,
each beside KDL in the same run) that fails when a KDL/Kinelab ratio falls below its floor. The
floors sit at half or less of what a quiet machine measures, so a noisy shared runner passes and
a slowdown of more than two or three times does not. Absolute times are never checked.

Usage: ratio_smoke.py KINELAB_BENCH"""

import json
import os
import statistics
import subprocess
import sys
import tempfile

# KDL time / Kinelab time, at least: (benchmark family, floor). A quiet machine measures 3.1-4.6 x
# (FK), 9-13 x (Jacobians) and 7.5 x (seed CLIK; README, "Benchmarks"); a busy one has shown 2.2,
# 6.3 and 5.8.
FLOORS = [("Fk", 1.5), ("Jacobian", 3.0), ("ClikRun", 3.0)]
CASES = ["Fk_{}/seed-scara", "Fk_{}/puma560", "Fk_{}/panda", "Jacobian_{}/seed-scara", "Jacobian_{}/puma560",
         "Jacobian_{}/panda", "ClikRun_{}/seed-40s"]


def medians(bench):
    names = [case.format(side) for case in CASES for side in ("Kinelab", "Kdl")]
    pattern = "^(" + "|".join(names) + ")$"
    with tempfile.TemporaryDirectory() as folder:
        out = os.path.join(folder, "bench.json")
        done = subprocess.run([bench, "--benchmark_filter=" + pattern, "--benchmark_min_time=0.05",
                               "--benchmark_repetitions=3", "--benchmark_out=" + out, "--benchmark_out_format=json"],
                              capture_output=True, text=True)
        if done.returncode != 0:
            sys.exit(f"{bench} failed (status {done.returncode}):\n{done.stdout}\n{done.stderr}")
        with open(out) as f:
            runs = json.load(f)["benchmarks"]
    times = {}
    for run in runs:
        if run.get("run_type") == "iteration":
            times.setdefault(run["run_name"], []).append(run["real_time"])
    return {name: statistics.median(values) for name, values in times.items()}


def main():
    times = medians(sys.argv[1])
    failures = []
    for case in CASES:
        kinelab, kdl = case.format("Kinelab"), case.format("Kdl")
        if kinelab not in times or kdl not in times:
            failures.append(f"{case.format('*')}: not measured (is the benchmark still called so?)")
            continue
        ratio = times[kdl] / times[kinelab]
        floor = dict(FLOORS)[case.split("_")[0]]
        verdict = "ok" if ratio >= floor else f"BELOW the floor {floor:g}"
        print(f"{kinelab:<28} {ratio:6.2f} x KDL  ({verdict})")
        if ratio < floor:
            failures.append(f"{kinelab}: {ratio:.2f} x KDL, below the floor {floor:g} x")
    for failure in failures:
        print("regression:", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
