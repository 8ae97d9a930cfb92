#!/usr/bin/env python3
# The cost of one surface evaluation through Python (Sea.surface) against the same evaluation
# called from C++ (Sea._evaluate_seconds: the same sea, points and evaluator), in one run.
# Usage: PYTHONPATH=build/release/python /usr/bin/python3 python/bench/surface_cost.py
import time

import numpy as np

import seastate


def python_seconds(sea, x0, z0, t, repeats):
    sea.surface(x0, z0, t)  # warm: the evaluator's threads and buffers
    start = time.perf_counter()
    for _ in range(repeats):
        sea.surface(x0, z0, t)
    return (time.perf_counter() - start) / repeats


def main():
    sea = seastate.Sea(wind=10.0, direction=30.0)  # 21 x 16 = 336 components
    rng = np.random.default_rng(1)
    print("points  components  python (s)   C++ (s)      ratio")
    for points in (16, 1024, 65536):
        x0 = rng.uniform(-500.0, 500.0, points)
        z0 = rng.uniform(-500.0, 500.0, points)
        repeats = max(20, 200000 // points)
        best_py, best_cpp = float("inf"), float("inf")
        for _ in range(3):  # the best of three rounds, alternating, against a loaded machine
            best_py = min(best_py, python_seconds(sea, x0, z0, 3.0, repeats))
            best_cpp = min(best_cpp, sea._evaluate_seconds(x0, z0, 3.0, repeats))
        print(f"{points:6d}  {len(sea):10d}  {best_py:.3e}   {best_cpp:.3e}   {best_py / best_cpp:.3f}")


if __name__ == "__main__":
    main()
