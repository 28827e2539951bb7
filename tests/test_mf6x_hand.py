"""MF-Tyre 6.x at a few operating points, computed by hand: scalar ``math`` through the
equations in order (Pacejka 2012 (4.E1)–(4.E78), paper (A48), (A54)–(A60)), written out
separately from models.mf6x (no numpy, no shared helpers), for pressure ≠ NOMPRES,
camber ≠ 0 and combined slip, with limits on at a speed above VXLOW."""

from __future__ import annotations

import math

import pytest

from models import mf6x
from tests.mf6x_data import synthetic


def sgn(x: float) -> float:
    return 1.0 if x > 0 else (-1.0 if x < 0 else 0.0)


def by_hand(P, Fz, kappa, alpha, gamma, Vx, p):
    eps = 1e-6
    Fz0, Fz0s, R0 = P.FNOMIN, P.FNOMIN * P.LFZO, P.UNLOADED_RADIUS
    dfz = (Fz - Fz0s) / Fz0s                                            # (4.E2a)
    dpi = (p - P.NOMPRES) / P.NOMPRES                                   # (4.E2b)
    Vsy = math.tan(alpha) * abs(Vx)                                     # (4.E3)
    Vc = math.hypot(Vx, Vsy)
    cos_ap = Vx / (Vc + eps)                                            # (4.E6)
    # Fx0
    Cx = P.PCX1 * P.LCX                                                 # (4.E11)
    mux = ((P.PDX1 + P.PDX2 * dfz) * (1 + P.PPX3 * dpi + P.PPX4 * dpi**2)
           * (1 - P.PDX3 * gamma**2) * P.LMUX)                          # (4.E13)
    Dx = mux * Fz                                                       # (4.E12)
    Kx = (Fz * (P.PKX1 + P.PKX2 * dfz) * math.exp(P.PKX3 * dfz)
          * (1 + P.PPX1 * dpi + P.PPX2 * dpi**2) * P.LKX)               # (4.E15)
    Bx = Kx / (Cx * Dx + (eps if Dx >= 0 else -eps))                    # (4.E16)
    SHx = (P.PHX1 + P.PHX2 * dfz) * P.LHX                               # (4.E17)
    SVx = Fz * (P.PVX1 + P.PVX2 * dfz) * P.LVX * P.LMUX                 # (4.E18)
    kx = kappa + SHx                                                    # (4.E10)
    Ex = min((P.PEX1 + P.PEX2 * dfz + P.PEX3 * dfz**2) * (1 - P.PEX4 * sgn(kx)) * P.LEX, 1)
    Fx0 = Dx * math.sin(Cx * math.atan(Bx * kx - Ex * (Bx * kx - math.atan(Bx * kx)))) + SVx

    def fy0(g):
        Ky = (P.PKY1 * Fz0s * (1 + P.PPY1 * dpi) * (1 - P.PKY3 * abs(g))
              * math.sin(P.PKY4 * math.atan(Fz / Fz0s / ((P.PKY2 + P.PKY5 * g * g)
                                                         * (1 + P.PPY2 * dpi)))) * P.LKY)
        SVyg = Fz * (P.PVY3 + P.PVY4 * dfz) * g * P.LKYC * P.LMUY      # (4.E28)
        Kyg0 = Fz * (P.PKY6 + P.PKY7 * dfz) * (1 + P.PPY5 * dpi) * P.LKYC  # (4.E30)
        Ky_p = Ky + (eps if Ky >= 0 else -eps)                          # (4.E39)
        SHy = (P.PHY1 + P.PHY2 * dfz) * P.LHY + (Kyg0 * g - SVyg) / Ky_p  # (4.E27)
        SVy = Fz * (P.PVY1 + P.PVY2 * dfz) * P.LVY * P.LMUY + SVyg      # (4.E29)
        ay = alpha + SHy                                                # (4.E20)
        Cy = P.PCY1 * P.LCY
        muy = ((P.PDY1 + P.PDY2 * dfz) * (1 + P.PPY3 * dpi + P.PPY4 * dpi**2)
               * (1 - P.PDY3 * g * g) * P.LMUY)                         # (4.E23)
        Dy = muy * Fz
        Ey = min((P.PEY1 + P.PEY2 * dfz) * (1 + P.PEY5 * g * g
                                            - (P.PEY3 + P.PEY4 * g) * (1 if ay >= 0 else -1))
                 * P.LEY, 1)                                            # (4.E24)
        By = Ky / (Cy * Dy + (eps if Dy >= 0 else -eps))                # (4.E26)
        Fy0 = Dy * math.sin(Cy * math.atan(By * ay - Ey * (By * ay - math.atan(By * ay)))) + SVy
        return Fy0, muy, Ky, SHy, SVy, By, Cy

    Fy0, muy, Ky, SHy, SVy, By, Cy = fy0(gamma)
    Fy0_g0 = fy0(0.0)[0]
    # combined Fx (4.E50)–(4.E57)
    Bxa = (P.RBX1 + P.RBX3 * gamma**2) * math.cos(math.atan(P.RBX2 * kappa)) * P.LXAL
    Exa = P.REX1 + P.REX2 * dfz

    def G(B, C, E, x):
        return math.cos(C * math.atan(B * x - E * (B * x - math.atan(B * x))))

    Fx = G(Bxa, P.RCX1, Exa, alpha + P.RHX1) / G(Bxa, P.RCX1, Exa, P.RHX1) * Fx0
    # combined Fy (4.E58)–(4.E67)
    Byk = (P.RBY1 + P.RBY4 * gamma**2) * math.cos(math.atan(P.RBY2 * (alpha - P.RBY3))) * P.LYKA
    Eyk = min(P.REY1 + P.REY2 * dfz, 1)
    SHyk = P.RHY1 + P.RHY2 * dfz
    Gyk = G(Byk, P.RCY1, Eyk, kappa + SHyk) / G(Byk, P.RCY1, Eyk, SHyk)
    DVyk = muy * Fz * (P.RVY1 + P.RVY2 * dfz + P.RVY3 * gamma) * math.cos(math.atan(P.RVY4 * alpha))
    SVyk = DVyk * math.sin(P.RVY5 * math.atan(P.RVY6 * kappa)) * P.LVYKA
    Fy = Gyk * Fy0 + SVyk
    # Mz (4.E34)–(4.E47), (A54)–(A60), (4.E71)–(4.E75)
    SHt = P.QHZ1 + P.QHZ2 * dfz + (P.QHZ3 + P.QHZ4 * dfz) * gamma
    at = alpha + SHt
    Ky_p = Ky + (eps if Ky >= 0 else -eps)
    ar = alpha + SHy + SVy / Ky_p                                       # (4.E37)
    Dt = ((P.QDZ1 + P.QDZ2 * dfz) * (1 - P.PPZ1 * dpi) * (1 + P.QDZ3 * gamma + P.QDZ4 * gamma**2)
          * Fz * (R0 / Fz0s) * P.LTR)                                   # (A60)
    Bt = ((P.QBZ1 + P.QBZ2 * dfz + P.QBZ3 * dfz**2) * (1 + P.QBZ4 * gamma + P.QBZ5 * abs(gamma))
          * P.LKY / P.LMUY)                                             # (A58)
    Ct = P.QCZ1
    Et = min((P.QEZ1 + P.QEZ2 * dfz + P.QEZ3 * dfz**2)
             * (1 + (P.QEZ4 + P.QEZ5 * gamma) * (2 / math.pi) * math.atan(Bt * Ct * at)), 1)
    Dr = (Fz * R0 * ((P.QDZ6 + P.QDZ7 * dfz) * P.LRES
                     + ((P.QDZ8 + P.QDZ9 * dfz) * (1 + P.PPZ2 * dpi)
                        + (P.QDZ10 + P.QDZ11 * dfz) * abs(gamma)) * gamma * P.LKZC)
          * P.LMUY * sgn(Vx) * math.cos(alpha))                         # (4.E47)
    Br = P.QBZ9 * P.LKY / P.LMUY + P.QBZ10 * By * Cy                    # (4.E45)
    r2 = (Kx / Ky_p * kappa) ** 2
    at_eq = math.atan(math.sqrt(math.tan(at) ** 2 + r2)) * sgn(at)      # (A55)
    ar_eq = math.atan(math.sqrt(math.tan(ar) ** 2 + r2)) * sgn(ar)      # (A54)
    t = Dt * G(Bt, Ct, Et, at_eq) * cos_ap * P.LFZO                     # (4.E73)
    Mzr = Dr * math.cos(math.atan(Br * ar_eq))                          # (4.E75)
    s = R0 * (P.SSZ1 + P.SSZ2 * Fy / Fz0 + (P.SSZ3 + P.SSZ4 * dfz) * gamma) * P.LS  # (A56)
    Mz = -t * Gyk * Fy0_g0 + Mzr + s * Fx                               # (4.E71)
    # Mx (4.E69), My (A48)
    Mx = R0 * Fz * P.LMX * (P.QSX1 * P.LVMX - P.QSX2 * gamma * (1 + P.PPMX1 * dpi)
                            + P.QSX3 * Fy / Fz0
                            + P.QSX4 * math.cos(P.QSX5 * math.atan((P.QSX6 * Fz / Fz0) ** 2))
                            * math.sin(P.QSX7 * gamma + P.QSX8 * math.atan(P.QSX9 * Fy / Fz0))
                            + P.QSX10 * math.atan(P.QSX11 * Fz / Fz0) * gamma)
    v = Vx / P.LONGVL
    My = (-R0 * Fz0 * P.LMY * (P.QSY1 + P.QSY2 * Fx / Fz0 + P.QSY3 * abs(v) + P.QSY4 * v**4
                               + (P.QSY5 + P.QSY6 * Fz / Fz0) * gamma**2)
          * (Fz / Fz0) ** P.QSY7 * (p / P.NOMPRES) ** P.QSY8)
    return {"Fx0": Fx0, "Fy0": Fy0, "Fx": Fx, "Fy": Fy, "Mz": Mz, "Mx": Mx, "My": My,
            "Kx": Kx, "Ky": Ky, "t": t, "Mzr": Mzr}


POINTS = [
    # Fz, kappa, alpha, gamma, Vx, p
    (4000.0, 0.05, 0.08, 0.03, 20.0, 2.6e5),
    (2500.0, -0.15, -0.12, -0.05, 12.0, 1.8e5),
    (6500.0, 0.2, -0.03, 0.08, 30.0, 3.2e5),
]


@pytest.mark.parametrize("point", POINTS)
def test_hand_computed_points(point) -> None:
    P = synthetic()
    expected = by_hand(P, *point)
    Fz, kappa, alpha, gamma, Vx, p = point
    r = mf6x.evaluate(P, Fz, kappa, alpha, gamma, Vx, p=p)
    for name, value in expected.items():
        assert float(r[name]) == pytest.approx(value, rel=1e-10, abs=1e-9), name
