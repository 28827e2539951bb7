"""MF-Tyre 6.1 turn slip: the spin φ (4.75)–(4.76) and the factors ζ0–ζ8 (4.77)–(4.106).

Pacejka (2012) §4.3.3, as MFeval implements it (readings of models.mf6x.readings):
the spin combines the path curvature φ_t with camber, φ = −φ_t − (1 − ε_γ)·ω·sin γ/V'_c
(4.76 with the road-z-up sign of MFeval), so with turn slip switched on camber acts
through spin even at φ_t = 0; ζ0 = 0 then removes the camber term of S_Hy (4.E27) and
of D_r (4.E47), which ζ4 and ζ8 put back through spin. Three guards where MATLAB MFeval
gives NaN (readings 16–18 of models.mf6x.readings): where ζ7's arccos would see 0/0
(φ_t = 0) its argument is taken as 0 (ζ7 = 1) and clamped to [−1, 1]
(:data:`ZETA7_GUARD`); M_zφ∞ (4.95) is kept ≥ :data:`MZP_INF_MIN` so that D_Drφ (4.94)
is never 0; S_Hyφ is :data:`SHYP_AT_STANDSTILL` where D_Hyφ = 0 (V_cx = 0).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.mf6x.parameters import MF6Parameters
from models.mf6x.readings import signed_eps

Array = np.ndarray

ZETA7_GUARD = 1e-15  # reading 16: |D_rφ| floor inside ζ7's arccos
MZP_INF_MIN = 1e-6   # reading 17: floor of M_zφ∞ (4.95)
SHYP_AT_STANDSTILL = 0.0  # reading 18: S_Hyφ where D_Hyφ = 0 (V_cx = 0)


@dataclass(frozen=True, slots=True)
class Spin:
    phi: Array        # spin φ (4.76), 1/m
    phit: Array       # turn slip φ_t as the formulas see it (readings 6, 13)
    eps_gamma: Array  # ε_γ (4.90)


def _cos_atan(x):
    return 1.0 / np.sqrt(1.0 + x * x)


def spin(p: MF6Parameters, Fz, dfz, alpha, gamma, Vx, omega, phit) -> Spin:
    """(4.75), (4.76), (4.90): the spin of the contact point."""
    eps_gamma = p.PECP1 * (1.0 + p.PECP2 * dfz)                      # (4.90)
    Vsy = -np.tan(alpha) * np.abs(Vx)
    V = np.sqrt(Vx * Vx + Vsy * Vsy)
    slow = np.abs(Vx) < p.VXLOW                                      # V'_c, text p. 184
    Vc_p = np.where(slow, p.VXLOW * np.where(Vx < 0.0, -1.0, 1.0), V)
    psi_dot = -phit * Vc_p                                           # (4.75)
    phi = (psi_dot - (1.0 - eps_gamma) * omega * np.sin(gamma)) / Vc_p  # (4.76)
    return Spin(phi, phit, eps_gamma)


def zeta1(p: MF6Parameters, dfz, kappa, s: Spin) -> Array:
    """(4.105) ζ1 = cos(arctan(B_xφ·R0·φ)),
    (4.106) B_xφ = p_Dxφ1·(1 + p_Dxφ2·df_z)·cos(arctan(p_Dxφ3·κ))."""
    Bxp = p.PDXP1 * (1.0 + p.PDXP2 * dfz) * _cos_atan(p.PDXP3 * kappa)  # (4.106)
    return _cos_atan(Bxp * p.R0 * s.phi)                             # (4.105)


def zeta2(p: MF6Parameters, dfz, alpha, s: Spin) -> Array:
    """(4.77) ζ2 = cos(arctan{B_yφ·(R0|φ| + p_Dyφ4·√(R0|φ|))}) with B_yφ (4.78)."""
    Byp = p.PDYP1 * (1.0 + p.PDYP2 * dfz) * _cos_atan(p.PDYP3 * np.tan(alpha))  # (4.78)
    r_phi = p.R0 * np.abs(s.phi)
    return _cos_atan(Byp * (r_phi + p.PDYP4 * np.sqrt(r_phi)))      # (4.77)


def zeta3(p: MF6Parameters, s: Spin) -> Array:
    """(4.79) ζ3 = cos(arctan(p_Kyφ1·R0²·φ²))."""
    return _cos_atan(p.PKYP1 * p.R0 * p.R0 * s.phi * s.phi)


def zeta4(p: MF6Parameters, b, Kyg0, SVyg, Ky_p, s: Spin) -> Array:
    """(4.84) ζ4 = 1 + S_Hyφ − S_Vyγ/K'_yα with S_Hyφ (4.80), (4.85)–(4.89)."""
    from models.mf6x.pure_slip import cornering_stiffness

    Ky0 = cornering_stiffness(p, b.Fz, b.dpi, 0.0, zeta3(p, s))     # K_yα at γ = 0
    Ky0_p = Ky0 + signed_eps(Ky0)
    sign_v = np.sign(b.Vx)
    CHyp = p.PHYP1                                                   # (4.85)
    DHyp = (p.PHYP2 + p.PHYP3 * b.dfz) * sign_v                     # (4.86)
    EHyp = min(p.PHYP4, 1.0) if b.limits else p.PHYP4                # (4.87) ≤ 1
    KyRp0 = Kyg0 / (1.0 - s.eps_gamma)                               # (4.89)
    with np.errstate(divide="ignore", invalid="ignore"):
        BHyp = KyRp0 / (CHyp * DHyp * Ky0_p)                         # (4.88)
        x = BHyp * p.R0 * s.phi
        SHyp = DHyp * np.sin(CHyp * np.arctan(x - EHyp * (x - np.arctan(x)))) * sign_v  # (4.80)
    SHyp = np.where(np.isfinite(SHyp), SHyp, SHYP_AT_STANDSTILL)     # reading 18
    return 1.0 + SHyp - SVyg / Ky_p                                  # (4.84)


