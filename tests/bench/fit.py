"""Benchmark of measured data and fitting (run by `make bench`; prints, never asserts).

1. A λ-only pure-Fy fit (LCY, LMUY, LEY, LKY, LHY, LVY: 6 factors) to 20 000 points:
   target ≤ 0.5 s on one core.
2. A pure-Fy coefficient fit of the issue's default set (PCY1, PDY1–3, PEY1–4, PKY1–3,
   PHY1–3, PVY1–4: 18 parameters) to 20 000 points: target ≤ 3 s on one core. The
   preset has LHY = LVY = 0 (shifts switched off, so PHY1–2, PVY1–2 act on nothing): the
   fit starts from it with LHY = LVY = 1.
3. Reading 10⁶ rows of TYDEX and of CSV (13 channels): "in seconds".
4. The overlay's residuals for 5 000 points on screen: what the Data tab adds to a
   redraw (explorer.panels.data_overlay.GroupOverlay.score: the model at the group's
   measured rows, residuals and RMS per channel), for an α sweep with κ = 0 and with a
   little measured κ (both evaluated with combined slip, the model at the measured
   inputs): target ≤ 2 ms.
``--quick`` leaves out the 10⁶-row reading.
One core: BLAS is held to one thread (the solver's SVD is the only BLAS work; on a shared
two-core machine a threaded SVD of a 20 000 × 18 Jacobian is ten times slower). Times are
the best of several repeats; the CPU time is printed alongside.
"""

from __future__ import annotations

import os

for _name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import sys  # noqa: E402
import tempfile  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
from _timing import TYRES, best_of  # noqa: E402

from models import load_tyre  # noqa: E402
from models.fit import fit  # noqa: E402
from models.measured import read_data, write_tydex  # noqa: E402
from models.measured.data import MeasuredData  # noqa: E402
from models.measured.synthetic import flat_track_programme, synthetic_measurement  # noqa: E402

TYRE = TYRES / "mf52_205_60R15_car.tir"


def lateral_data(tyre, points: int = 20_000):
    """α sweeps at 4 loads × 3 cambers with ``points`` rows in all (κ = 0)."""
    per_sweep = points // 12
    prog = flat_track_programme(4000.0, kappa_alphas_deg=(), combined_kappas=(),
                                points=per_sweep)
    return synthetic_measurement(tyre, prog, seed=3, drift=0.0)


def main() -> int:
    base = load_tyre(TYRE)
    truth = base.with_params(LMUY=0.9, LKY=1.1, LCY=1.05, LEY=0.85, LHY=0.01, LVY=0.02,
                             PDY1=-1.05, PKY1=-13.8, PEY1=-0.9)
    data = lateral_data(truth)
    n = len(data)
    lam = best_of(lambda: fit(base, data, mode="pure-fy",
                              params=["LCY", "LMUY", "LEY", "LKY", "LHY", "LVY"]), 3)
    r = lam.result.report
    print(f"λ-only fit, 6 factors, {n} points: {lam.wall:.3f} s wall, {lam.cpu:.3f} s CPU, "
          f"{r.evaluations} evaluations (target ≤ 0.5 s) "
          f"{'OK' if lam.wall <= 0.5 else 'MISSED'}  [load {os.getloadavg()[0]:.1f}]")
    shifted = base.with_params(LHY=1.0, LVY=1.0)
    coef_truth = shifted.with_params(PDY1=-1.05, PKY1=-13.8, PEY1=-0.9, PCY1=1.25,
                                     PHY1=0.004, PVY1=0.03)
    coef_data = lateral_data(coef_truth)
    coef = best_of(lambda: fit(shifted, coef_data, mode="pure-fy"), 2)
    r = coef.result.report
    print(f"pure-Fy coefficient fit, {len(r.parameters)} parameters, {n} points: "
          f"{coef.wall:.3f} s wall, {coef.cpu:.3f} s CPU, {r.evaluations} evaluations "
          f"(target ≤ 3 s) {'OK' if coef.wall <= 3.0 else 'MISSED'}  "
          f"[load {os.getloadavg()[0]:.1f}]")
    print(f"  fitted: {', '.join(p.key for p in r.parameters)}")
    print(f"  Fy RMS {r.rms_before['Fy']:.1f} → {r.rms_after['Fy']:.1f} N "
          f"(noise 1 % of Fz ≈ {0.01 * np.sqrt(np.mean(coef_data['Fz'] ** 2)):.1f} N)")
    overlay(base)
    if "--quick" in sys.argv:
        return 0

    # 10⁶ rows through both readers
    big = synthetic_measurement(base, flat_track_programme(4000.0, points=1_000_000 // 23),
                                seed=4)
    rows = len(big)
    with tempfile.TemporaryDirectory() as folder:
        tdx = Path(folder) / "big.tdx"
        tdx.write_text(write_tydex(MeasuredData(big.name, big.channels)))
        csv = Path(folder) / "big.csv"
        keys = ["alpha", "kappa", "gamma", "Fz", "Fx", "Fy", "Mx", "My", "Mz", "Vx",
                "pressure", "time", "run"]
        with open(csv, "w") as out:
            out.write(",".join(keys) + "\n")
            np.savetxt(out, np.column_stack([big[k] for k in keys]), fmt="%.9g",
                       delimiter=",")
        for path in (tdx, csv):
            t = best_of(lambda p=path: read_data(p), 2)
            size = path.stat().st_size / 2**20
            print(f"read {rows} rows of {path.suffix} ({size:.0f} MiB): {t.wall:.2f} s wall, "
                  f"{t.cpu:.2f} s CPU")

    return 0


def overlay(tyre, points: int = 5000) -> None:
    """The Data tab's per-redraw work for one group of ``points`` α-sweep rows."""
    from explorer.panels.data_overlay import GroupOverlay
    from models.measured.sweeps import split_sweeps

    prog = flat_track_programme(4000.0, loads=(1.0,), cambers_deg=(0.0,),
                                kappa_alphas_deg=(), combined_kappas=(), points=points)
    for label, kappa_noise in (("κ = 0", 0.0), ("measured κ ~ 0.001", 1e-3)):
        if kappa_noise:
            prog = dict(prog, kappa=kappa_noise * np.random.default_rng(5).standard_normal(
                prog["kappa"].size))
        data = synthetic_measurement(tyre, prog, seed=6, drift=0.0)
        group = split_sweeps(data).groups[0]
        panel = GroupOverlay(data, group, "Fy", "alpha", 180 / np.pi,
                             evaluated_rows=points, shown_points=points)
        shown = panel.x.size
        t = best_of(lambda p=panel: p.score(tyre), 50, warm_up=True)
        print(f"overlay residuals, {shown} points on screen ({label}; Fy, Mz, Mx): "
              f"{t.wall * 1e3:.2f} ms wall, {t.cpu * 1e3:.2f} ms CPU (target ≤ 2 ms) "
              f"{'OK' if t.wall <= 2e-3 else 'MISSED'}  [load {os.getloadavg()[0]:.1f}]")


if __name__ == "__main__":
    sys.exit(main())
