"""Synthetic flat-track measurements made from a tyre model (no measured data set that may
be redistributed is known; see presets/data/README.md).

:func:`flat_track_programme` lays out the sweeps a real flat-track test has — α sweeps
(0 → +α_max → −α_max → 0) at several loads and cambers with κ = 0, κ sweeps at a few slip
angles with γ = 0, and a few combined runs (α sweeps at a fixed κ) — as time series
sampled at ``rate``. :func:`synthetic_measurement` evaluates a tyre on it and adds what a
rig adds: load variation around each level (an input, measured exactly), white noise on
forces (``noise`` × Fz, default 1 %) and moments (``noise`` × Fz × 20 mm), and a slow linear
drift of the force zero over the whole test (``drift`` × FNOMIN at the end).
"""

from __future__ import annotations

import math

import numpy as np

from models.measured.data import MeasuredData, finalise

MOMENT_ARM = 0.02  # m: moment noise = force noise × this arm


def _alpha_path(alpha_max: float, n: int) -> np.ndarray:
    """0 → +α_max → −α_max → 0 (the triangle a slip-angle sweep drives)."""
    t = np.linspace(0.0, 4.0, n)
    return alpha_max * np.where(t < 1, t, np.where(t < 3, 2 - t, t - 4))


def flat_track_programme(
    fnomin: float,
    *,
    loads: tuple[float, ...] = (0.5, 1.0, 1.5, 2.0),
    cambers_deg: tuple[float, ...] = (0.0, 2.0, 4.0),
    alpha_max_deg: float = 12.0,
    kappa_max: float = 0.2,
    kappa_alphas_deg: tuple[float, ...] = (0.0, 3.0, 6.0),
    kappa_loads: tuple[float, ...] = (0.5, 1.0, 1.5),
    combined_kappas: tuple[float, ...] = (-0.05, 0.05),
    points: int = 301,
    speed: float = 60 / 3.6,
    pressure: float = 220e3,
) -> dict[str, np.ndarray]:
    """Inputs of the test (SI), one row per sample, with a run number per sweep."""
    runs: list[dict[str, np.ndarray]] = []

    def add(Fz, kappa, alpha, gamma):
        n = max(np.size(Fz), np.size(kappa), np.size(alpha), np.size(gamma))
        runs.append({k: np.broadcast_to(np.asarray(v, float), (n,)).copy()
                     for k, v in (("Fz", Fz), ("kappa", kappa), ("alpha", alpha),
                                  ("gamma", gamma))})

    alpha_max = math.radians(alpha_max_deg)
    for camber in cambers_deg:
        for load in loads:
            add(load * fnomin, 0.0, _alpha_path(alpha_max, points), math.radians(camber))
    for alpha in kappa_alphas_deg:
        for load in kappa_loads:
            add(load * fnomin, _alpha_path(kappa_max, points), math.radians(alpha), 0.0)
    for kappa in combined_kappas:
        add(fnomin, kappa, _alpha_path(alpha_max, points), 0.0)
    out = {k: np.concatenate([r[k] for r in runs]) for k in ("Fz", "kappa", "alpha", "gamma")}
    out["run"] = np.concatenate([np.full(len(r["Fz"]), i + 1.0) for i, r in enumerate(runs)])
    n = out["Fz"].size
    out["Vx"] = np.full(n, speed)
    out["pressure"] = np.full(n, pressure)
    out["time"] = np.arange(n) * 0.02  # 50 Hz
    return out


def synthetic_measurement(
    tyre,
    programme: dict[str, np.ndarray] | None = None,
    *,
    noise: float = 0.01,
    load_variation: float = 0.01,
    drift: float = 0.003,
    seed: int = 2026,
    name: str = "<synthetic>",
) -> MeasuredData:
    """``tyre`` evaluated on ``programme`` (default :func:`flat_track_programme` at the
    tyre's FNOMIN) with load variation, noise and drift as the module text says."""
    rng = np.random.default_rng(seed)
    prog = dict(programme or flat_track_programme(float(tyre.params["FNOMIN"])))
    n = prog["Fz"].size
    Fz = prog["Fz"] * (1.0 + load_variation * rng.standard_normal(n))
    result = tyre.evaluate(Fz, prog["kappa"], prog["alpha"], prog["gamma"], prog["Vx"],
                           use_mode=4)
    fnomin = float(tyre.params["FNOMIN"])
    ramp = np.linspace(0.0, 1.0, n) * drift * fnomin
    channels = {k: prog[k].copy() for k in ("kappa", "alpha", "gamma", "Vx", "pressure",
                                             "time", "run")}
    channels["Fz"] = Fz
    for force in ("Fx", "Fy"):
        channels[force] = (np.asarray(result[force]) + noise * Fz * rng.standard_normal(n)
                           + ramp)
    for moment in ("Mx", "My", "Mz"):
        channels[moment] = (np.asarray(result[moment])
                            + noise * Fz * MOMENT_ARM * rng.standard_normal(n))
    return finalise(name, channels)
