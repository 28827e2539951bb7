"""Benchmark of the transient model (run by `make bench`; prints, never asserts).

1. A 2 s step in slip angle at 1 ms (2001 points, combined slip, USE_MODE 14), for
   MF-Tyre 5.2 and MF-MCTyre 1.1: target ≤ 50 ms per simulation.
2. The same at 0.1 ms (20 001 points), and a 41-frequency sweep up to 8 Hz.
Best of several repeats on a shared machine, with the least CPU time.
"""

from __future__ import annotations

import math
import sys

from _timing import TYRES, best_of

from models import load_tyre
from models import transient as tr

TYRE_FILES = ("mf52_205_60R15_car.tir", "mfmc_120_70R17_front.tir")
TARGET = 50e-3  # seconds for a 2 s step response


def main() -> int:
    for name in TYRE_FILES:
        tyre = load_tyre(TYRES / name)
        step = math.radians(2.0)
        tr.step_alpha(tyre, step, speed=20.0)  # warm up
        for dt, label in ((1e-3, "2 s step-alpha, dt 1 ms  "), (1e-4, "2 s step-alpha, dt 0.1 ms")):
            wall, cpu, _ = best_of(
                lambda t=tyre, d=dt, s=step: tr.step_alpha(t, s, speed=20.0, dt=d), 15
            )
            print(f"{tyre.model} {label}: {wall * 1e3:6.2f} ms (cpu {cpu * 1e3:.2f} ms)  "
                  f"= {TARGET / wall:5.1f} x under target (50 ms)")
        wall, cpu, _ = best_of(lambda t=tyre: tr.frequency_sweep(t, speed=20.0), 5)
        print(f"{tyre.model} sweep, 41 frequencies to 8 Hz: {wall * 1e3:6.1f} ms "
              f"(cpu {cpu * 1e3:.1f} ms)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
