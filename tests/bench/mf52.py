"""Benchmark of MF-Tyre 5.2 `Tyre.evaluate` (run by `make bench`; prints, never asserts).

1. Throughput for 10⁶ combined-slip points (USE_MODE 4, random loads, slips and camber
   inside the validity range, every intermediate kept): target ≥ 3 M points/s, one core.
2. A GUI-sized batch, 6 curves × 500 points, as one (6, 500) call and as six calls of
   500: target < 3 ms.
Times are the best of several repeats (the machine is shared; the best run is the one
least disturbed by other work); the least CPU time is printed alongside.
"""

from __future__ import annotations

import sys

import numpy as np
from _timing import TYRES, best_of

from models import load_tyre

TYRE = TYRES / "swift_205_60R15_manual.tir"
TARGET_THROUGHPUT = 3.0e6  # points per second
TARGET_GUI = 3.0e-3  # seconds


def main() -> int:
    tyre = load_tyre(TYRE)
    rng = np.random.default_rng(2002)
    n = 1_000_000
    Fz = rng.uniform(500.0, 9000.0, n)
    kappa = rng.uniform(-0.5, 0.5, n)
    alpha = rng.uniform(-0.4, 0.4, n)
    gamma = rng.uniform(-0.1, 0.1, n)
    tyre.evaluate(Fz[:1000], kappa[:1000], alpha[:1000], gamma[:1000])  # warm up

    wall, cpu, _ = best_of(lambda: tyre.evaluate(Fz, kappa, alpha, gamma, use_mode=4), 7)
    rate = n / wall
    print(f"combined slip, 10^6 points: {wall * 1e3:7.1f} ms (cpu {cpu * 1e3:.1f} ms)  "
          f"{rate / 1e6:5.2f} M points/s  = {rate / TARGET_THROUGHPUT:4.2f} x target (3 M/s)")

    # GUI: six curves of 500 points, e.g. F_y(α) at six loads.
    loads = np.array([1000.0, 2500.0, 4000.0, 5500.0, 7000.0, 8500.0])[:, None]
    a = np.linspace(-0.3, 0.3, 500)
    wall, cpu, _ = best_of(lambda: tyre.evaluate(loads, 0.0, a, 0.0), 200)
    print(f"GUI batch, one (6, 500) call:   {wall * 1e3:6.3f} ms (cpu {cpu * 1e3:.3f} ms)  "
          f"= {TARGET_GUI / wall:5.1f} x under target (3 ms)")
    # ... and as six separate calls (each curve its own load), combined slip at κ = 0.05.
    def six_calls() -> None:
        for Fz_curve in loads[:, 0]:
            tyre.evaluate(Fz_curve, 0.05, a, 0.02)

    wall, cpu, _ = best_of(six_calls, 200)
    print(f"GUI batch, six 500-point calls: {wall * 1e3:6.3f} ms (cpu {cpu * 1e3:.3f} ms)  "
          f"= {TARGET_GUI / wall:5.1f} x under target (3 ms)")
    # ... and a full combined grid of 3000 points with everything varying per point.
    g = np.s_[:3000]
    wall, cpu, _ = best_of(lambda: tyre.evaluate(Fz[g], kappa[g], alpha[g], gamma[g]), 200)
    print(f"3000 random combined points:    {wall * 1e3:6.3f} ms (cpu {cpu * 1e3:.3f} ms)  "
          f"= {TARGET_GUI / wall:5.1f} x under target (3 ms)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
