#!/usr/bin/python3
"""The Python module's speed against the C++ library in the same run (Release builds only):

- fk(q) one configuration at a time, against the C++ call (kinelab-bench's Fk_Kinelab);
- fk(Q) for 1,000,000 configurations, against the C++ batch on the same threads (FkBatch_1M);
- both against plain NumPy from the D-H table (tests/python/numpy_fk.py).

Usage: tests/bench/python_bench.py [BUILD]   (BUILD: the build folder, default build)
Medians of several repetitions; the machine is shared, so run it more than once."""

import json
import os
import statistics
import subprocess
import sys
import tempfile
import timeit

HERE = os.path.dirname(os.path.abspath(__file__))
BUILD = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..", "build"))
sys.path[:0] = [os.path.join(BUILD, "python"), os.path.join(HERE, "..", "python")]

import numpy as np  # noqa: E402

import kinelab  # noqa: E402
from numpy_fk import dh_fk  # noqa: E402

ROBOTS = ["seed-scara", "puma560", "panda"]
BATCH = 1_000_000


def cpp_medians():
    """ns per FK call and ms per 1M batch, medians of 3, from kinelab-bench."""
    pattern = "^(Fk_Kinelab/(" + "|".join(ROBOTS) + ")|FkBatch_1M/.*)$"
    with tempfile.TemporaryDirectory() as folder:
        results = os.path.join(folder, "bench.json")
        subprocess.run([os.path.join(BUILD, "kinelab-bench"), "--benchmark_filter=" + pattern,
                        "--benchmark_repetitions=3", "--benchmark_out=" + results, "--benchmark_out_format=json"],
                       check=True, capture_output=True)
        with open(results) as f:
            report = json.load(f)
    medians = {}
    for b in report["benchmarks"]:
        if b.get("aggregate_name") == "median":
            scale = {"ns": 1.0, "us": 1e3, "ms": 1e6}[b["time_unit"]]
            medians[b["run_name"].removesuffix("/real_time")] = b["real_time"] * scale  # ns
    return medians


def median_seconds(call, number, repeat):
    return statistics.median(timeit.repeat(call, number=number, repeat=repeat)) / number


def main():
    cpp = cpp_medians()
    rng = np.random.default_rng(1)
    print(f"{'robot':<11} {'C++ fk':>9} {'Python fk(q)':>13} {'overhead':>9} {'NumPy fk(q)':>12} | "
          f"{'C++ 1M':>8} {'fk(Q) 1M':>9} {'ratio':>6} {'NumPy 1M':>9}")
    for name in ROBOTS:
        robot = kinelab.Robot(name)
        lower, upper = robot.limits[:, 0], robot.limits[:, 1]
        q = lower + (upper - lower) * rng.random(robot.n)
        Q = lower + (upper - lower) * rng.random((BATCH, robot.n))
        one = median_seconds(lambda: robot.fk(q), 100_000, 7) * 1e9
        numpy_one = median_seconds(lambda: dh_fk(robot, q), 2_000, 5) * 1e9
        batch = median_seconds(lambda: robot.fk(Q), 1, 5) * 1e3
        numpy_batch = median_seconds(lambda: dh_fk(robot, Q), 1, 3) * 1e3
        c_one, c_batch = cpp[f"Fk_Kinelab/{name}"], cpp[f"FkBatch_1M/{name}"] / 1e6
        print(f"{name:<11} {c_one:>6.0f} ns {one:>10.0f} ns {one - c_one:>6.0f} ns {numpy_one:>9.0f} ns | "
              f"{c_batch:>5.1f} ms {batch:>6.1f} ms {batch / c_batch:>5.2f}x {numpy_batch:>6.0f} ms")
    print(f"(fk(Q) and the C++ batch on {os.cpu_count()} threads; targets: overhead <= 1000 ns, ratio <= 1.5)")


if __name__ == "__main__":
    main()
