"""Stored MF-Tyre 6.x outputs: the regression reference of the speed work on models.mf6x.

``python -m tests.mf6x_reference`` writes tests/data/mf6x_reference.npz from the code it
runs; the stored file was written by the implementation before the speed work (main at
8da899d), so tests/test_mf6x_reference.py checks that restructuring models.mf6x changed
no result beyond rounding. The cases cover 6.1 and 6.2, limits on and off, uncombined
and mirrored modes and turn slip, at random points over 1.5× the validity ranges with
F_z = 0, V_x = 0 and V_x < 0 among them.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import numpy as np

from models import mf6x
from tests.mf6x_data import synthetic_params

REFERENCE = Path(__file__).parent / "data" / "mf6x_reference.npz"
POINTS = 256
QUANTITIES = (
    "Fx", "Fy", "Fz", "Mx", "My", "Mz",
    "Fx0", "Fy0", "Fy0_gamma0", "Kx", "Ky", "Kz", "Gxa", "Gyk", "SVyk", "t", "Mzr", "s",
    "Bt", "Dt", "Et", "Dr", "Br", "alpha_t_eq", "alpha_r_eq", "Mz0",
    "Re", "R_omega", "omega", "rho", "Rl", "Cz", "a", "b", "sigma_kappa", "sigma_alpha",
)  # fmt: skip
# name: (FITTYP, use_mode, limits, turn_slip)
CASES = {
    "mf61_limits": (61.0, 4, True, False),
    "mf61_no_limits": (61.0, 4, False, False),
    "mf62_limits": (62.0, 4, True, False),
    "mf62_no_limits": (62.0, 4, False, False),
    "mf61_uncombined": (61.0, 3, True, False),
    "mf61_mirrored": (61.0, -4, True, False),
    "mf61_turn_slip": (61.0, 4, True, True),
}


def inputs(seed: int) -> dict[str, np.ndarray]:
    """Random points over 1.5× the synthetic tyre's ranges, a few special ones first."""
    rng = np.random.default_rng(seed)
    n = POINTS
    x = {
        "Fz": rng.uniform(0.0, 12000.0, n), "kappa": rng.uniform(-0.6, 0.6, n),
        "alpha": rng.uniform(-0.5, 0.5, n), "gamma": rng.uniform(-0.2, 0.2, n),
        "Vx": rng.uniform(-5.0, 40.0, n), "p": rng.uniform(1.0e5, 4.5e5, n),
        "phit": rng.uniform(-0.3, 0.3, n),
    }  # fmt: skip
    x["Fz"][:3] = 0.0
    x["Vx"][3:6] = 0.0
    x["Vx"][6:9] = rng.uniform(0.05, 0.9, 3)  # below VXLOW
    x["phit"][:12] = 0.0
    return x


def evaluate(case: str) -> dict[str, np.ndarray]:
    """The QUANTITIES of ``case`` from the code that runs."""
    fittyp, use_mode, limits, turn_slip = CASES[case]
    prepared = mf6x.prepare(synthetic_params(FITTYP=fittyp))
    x = inputs(list(CASES).index(case))
    result = mf6x.evaluate(prepared, x["Fz"], x["kappa"], x["alpha"], x["gamma"], x["Vx"],
                           p=x["p"], phit=x["phit"] if turn_slip else None,
                           use_mode=use_mode, limits=limits, turn_slip=turn_slip)
    return {q: np.array(result[q], dtype=float) for q in QUANTITIES if q in result}


def main() -> int:
    REFERENCE.parent.mkdir(exist_ok=True)
    stored: dict[str, Any] = {f"{case}/{q}": v for case in CASES
                              for q, v in evaluate(case).items()}
    with np.errstate(all="ignore"):
        np.savez_compressed(REFERENCE, **stored)
    print(f"wrote {REFERENCE} ({len(stored)} arrays)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
