"""Slip forces for the rigid-ring model: MF-Tyre 5.2 through ``Tyre.evaluate``, linearised.

The time integration needs the slip forces thousands of times per simulated second, and one
``Tyre.evaluate`` call costs a fraction of a millisecond whatever its size. So the forces
are taken from the Magic Formula at an operating point (Fz, κ, α) together with their
first and second derivatives — one vectorised call on ten points, central differences
(mixed ones one-sided) — and used as a Taylor expansion until the state has moved more than
:data:`REFRESH` from the point; then the expansion is rebuilt there. At a steady state
the expansion point *is* the state, so the forces equal the MF steady state exactly (no
Magic Formula is written here).
"""

from __future__ import annotations

import math

import numpy as np

from models.swift.contact import adhesion_level, full_sliding_slips

# What the linearisation returns, in this order.
OUTPUTS = ("Fx", "Fy", "Mz", "My", "Mx")
# Half steps of the central differences: load [N], κ [-], α [rad].
DIFF_STEPS = (2.0, 1e-5, 1e-5)
# Rebuild the expansion when the load, κ or α left the band a + b·|value at the point|.
REFRESH = {"Fz": (300.0, 0.08), "kappa": (0.003, 0.08), "alpha": (0.003, 0.08)}


class SlipForces:
    """MF forces and moments around an operating point, cheap to evaluate between refreshes.

    ``use_mode`` is the steady-state MF mode (1–4, sign = mirroring), ``gamma`` the camber
    of the rim [rad], ``Vx`` the forward speed for the speed terms of My (84).
    """

    __slots__ = ("F0", "H", "J", "K", "Vx", "alpha_sl", "gamma", "kappa_sl", "m", "point", "q_amin",
                 "refreshes", "rows", "tol", "tyre", "use_mode")

    def __init__(self, tyre, use_mode: int, gamma: float, Vx: float, q_amin: float) -> None:
        self.tyre = tyre
        self.use_mode = use_mode
        self.gamma = float(gamma)
        self.Vx = float(Vx)
        self.q_amin = float(q_amin)
        self.point = (math.nan, math.nan, math.nan)
        self.F0 = [0.0] * len(OUTPUTS)
        self.J = [[0.0, 0.0, 0.0] for _ in OUTPUTS]  # ∂F/∂(Fz, κ, α)
        self.H = [[0.0, 0.0, 0.0] for _ in OUTPUTS]  # ½·∂²F/∂(Fz², κ², α²)
        self.K = [[0.0, 0.0, 0.0] for _ in OUTPUTS]  # ∂²F/∂(Fz∂κ, Fz∂α, κ∂α)
        # per output, F0, J, H and K in the order :meth:`output` reads them (one tuple:
        # the integration evaluates the expansion thousands of times per second)
        self.rows: list[tuple[float, ...]] = [(0.0,) * 10 for _ in OUTPUTS]
        self.tol: tuple[float, ...] = (0.0, 0.0, 0.0)
        self.kappa_sl = self.alpha_sl = 1.0
        self.m = 1.0
        self.refreshes = 0

    def refresh(self, Fz: float, kappa: float, alpha: float) -> None:
        """Rebuild the expansion at (Fz, κ, α) with one vectorised ``Tyre.evaluate``."""
        dF, dk, da = DIFF_STEPS
        Fz = max(float(Fz), 0.0)
        if not (math.isfinite(Fz) and math.isfinite(kappa) and math.isfinite(alpha)):
            raise FloatingPointError(
                f"SWIFT slip forces at a non-finite operating point (Fz {Fz:g} N, κ {kappa:g}, "
                f"α {alpha:g}): the state left the model's range")
        dF = max(dF, 1e-9 * Fz)  # a load step that survives rounding at any load
        lo = max(Fz - dF, 0.0)
        if not Fz + dF > lo:  # Fz so large (or inf/NaN) that the step dF vanishes in it
            raise ValueError(f"vertical load Fz = {Fz:.3g} N is beyond any tyre (the road "
                             "rises far into the wheel?): the run is stopped")
        fz = np.array([Fz, Fz + dF, lo, Fz, Fz, Fz, Fz, Fz + dF, Fz + dF, Fz])
        k = np.array([kappa, kappa, kappa, kappa + dk, kappa - dk, kappa, kappa, kappa + dk,
                      kappa, kappa + dk])
        a = np.array([alpha, alpha, alpha, alpha, alpha, alpha + da, alpha - da, alpha,
                      alpha + da, alpha + da])
        r = self.tyre.evaluate(fz, k, a, self.gamma, Vx=self.Vx, use_mode=self.use_mode)
        spans = (Fz + dF - lo, 2.0 * dk, 2.0 * da)
        centred = lo == Fz - dF  # at a load below dF the load curvature is left out
        for i, name in enumerate(OUTPUTS):
            v = np.asarray(r[name], dtype=float).tolist()
            J, H, K = self.J[i], self.H[i], self.K[i]
            self.F0[i] = v[0]
            J[0] = (v[1] - v[2]) / spans[0]
            J[1] = (v[3] - v[4]) / spans[1]
            J[2] = (v[5] - v[6]) / spans[2]
            H[0] = 0.5 * (v[1] + v[2] - 2.0 * v[0]) / (dF * dF) if centred else 0.0
            H[1] = 0.5 * (v[3] + v[4] - 2.0 * v[0]) / (dk * dk)
            H[2] = 0.5 * (v[5] + v[6] - 2.0 * v[0]) / (da * da)
            K[0] = (v[7] - v[1] - v[3] + v[0]) / (dF * dk)
            K[1] = (v[8] - v[1] - v[5] + v[0]) / (dF * da)
            K[2] = (v[9] - v[3] - v[5] + v[0]) / (dk * da)
        self.rows = [(self.F0[i], J[0], H[0], K[0], K[1], J[1], H[1], K[2], J[2], H[2])
                     for i, (J, H, K) in enumerate(zip(self.J, self.H, self.K, strict=True))]
        self.point = (Fz, float(kappa), float(alpha))
        self.tol = tuple(a0 + b * abs(v) for (a0, b), v in
                         zip(REFRESH.values(), self.point, strict=True))
        # adhesion level (232)–(233) at this point, from the MF's own peak and stiffness
        Dx, Kx = _first(r, "Dx"), _first(r, "Kx")
        Dy, Ky = _first(r, "Dy"), _first(r, "Ky")
        self.kappa_sl, self.alpha_sl = full_sliding_slips(Dx, Kx, Dy, Ky)
        self.m = adhesion_level(kappa, math.tan(alpha), self.kappa_sl, self.alpha_sl,
                                self.q_amin)
        self.refreshes += 1

    def stale(self, Fz: float, kappa: float, alpha: float) -> bool:
        """True when (Fz, κ, α) has left the band around the expansion point.

        Off the road (Fz ≤ 0, expansion made off the road) nothing is stale: no force.
        """
        p, tol = self.point, self.tol
        if p[0] != p[0]:
            return True
        if Fz <= 0.0 and p[0] <= 0.0:
            return False
        return (abs(Fz - p[0]) > tol[0] or abs(kappa - p[1]) > tol[1]
                or abs(alpha - p[2]) > tol[2])

    def forces(self, Fz: float, kappa: float, alpha: float) -> list[float]:
        """The expansion at (Fz, κ, α): [Fx, Fy, Mz, My, Mx] (0 at Fz ≤ 0, lift-off)."""
        if Fz <= 0.0:
            return [0.0] * len(OUTPUTS)
        p = self.point
        d0, d1, d2 = Fz - p[0], kappa - p[1], alpha - p[2]
        return [self.output(i, d0, d1, d2) for i in range(len(OUTPUTS))]

    def output(self, i: int, d0: float, d1: float, d2: float) -> float:
        """Output ``i`` (of OUTPUTS) at the offsets (ΔFz, Δκ, Δα) from the point: the
        second-order expansion, the one place it is written (the integration calls it)."""
        F0, Jz, Hz, Kzk, Kza, Jk, Hk, Kka, Ja, Ha = self.rows[i]
        return (F0 + (Jz + Hz * d0 + Kzk * d1 + Kza * d2) * d0
                + (Jk + Hk * d1 + Kka * d2) * d1 + (Ja + Ha * d2) * d2)

    def exact(self, Fz, kappa, alpha):
        """The Magic Formula itself at (Fz, κ, α) (vectorised), as a dict of OUTPUTS."""
        r = self.tyre.evaluate(Fz, kappa, alpha, self.gamma, Vx=self.Vx,
                               use_mode=self.use_mode)
        return {name: np.asarray(r[name], dtype=float) for name in OUTPUTS}


def _first(result, name: str) -> float:
    try:
        return float(np.ravel(result[name])[0])
    except (KeyError, IndexError):
        return 0.0
