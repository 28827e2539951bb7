"""Benchmark of MF-Tyre 6.x (models.mf6x) against MF-Tyre 5.2 in the same run (run by
`make bench`; prints, never asserts).

1. 10⁶ combined-slip points (random loads, slips, camber, pressure inside the validity
   ranges of the MF 6.1 example file, or the manual's tyre with 6.x terms when ../shared
   is absent), outputs only, for 6.x and for 5.2 on the same parameters: target 6.x
   throughput ≥ 0.8× 5.2's. The two are timed interleaved, best of several repeats.
2. The intermediates of the same 10⁶ points (R_e, the loaded radius, …), with the 6.2
   loaded-radius solve timed on its own (counted separately, as the issue asks).
3. A GUI-sized batch: six 500-point curves as one (6, 500) call.
"""

from __future__ import annotations

import sys

import numpy as np
from _timing import ROOT, best_of

from models import mf6x, mf52
from models.tir import read_tir

TIR6 = ROOT.parent / "shared" / "tyre-files" / "tir6"
MF61 = TIR6 / "mfeval_mf61_example_pressure_turnslip_crlf.tir"
MF62 = TIR6 / "mfeval_mf62_example_pressure_camber_radius_crlf.tir"
TARGET_RATIO = 0.8


def _params(path) -> tuple[dict, str]:
    if path.is_file():
        return read_tir(path).numeric_params(), path.name
    sys.path.insert(0, str(ROOT))
    from tests.mf6x_data import synthetic_params

    return synthetic_params(), "the manual's tyre with 6.x terms (../shared absent)"


def main() -> int:
    params, name = _params(MF61)
    p6, p5 = mf6x.prepare(params), mf52.prepare(params)
    rng = np.random.default_rng(2010)
    n = 1_000_000
    Fz = rng.uniform(500.0, 9000.0, n)
    kappa = rng.uniform(-0.5, 0.5, n)
    alpha = rng.uniform(-0.4, 0.4, n)
    gamma = rng.uniform(-0.08, 0.1, n)
    pres = rng.uniform(p6.PRESMIN if np.isfinite(p6.PRESMIN) else 1.8e5,
                       p6.PRESMAX if np.isfinite(p6.PRESMAX) else 3.5e5, n)
    print(f"parameters: {name}")
    mf6x.evaluate(p6, Fz[:1000], kappa[:1000], alpha[:1000], gamma[:1000], p=pres[:1000])

    def run6():
        return mf6x.evaluate(p6, Fz, kappa, alpha, gamma, p=pres)

    def run5():
        return mf52.evaluate(p5, Fz, kappa, alpha, gamma)

    wall6 = wall5 = cpu6 = cpu5 = float("inf")
    for _ in range(5):  # interleaved: both see the same load of the shared machine
        t6, t5 = best_of(run6, 1), best_of(run5, 1)
        wall6, cpu6 = min(wall6, t6.wall), min(cpu6, t6.cpu)
        wall5, cpu5 = min(wall5, t5.wall), min(cpu5, t5.cpu)
    print(f"combined slip, 10^6 points: MF 6.x {wall6 * 1e3:7.1f} ms (cpu {cpu6 * 1e3:.1f} ms)"
          f" {n / wall6 / 1e6:5.2f} M/s;  MF 5.2 {wall5 * 1e3:7.1f} ms (cpu "
          f"{cpu5 * 1e3:.1f} ms) {n / wall5 / 1e6:5.2f} M/s")
    print(f"6.x/5.2 throughput: {wall5 / wall6:4.2f} by wall time, {cpu5 / cpu6:4.2f} by CPU "
          f"time (target ≥ {TARGET_RATIO})")

    rest = best_of(lambda: run6()["Re"], 3)
    print(f"10^6 points with every intermediate (6.1 radius): {rest.wall * 1e3:7.1f} ms")

    params62, name62 = _params(MF62)
    p62 = mf6x.prepare({**params62, "FITTYP": 62.0})
    r = mf6x.evaluate(p62, Fz, kappa, alpha, gamma, p=pres)
    Fx, Fy = np.asarray(r.Fx), np.asarray(r.Fy)
    dpi = (pres - p62.NOMPRES) / p62.NOMPRES
    _, Romega, omega = mf6x.radius.effective_rolling_radius(p62, Fz, kappa, p62.LONGVL, dpi)
    solve = best_of(lambda: mf6x.radius.loaded_radius_62(p62, Fz, gamma, Fx, Fy, omega,
                                                         Romega, dpi), 3)
    print(f"6.2 loaded-radius solve, 10^6 points ({name62}): {solve.wall * 1e3:7.1f} ms "
          f"(cpu {solve.cpu * 1e3:.1f} ms)")

    loads = np.array([1000.0, 2500.0, 4000.0, 5500.0, 7000.0, 8500.0])[:, None]
    a = np.linspace(-0.3, 0.3, 500)
    gui6 = best_of(lambda: mf6x.evaluate(p6, loads, 0.0, a, 0.0), 100)
    gui5 = best_of(lambda: mf52.evaluate(p5, loads, 0.0, a, 0.0), 100)
    print(f"GUI batch, one (6, 500) call: MF 6.x {gui6.wall * 1e3:6.3f} ms, "
          f"MF 5.2 {gui5.wall * 1e3:6.3f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
