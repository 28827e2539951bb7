"""Benchmark: SWIFT-Tyre rig runs (issue 5).

1. 1 s of rolling at 10 m/s over the 10 mm × 50 mm cleat (ROAD_INCREMENT 0.01 m, the file's
   USE_MODE 24 and the in-plane 21): real-time factor, target ≥ 10×.
2. A 2 m run at 10 m/s (0.2 s; what the 3-D view re-simulates after an edit): target < 0.5 s.

Each case is timed best-of-five, both as wall time and as this process's CPU time (on a
machine shared with other jobs the wall time includes waiting for a core; the CPU time is
what one core spends). Prints the numbers and the ratios to the targets.
"""

from __future__ import annotations

import os
import sys

from _timing import ROADS, TYRES, best_of

from models import load_tyre, rdf
from models.swift.simulate import simulate

TARGET_REAL_TIME = 10.0
TARGET_RESIMULATION_S = 0.5
TYRE = TYRES / "swift_205_60R15_manual.tir"
CLEAT = ROADS / "cleat_10x50mm.rdf"


def main() -> int:
    tyre = load_tyre(TYRE)
    road = rdf.read_rdf(CLEAT)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"SWIFT rig benchmark (load average {load:.2f} on {os.cpu_count()} cores)")
    ok = True
    for mode in (24, 21):
        wall, cpu, run = best_of(lambda m=mode: simulate(
            tyre, road, speed=10.0, duration=1.0, x0=0.5, increment=0.01, use_mode=m),
            5, warm_up=True)
        stats = run.stats
        print(f"  1 s at 10 m/s over the 10 mm cleat, USE_MODE {mode}: wall {wall*1e3:6.1f} ms"
              f" ({1.0/wall:5.1f}× real time), CPU {cpu*1e3:6.1f} ms ({1.0/cpu:5.1f}×);"
              f" target ≥ {TARGET_REAL_TIME:g}×: ratio {1.0/cpu/TARGET_REAL_TIME:.2f} (CPU),"
              f" {1.0/wall/TARGET_REAL_TIME:.2f} (wall)  [{stats['steps']} steps of"
              f" {stats['step']*1e3:.2f} ms, {stats['slip_refreshes']} MF refreshes,"
              f" {stats['jacobian_updates']} Jacobians]")
        ok &= 1.0 / cpu >= TARGET_REAL_TIME
    wall, cpu, run = best_of(lambda: simulate(
        tyre, road, speed=10.0, duration=0.2, x0=0.9, increment=0.01), 5, warm_up=True)
    print(f"  2 m run at 10 m/s (0.2 s, USE_MODE 24): wall {wall*1e3:6.1f} ms, CPU"
          f" {cpu*1e3:6.1f} ms; target < {TARGET_RESIMULATION_S*1e3:g} ms: ratio"
          f" {cpu/TARGET_RESIMULATION_S:.2f} (CPU), {wall/TARGET_RESIMULATION_S:.2f} (wall)")
    ok &= cpu < TARGET_RESIMULATION_S
    print("  targets met" if ok else "  TARGET MISSED")
    return 0


if __name__ == "__main__":
    sys.exit(main())