def zeta5(p: MF6Parameters, s: Spin) -> Array:
    """(4.91) ζ5 = cos(arctan(q_Dtφ1·R0·φ))."""
    return _cos_atan(p.QDTP1 * p.R0 * s.phi)


def zeta6(p: MF6Parameters, s: Spin) -> Array:
    """(4.102) ζ6 = cos(arctan(q_Brφ1·R0·φ))."""
    return _cos_atan(p.QBRP1 * p.R0 * s.phi)


def zeta7_8(p: MF6Parameters, Fz, dfz, gamma, muy, Gyk, s: Spin) -> tuple[Array, Array]:
    """ζ7, ζ8 of the residual torque: (4.93)–(4.103) as in the equation manual."""
    R0 = p.R0
    Mzp_inf = np.maximum(p.QCRP1 * np.abs(muy) * R0 * Fz * np.sqrt(Fz / p.Fz0s) * p.LMP,
                         MZP_INF_MIN)                                # (4.95), reading 17
    CDrp = p.QDRP1                                                   # (4.96)
    DDrp = Mzp_inf / np.sin(0.5 * np.pi * CDrp)                      # (4.94)
    Kzgr0 = Fz * R0 * (p.QDZ8 * p.QDZ9 * dfz                         # (4.99), as MFeval
                       + (p.QDZ10 + p.QDZ11 * dfz * np.abs(gamma))) * p.LKZC
    BDrp = Kzgr0 / (CDrp * DDrp * (1.0 - s.eps_gamma))               # (4.98)
    Drp = DDrp * np.sin(CDrp * np.arctan(BDrp * R0 * s.phit))        # (4.93)
    Mzp90 = Mzp_inf * (2.0 / np.pi) * np.arctan(p.QCRP2 * R0 * np.abs(s.phit)) * Gyk  # (4.103)
    ratio = np.clip(Mzp90 / np.maximum(np.abs(Drp), ZETA7_GUARD), -1.0, 1.0)  # reading 16
    zeta7 = (2.0 / np.pi) * np.arccos(ratio)                         # (4.100)
    zeta8 = 1.0 + Drp                                                # (4.101)
    return zeta7, zeta8
