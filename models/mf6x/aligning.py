"""MF-Tyre 6.x aligning torque: pure M_z0 (4.E31)–(4.E49) and combined M_z (4.E71)–(4.E78).

As MFeval (readings 9, 10): D_t by (A60), B_t by (A58), the equivalent slip angles by
(A54)/(A55), s by (A56); t of combined slip times λFz0, its M_zr without cos α'. D_t and
D_r use the load max(F_z, FZMIN) with limits on (reading 8).
"""

from __future__ import annotations

import numpy as np

from models.fast_trig import cos_c_arctan, magic_cosine
from models.mf6x import turn_slip
from models.mf6x.parameters import MF6Parameters
from models.mf6x.pure_slip import Basic
from models.mf6x.readings import EPS, TRAIL_TIMES_LFZO, is_number, sign0, times
from models.weighting import cos_arctan

Array = np.ndarray

TWO_OVER_PI = 2.0 / np.pi


def _guarded(x):
    """λ*_μy of B_t, B_r pushed EPS away from 0 (sign kept): λμy = 0 gives no division by 0."""
    return x if np.all(np.abs(x) >= EPS) else np.where(np.asarray(x) >= 0, np.maximum(x, EPS),
                                                       np.minimum(x, -EPS))


def coefficients(p: MF6Parameters, b: Basic, Fz_trail: Array, lat: dict[str, Array],
                 spin: turn_slip.Spin | None, Gyk: Array | None = None) -> dict[str, Array]:
    """B_t … D_r of (4.E34)–(4.E47) from the pure lateral force quantities."""
    dfz, dpi, gamma = b.dfz, b.dpi, b.gamma
    SHt = p.QHZ1 + p.QHZ2 * dfz + (p.QHZ3 + p.QHZ4 * dfz) * gamma            # (4.E35)
    SHf = lat["SHy"] + lat["SVy"] / lat["Ky_prime"]                          # (4.E38)
    alpha_r = b.alpha + SHf                                                  # (4.E37)
    alpha_t = b.alpha + SHt                                                  # (4.E34)
    if spin is None:
        zeta0, zeta2, zeta5, zeta6, zeta7, zeta8 = 1.0, 1.0, 1.0, 1.0, 1.0, 1.0  # reading 5
    else:
        zeta0, zeta2 = 0.0, lat["zeta2"]                                     # (4.83)
        zeta5, zeta6 = turn_slip.zeta5(p, spin), turn_slip.zeta6(p, spin)   # (4.91), (4.102)
        zeta7, zeta8 = turn_slip.zeta7_8(p, Fz_trail, dfz, gamma, lat["muy"], Gyk, spin)
    LMUY_s = _guarded(b.LMUY_s)
    Dt = times((p.QDZ1 + p.QDZ2 * dfz) * (1.0 - p.PPZ1 * dpi)               # (A60)
               * (1.0 + p.QDZ3 * gamma + p.QDZ4 * gamma * gamma)
               * Fz_trail, p.R0 / p.Fz0s, p.LTR, zeta5)
    Bt = times((p.QBZ1 + p.QBZ2 * dfz + p.QBZ3 * dfz * dfz)                 # (A58)
               * (1.0 + p.QBZ4 * gamma + p.QBZ5 * np.abs(gamma)), p.LKY / LMUY_s)
    Ct = p.QCZ1                                                              # (4.E41)
    Et = (p.QEZ1 + p.QEZ2 * dfz + p.QEZ3 * dfz * dfz) * (                    # (4.E44)
        1.0 + (p.QEZ4 + p.QEZ5 * gamma) * TWO_OVER_PI * np.arctan(Bt * Ct * alpha_t))
    if b.limits:
        Et = np.minimum(Et, 1.0)                                             # ≤ 1, reading 8
    Dr = times(Fz_trail * (times(p.QDZ6 + p.QDZ7 * dfz, p.LRES, zeta2)      # (4.E47)
                           + times(((p.QDZ8 + p.QDZ9 * dfz) * (1.0 + p.PPZ2 * dpi)
                                    + (p.QDZ10 + p.QDZ11 * dfz) * np.abs(gamma))
                                   * gamma, p.LKZC, zeta0))
               * b.cos_alpha, p.R0, b.LMUY_s, sign0(b.Vx))
    if not (is_number(zeta8) and zeta8 == 1.0):
        Dr = Dr + zeta8 - 1.0                                                # (4.E47) + ζ8 − 1
    Br = times(p.QBZ9 * p.LKY / LMUY_s + p.QBZ10 * lat["By"] * lat["Cy"], zeta6)  # (4.E45)
    Cr = zeta7                                                               # (4.E46)
    return {
        "alpha_t": alpha_t, "alpha_r": alpha_r, "Bt": Bt, "Ct": np.asarray(Ct), "Dt": Dt,
        "Et": Et, "SHt": SHt, "SHf": SHf, "SHr": SHf,  # S_Hf (4.E38) is 5.2's S_Hr (46)
        "Br": Br, "Cr": np.asarray(Cr), "Dr": Dr,
    }  # fmt: skip


