"""Benchmark of MF-MCTyre 1.1 `Tyre.evaluate` (run by `make bench`; prints, never asserts).

1. Throughput for 10⁶ combined-slip points (USE_MODE 4, random loads, slips and camber up
   to ±60°, every intermediate kept): target ≥ 3 M points/s, as MF-Tyre 5.2.
2. The same as a 1000 × 1000 κ–α carpet at one load and camber (the GUI's surfaces).
3. A GUI-sized batch: F_y(γ) at six loads, 6 × 500 points: target < 3 ms.
Times are the best of several repeats on a shared machine; the least CPU time is printed
alongside (wall ≫ CPU means the cores were busy with other work).
"""

from __future__ import annotations

import sys

import numpy as np
from _timing import TYRES, best_of

from models import load_tyre

TYRE = TYRES / "mfmc_120_70R17_front.tir"
TARGET_THROUGHPUT = 3.0e6  # points per second
TARGET_GUI = 3.0e-3  # seconds


def rate_line(label: str, n: int, wall: float, cpu: float) -> str:
    rate = n / wall
    return (f"{label}: {wall * 1e3:7.1f} ms (cpu {cpu * 1e3:.1f} ms)  {rate / 1e6:5.2f} M "
            f"points/s = {rate / TARGET_THROUGHPUT:4.2f} x target (3 M/s); by cpu time "
            f"{n / cpu / TARGET_THROUGHPUT:4.2f} x")


def main() -> int:
    tyre = load_tyre(TYRE)
    rng = np.random.default_rng(2002)
    n = 1_000_000
    Fz0 = tyre.params["FNOMIN"]
    Fz = rng.uniform(0.3 * Fz0, 2.5 * Fz0, n)
    kappa = rng.uniform(-0.3, 0.3, n)
    alpha = rng.uniform(-0.2, 0.2, n)
    gamma = rng.uniform(-1.05, 1.05, n)
    tyre.evaluate(Fz[:1000], kappa[:1000], alpha[:1000], gamma[:1000])  # warm up

    wall, cpu, _ = best_of(lambda: tyre.evaluate(Fz, kappa, alpha, gamma, use_mode=4), 7)
    print(rate_line("combined slip, 10^6 random points", n, wall, cpu))
    k = np.linspace(-0.3, 0.3, 1000)[:, None]
    a = np.linspace(-0.2, 0.2, 1000)[None, :]
    wall, cpu, _ = best_of(lambda: tyre.evaluate(Fz0, k, a, 0.5, use_mode=4), 7)
    print(rate_line("combined slip, 1000 x 1000 carpet", n, wall, cpu))

    loads = Fz0 * np.array([0.4, 0.7, 1.0, 1.3, 1.6, 1.9])[:, None]
    g = np.linspace(-1.05, 1.05, 500)
    wall, cpu, _ = best_of(lambda: tyre.evaluate(loads, 0.02, 0.01, g), 200)
    print(f"GUI batch, Fy(γ) as one (6, 500) call: {wall * 1e3:6.3f} ms (cpu {cpu * 1e3:.3f} ms)"
          f"  = {TARGET_GUI / wall:5.1f} x under target (3 ms)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