def _cos_cr_arctan(Cr, x):
    """cos(C_r·arctan x) of (4.E36)/(4.E75); C_r = ζ7 = 1 without turn slip, where it is
    1/√(1 + x²) (one square root instead of arctan and tan)."""
    if is_number(Cr) and Cr == 1.0:
        return cos_arctan(x)
    return cos_c_arctan(Cr, x)


def pure_aligning(c: dict[str, Array], b: Basic, Fy0_gamma0: Array) -> dict[str, Array]:
    """(4.E31) M_z0 = M'_z0 + M_zr0, M'_z0 = −t0·F_y0(γ = 0) (4.E32), t0 (4.E33), M_zr0 (4.E36)."""
    t0 = magic_cosine(c["Bt"], c["Ct"], c["Dt"], c["Et"], c["alpha_t"]) * b.cos_alpha_p  # (4.E33)
    Mzr0 = c["Dr"] * _cos_cr_arctan(c["Cr"], c["Br"] * c["alpha_r"]) * b.cos_alpha_p  # (4.E36)
    return {"t0": t0, "Mzr0": Mzr0, "Mz0": -t0 * Fy0_gamma0 + Mzr0}


def equivalent_slip_angle(alpha_x: Array, ratio_kappa_sq: Array) -> Array:
    """(A54)/(A55) α_eq = arctan√(tan²α + (K_xκ/K'_yα)²κ²)·sgn α, MATLAB sgn (sgn 0 = 0)."""
    tan_a = np.tan(alpha_x)
    return np.arctan(np.sqrt(tan_a * tan_a + ratio_kappa_sq)) * sign0(alpha_x)


def aligning_torque(p: MF6Parameters, b: Basic, c: dict[str, Array], Kx: Array,
                    Ky_p: Array, Fx: Array, Fy: Array, Fy0_gamma0: Array, Gyk: Array
                    ) -> dict[str, Array]:
    """(4.E71) M_z = −t·F'_y + M_zr + s·F_x at the equivalent slip angles."""
    ratio = Kx / Ky_p * b.kappa
    ratio_sq = ratio * ratio
    alpha_r_eq = equivalent_slip_angle(c["alpha_r"], ratio_sq)              # (A54)
    alpha_t_eq = equivalent_slip_angle(c["alpha_t"], ratio_sq)              # (A55)
    s = times(p.SSZ1 + p.SSZ2 * (Fy / p.Fz0) + (p.SSZ3 + p.SSZ4 * b.dfz) * b.gamma,  # (A56)
              p.R0, p.LS)
    Mzr = c["Dr"] * _cos_cr_arctan(c["Cr"], c["Br"] * alpha_r_eq)           # (4.E75)
    Fy_prime = Gyk * Fy0_gamma0                                              # (4.E74)
    t = magic_cosine(c["Bt"], c["Ct"], c["Dt"], c["Et"], alpha_t_eq) * b.cos_alpha_p  # (4.E73)
    if TRAIL_TIMES_LFZO:
        t = times(t, p.LFZO)                                                 # reading 10
    if not (is_number(b.smooth) and b.smooth == 1.0):
        t, Mzr = t * b.smooth, Mzr * b.smooth                                # reading 6
    Mz = -t * Fy_prime + Mzr + s * Fx                                        # (4.E71), (4.E72)
    return {
        "alpha_t_eq": alpha_t_eq, "alpha_r_eq": alpha_r_eq, "t": t, "Mzr": Mzr,
        "Fy_prime": Fy_prime, "s": s, "Mz_combined": Mz,
    }  # fmt: skip


def aligning_stiffness(c: dict[str, Array], b: Basic, Ky: Array) -> Array:
    """K_zα = −t0(α = 0)·K_yα (cf. 5.2 (55)): the trail at α_t = S_Ht, cos α' = 1."""
    alpha_t0 = c["SHt"]
    return -magic_cosine(c["Bt"], c["Ct"], c["Dt"], c["Et"], alpha_t0) * Ky
