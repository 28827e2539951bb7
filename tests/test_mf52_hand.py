"""MF-Tyre 5.2 against hand calculations for the manual's example tyre 205/60 R15.

Every expected value is computed here with the ``math`` module, one printed equation of
the manual per line (numbers in the comments), from the parameter values printed in the
manual's 'Tire Property File Example' (copied below as literals, so neither the reader
nor the vectorised model is used to make the expectations). Readings of
docs/readings.md are marked "note".

Tolerance: the note guards C·D in (25), (37) and K_y in (46), (81)–(82) with a signed
1e-6, which moves B by about 1e-6/(C·D) ≈ 1e-10 relative; REL = 1e-8 leaves that room
and still catches any wrong term (a wrong term changes a value by far more than 1e-8).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from models import load_tyre
from tests.conftest import MANUAL_TYRE

# The manual's example tyre (presets/tyres/swift_205_60R15_manual.tir), SI.
FZ0, R0, LONGVL, CZ = 4000.0, 0.3135, 16.667, 196261.0
BREFF, DREFF, FREFF = 9.0, 0.23, 0.01
L = dict(LFZO=1, LCX=1, LMUX=1, LEX=1, LKX=1, LHX=0, LVX=0, LGAX=1, LCY=1, LMUY=1, LEY=1,
         LKY=1, LHY=0, LVY=0, LGAY=1, LTR=1, LRES=0, LGAZ=1, LXAL=1, LYKA=1, LVYKA=1, LS=1,
         LSGKP=1, LSGAL=1, LMX=1, LVMX=1, LMY=1)  # fmt: skip
PCX1, PDX1, PDX2, PDX3 = 1.6846, 1.2096, -0.03705, 0.0
PEX1, PEX2, PEX3, PEX4 = 0.34446, 0.095439, -0.020488, 0.0
PKX1, PKX2, PKX3 = 21.512, -0.16314, 0.24502
PHX1, PHX2, PVX1, PVX2 = -0.0016331, 0.001517, 0.0, 0.0
RBX1, RBX2, RCX1, REX1, REX2, RHX1 = 12.35, -10.767, 1.0918, 0.0, 0.0, 0.0066313
PTX1, PTX2, PTX3 = 1.0, 0.0, 0.0
QSX1, QSX2, QSX3 = 0.0, 0.0, 0.0
PCY1, PDY1, PDY2, PDY3 = 1.1931, -0.99006, 0.14522, -11.231
PEY1, PEY2, PEY3, PEY4 = -1.0026, -0.53683, -0.083107, -4.7866
PKY1, PKY2, PKY3 = -14.946, 2.1297, -0.028283
PHY1, PHY2, PHY3 = 0.0033518, -0.00053863, 0.07452
PVY1, PVY2, PVY3, PVY4 = 0.044552, -0.023557, -0.53156, 0.03923
RBY1, RBY2, RBY3, RCY1, REY1, REY2 = 6.461, 4.1957, -0.015164, 1.0812, 0.0, 0.0
RHY1, RHY2 = 0.0086257, 0.0
RVY1, RVY2, RVY3, RVY4, RVY5, RVY6 = 0.053266, -0.073458, 0.51728, 35.444, 1.9, -10.715
PTY1, PTY2 = 1.0, 1.0
QSY1, QSY2, QSY3, QSY4 = 0.01, 0.0, 0.0, 0.0
QBZ1, QBZ2, QBZ3, QBZ4, QBZ5, QBZ9, QBZ10 = 8.9644, -1.1064, -0.8422, 0.0, -0.22733, 18.465, 0
QCZ1 = 1.1805
QDZ1, QDZ2, QDZ3, QDZ4 = 0.099556, -0.00074773, 0.0065197, 13.053
QDZ6, QDZ7, QDZ8, QDZ9 = -0.0079448, 0.00019609, -0.29569, -0.0089855
QEZ1, QEZ2, QEZ3, QEZ4, QEZ5 = -1.6085, -0.3592, 0.0, 0.17433, -0.8957
QHZ1, QHZ2, QHZ3, QHZ4 = 0.0067668, -0.0018847, 0.14697, 0.0042775
SSZ1, SSZ2, SSZ3, SSZ4 = 0.043285, 0.0013747, 0.73146, -0.23758


REL = 1e-8


def sgn(x: float) -> float:
    return 1.0 if x >= 0 else -1.0  # note: sgn(0) = +1


def mf_sin(B: float, C: float, D: float, E: float, x: float) -> float:
    return D * math.sin(C * math.atan(B * x - E * (B * x - math.atan(B * x))))  # (12)


def mf_cos(B: float, C: float, D: float, E: float, x: float) -> float:
    return D * math.cos(C * math.atan(B * x - E * (B * x - math.atan(B * x))))  # (13)


def hand(Fz: float, kappa: float, alpha: float, gamma: float, Vx: float = LONGVL) -> dict:
    """The manual's equations (14)–(89), scalar, in the order printed."""
    h: dict[str, float] = {}
    Fz0s = FZ0 * L["LFZO"]                                                 # (15)
    dfz = (Fz - Fz0s) / Fz0s                                               # (14)
    # --- pure longitudinal (16)–(27)
    gx = gamma * L["LGAX"]                                                 # (19)
    SHx = (PHX1 + PHX2 * dfz) * L["LHX"]                                   # (26)
    kx = kappa + SHx                                                       # (18)
    Cx = PCX1 * L["LCX"]                                                   # (20)
    mux = (PDX1 + PDX2 * dfz) * (1 - PDX3 * gx**2) * L["LMUX"]             # (22)
    Dx = mux * Fz                                                          # (21)
    Ex = min((PEX1 + PEX2 * dfz + PEX3 * dfz**2) * (1 - PEX4 * sgn(kx)) * L["LEX"], 1)  # (23)
    Kx = Fz * (PKX1 + PKX2 * dfz) * math.exp(PKX3 * dfz) * L["LKX"]        # (24)
    Bx = Kx / (Cx * Dx)                                                    # (25)
    SVx = Fz * (PVX1 + PVX2 * dfz) * L["LVX"] * L["LMUX"]                  # (27)
    Fx0 = mf_sin(Bx, Cx, Dx, Ex, kx) + SVx                                 # (17)
    # --- pure lateral (28)–(39)
    gy = gamma * L["LGAY"]                                                 # (31)
    SHy = (PHY1 + PHY2 * dfz) * L["LHY"] + PHY3 * gy                       # (38)
    ay = alpha + SHy                                                       # (30)
    Cy = PCY1 * L["LCY"]                                                   # (32)
    muy = (PDY1 + PDY2 * dfz) * (1 - PDY3 * gy**2) * L["LMUY"]             # (34)
    Dy = muy * Fz                                                          # (33)
    Ey = min((PEY1 + PEY2 * dfz) * (1 - (PEY3 + PEY4 * gy) * sgn(ay)) * L["LEY"], 1)  # (35)
    Ky = (PKY1 * FZ0 * math.sin(2 * math.atan(Fz / (PKY2 * FZ0 * L["LFZO"])))  # (36)
          * (1 - PKY3 * abs(gy)) * L["LFZO"] * L["LKY"])
    By = Ky / (Cy * Dy)                                                    # (37)
    SVy = Fz * ((PVY1 + PVY2 * dfz) * L["LVY"] + (PVY3 + PVY4 * dfz) * gy) * L["LMUY"]  # (39)
    Fy0 = mf_sin(By, Cy, Dy, Ey, ay) + SVy                                 # (29)
    # --- pure aligning torque (40)–(54)
    gz = gamma * L["LGAZ"]                                                 # (47)
    SHt = QHZ1 + QHZ2 * dfz + (QHZ3 + QHZ4 * dfz) * gz                     # (52)
    at = alpha + SHt                                                       # (43)
    SHr = SHy + SVy / Ky                                                   # (46)
    ar = alpha + SHr                                                       # (45)
    Bt = ((QBZ1 + QBZ2 * dfz + QBZ3 * dfz**2) * (1 + QBZ4 * gz + QBZ5 * abs(gz))  # (48)
          * L["LKY"] / L["LMUY"])
    Ct = QCZ1                                                              # (49)
    Dt = (Fz * (QDZ1 + QDZ2 * dfz) * (1 + QDZ3 * gz + QDZ4 * gz**2)       # (50)
          * (R0 / FZ0) * L["LTR"])
    Et = min((QEZ1 + QEZ2 * dfz + QEZ3 * dfz**2)                           # (51)
             * (1 + (QEZ4 + QEZ5 * gz) * (2 / math.pi) * math.atan(Bt * Ct * at)), 1)
    Br = QBZ9 * L["LKY"] / L["LMUY"] + QBZ10 * By * Cy                     # (53)
    Dr = (Fz * ((QDZ6 + QDZ7 * dfz) * L["LRES"] + (QDZ8 + QDZ9 * dfz) * gz)  # (54), λμγ = λμy
          * R0 * L["LMUY"])
    t0 = mf_cos(Bt, Ct, Dt, Et, at) * math.cos(alpha)                      # (42)
    Mzr0 = Dr * math.cos(math.atan(Br * ar)) * math.cos(alpha)             # (44)
    Mz0 = -t0 * Fy0 + Mzr0                                                 # (41)
    # --- combined longitudinal (56)–(64)
    Bxa = RBX1 * math.cos(math.atan(RBX2 * kappa)) * L["LXAL"]             # (59)
    Cxa, Exa, SHxa = RCX1, REX1 + REX2 * dfz, RHX1                         # (60), (62), (63)
    a_s = alpha + SHxa                                                     # (58)
    Gxa = mf_cos(Bxa, Cxa, 1, Exa, a_s) / mf_cos(Bxa, Cxa, 1, Exa, SHxa)   # (64)
    Fx = Fx0 * Gxa                                                         # (56)
    # --- combined lateral (65)–(75)
    Byk = RBY1 * math.cos(math.atan(RBY2 * (alpha - RBY3))) * L["LYKA"]    # (68)
    Cyk, Eyk, SHyk = RCY1, REY1 + REY2 * dfz, RHY1 + RHY2 * dfz            # (69), (71), (72)
    k_s = kappa + SHyk                                                     # (67)
    Gyk = mf_cos(Byk, Cyk, 1, Eyk, k_s) / mf_cos(Byk, Cyk, 1, Eyk, SHyk)   # (75)
    DVyk = muy * Fz * (RVY1 + RVY2 * dfz + RVY3 * gamma) * math.cos(math.atan(RVY4 * alpha))  # (74)
    SVyk = DVyk * math.sin(RVY5 * math.atan(RVY6 * kappa)) * L["LVYKA"]    # (73)
    Fy = Fy0 * Gyk + SVyk                                                  # (65)
    # --- combined aligning torque (76)–(82)
    r = Kx / Ky
    at_eq = math.atan(math.sqrt(math.tan(at) ** 2 + r**2 * kappa**2)) * sgn(at)  # (81)
    ar_eq = math.atan(math.sqrt(math.tan(ar) ** 2 + r**2 * kappa**2)) * sgn(ar)  # (82)
    t = mf_cos(Bt, Ct, Dt, Et, at_eq) * math.cos(alpha)                    # (77)
    Fy_p = Fy - SVyk                                                       # (78), note
    Mzr = Dr * math.cos(math.atan(Br * ar_eq)) * math.cos(alpha)           # (79)
    s = (SSZ1 + SSZ2 * (Fy / FZ0) + (SSZ3 + SSZ4 * dfz) * gamma) * R0 * L["LS"]  # (80)
    Mz = -t * Fy_p + Mzr + s * Fx                                          # (76)
    # --- moments (83)–(84) with the combined forces
    Mx = R0 * Fz * (QSX1 * L["LVMX"] + (-QSX2 * gamma + QSX3 * Fy / FZ0) * L["LMX"])  # (83)
    My = -R0 * Fz * (QSY1 + QSY2 * Fx / FZ0 + QSY3 * abs(Vx / LONGVL)      # (84), note: sign
                     + QSY4 * (Vx / LONGVL) ** 4) * L["LMY"]
    # --- radius (3)–(6), relaxation lengths (88)–(89)
    rho, rho_fz0 = Fz / CZ, FZ0 / CZ                                       # (3), (5)
    rho_d = rho / rho_fz0                                                  # (6)
    Re = R0 - rho_fz0 * (DREFF * math.atan(BREFF * rho_d) + FREFF * rho_d)  # (4)
    sk = Fz * (PTX1 + PTX2 * dfz) * math.exp(-PTX3 * dfz) * (R0 / FZ0) * L["LSGKP"]  # (88)
    sa = (PTY1 * math.sin(2 * math.atan(Fz / (PTY2 * FZ0 * L["LFZO"])))     # (89)
          * (1 - PKY3 * abs(gamma)) * R0 * L["LFZO"] * L["LSGAL"])
    h.update(dfz=dfz, Bx=Bx, Cx=Cx, Dx=Dx, Ex=Ex, Kx=Kx, SHx=SHx, SVx=SVx, mux=mux, Fx0=Fx0,
             By=By, Cy=Cy, Dy=Dy, Ey=Ey, Ky=Ky, SHy=SHy, SVy=SVy, muy=muy, Fy0=Fy0,
             Bt=Bt, Ct=Ct, Dt=Dt, Et=Et, SHt=SHt, Br=Br, Dr=Dr, SHr=SHr, Mz0=Mz0,
             t0=t0, Mzr0=Mzr0, Gxa=Gxa, Gyk=Gyk, DVyk=DVyk, SVyk=SVyk, alpha_t_eq=at_eq,
             alpha_r_eq=ar_eq, t=t, Mzr=Mzr, s=s, Fx=Fx, Fy=Fy, Mz=Mz, Mx=Mx, My=My,
             Re=Re, sigma_kappa=sk, sigma_alpha=sa)  # fmt: skip
    return h


@pytest.fixture(scope="module")
def tyre():
    return load_tyre(MANUAL_TYRE)


# Operating points: nominal load and pure braking; high load with slip angle and camber;
# low load in combined traction and cornering (every term of (56)–(84) active).
POINTS = [
    pytest.param(4000.0, -0.1, 0.0, 0.0, id="Fz0-braking"),
    pytest.param(5500.0, 0.0, 0.1, 0.05, id="cornering-camber"),
    pytest.param(2500.0, 0.07, -0.06, -0.03, id="combined-low-load"),
    pytest.param(6000.0, -0.3, 0.25, 0.08, id="combined-beyond-peak"),
]


def test_the_literals_are_the_preset_file(tyre) -> None:
    """The literals above are the file's values (so the hand numbers are for this tyre)."""
    for key, value in {"PKY1": PKY1, "QDZ8": QDZ8, "RVY6": RVY6, "SSZ3": SSZ3,
                       "FNOMIN": FZ0, "LRES": L["LRES"], "UNLOADED_RADIUS": R0}.items():
        assert tyre.params[key] == value, key


def test_numbers_at_nominal_load_by_hand(tyre) -> None:
    """At F_z = F_z0 (df_z = 0) the coefficients reduce to single parameters."""
    r = tyre.evaluate(4000.0, 0.0, 0.0, 0.0)
    assert float(r["dfz"]) == 0.0                                      # (14)
    assert float(r.Kx) == pytest.approx(4000 * 21.512, rel=1e-15)      # (24): F_z·p_Kx1 = 86048
    assert float(r.Dx) == pytest.approx(4000 * 1.2096, rel=1e-15)      # (21), (22): 4838.4
    assert float(r.Cx) == 1.6846                                       # (20)
    assert float(r.Ex) == pytest.approx(0.34446, rel=1e-15)            # (23)
    # (25); the note's signed 1e-6 guard on C·D moves B by 1e-6/(C·D) ≈ 1e-10 relative
    assert float(r.Bx) == pytest.approx(86048 / (1.6846 * 4838.4), rel=1e-9)
    # (36): 2·atan(1/p_Ky2) inside the sine at F_z = F_z0
    assert float(r.Ky) == pytest.approx(-14.946 * 4000 * math.sin(2 * math.atan(1 / 2.1297)))
    assert float(r.Dy) == pytest.approx(-0.99006 * 4000, rel=1e-15)    # (33), (34)
    assert float(r.SHt) == pytest.approx(0.0067668, rel=1e-15)         # (52)
    assert float(r.Dt) == pytest.approx(4000 * 0.099556 * 0.3135 / 4000, rel=1e-14)  # (50)
    assert float(r.My) == pytest.approx(-0.3135 * 4000 * 0.01)         # (84): −12.54 N·m
    assert float(r.Re) == pytest.approx(0.3135 - 4000 / 196261 * (0.23 * math.atan(9) + 0.01))


@pytest.mark.parametrize(("Fz", "kappa", "alpha", "gamma"), POINTS)
def test_combined_slip_against_hand_calculation(tyre, Fz, kappa, alpha, gamma) -> None:
    expected = hand(Fz, kappa, alpha, gamma)
    r = tyre.evaluate(Fz, kappa, alpha, gamma, use_mode=4)
    for name, value in expected.items():
        if name in ("t0", "Mzr0"):
            continue
        got = float(r[name])
        assert got == pytest.approx(value, rel=REL, abs=1e-9), name
    assert float(r.Fz) == Fz


@pytest.mark.parametrize(("Fz", "kappa", "alpha", "gamma"), POINTS)
def test_uncombined_mode_uses_the_pure_slip_formulas(tyre, Fz, kappa, alpha, gamma) -> None:
    h = hand(Fz, kappa, alpha, gamma)
    r = tyre.evaluate(Fz, kappa, alpha, gamma, use_mode=3)
    assert float(r.Fx) == pytest.approx(h["Fx0"], rel=REL)           # (16)
    assert float(r.Fy) == pytest.approx(h["Fy0"], rel=REL)           # (28)
    assert float(r.Mz) == pytest.approx(h["Mz0"], rel=REL, abs=1e-10)  # (40)–(41)
    assert float(r.t) == pytest.approx(h["t0"], rel=REL, abs=1e-12)  # (42)
    My = -R0 * Fz * QSY1                                               # (84), q_sy2..4 = 0
    assert float(r.My) == pytest.approx(My, rel=1e-12)


def test_speed_terms_of_rolling_resistance(tyre) -> None:
    """(84) with q_sy3, q_sy4 set: |V_x/V_ref| and (V_x/V_ref)⁴, V_ref = LONGVL."""
    t = tyre.with_params(QSY2=0.02, QSY3=0.003, QSY4=0.0005)
    Fz, kappa, Vx = 3000.0, 0.05, 30.0
    r = t.evaluate(Fz, kappa, 0.0, 0.0, Vx=Vx)
    v = Vx / LONGVL
    expected = -R0 * Fz * (0.01 + 0.02 * float(r.Fx) / FZ0 + 0.003 * abs(v) + 0.0005 * v**4)
    assert float(r.My) == pytest.approx(expected, rel=1e-12)
    # Vx=None is LONGVL: the speed terms then add q_sy3 + q_sy4 exactly.
    r = t.evaluate(Fz, kappa, 0.0, 0.0)
    expected = -R0 * Fz * (0.01 + 0.02 * float(r.Fx) / FZ0 + 0.003 + 0.0005)
    assert float(r.My) == pytest.approx(expected, rel=1e-12)


def test_rolling_resistance_falls_back_to_85(tyre) -> None:
    """(85) M_y = R_0·(S_Vx + K_x·S_Hx) when q_sy1 = q_sy2 = 0 (shifts switched on)."""
    t = tyre.with_params(QSY1=0.0, QSY2=0.0, LHX=1.0, LVX=1.0, PVX1=0.01)
    r = t.evaluate(3000.0, 0.02, 0.0, 0.0)
    dfz = (3000 - FZ0) / FZ0
    SHx = PHX1 + PHX2 * dfz                                            # (26)
    SVx = 3000 * 0.01                                                  # (27), p_Vx2 = 0
    Kx = 3000 * (PKX1 + PKX2 * dfz) * math.exp(PKX3 * dfz)             # (24)
    assert float(r.My) == pytest.approx(R0 * (SVx + Kx * SHx), rel=1e-12)


def test_mx_with_overturning_coefficients(tyre) -> None:
    """(83) with q_sx1..3 set (the example file has them all 0)."""
    t = tyre.with_params(QSX1=0.01, QSX2=0.5, QSX3=0.1, LVMX=0.5, LMX=2.0)
    Fz, gamma = 4500.0, 0.04
    r = t.evaluate(Fz, 0.0, 0.05, gamma)
    Fy = float(r.Fy)
    expected = R0 * Fz * (0.01 * 0.5 + (-0.5 * gamma + 0.1 * Fy / FZ0) * 2.0)
    assert float(r.Mx) == pytest.approx(expected, rel=1e-12)


def test_vectorised_equals_pointwise(tyre) -> None:
    """A grid evaluated at once gives the hand values at every point."""
    Fz = np.array([[2500.0], [6000.0]])
    kappa = np.array([-0.2, 0.0, 0.15])
    r = tyre.evaluate(Fz, kappa, 0.08, 0.02)
    assert r.Fx.shape == (2, 3) and r.Kx.shape == (2, 3)
    for i in range(2):
        for j in range(3):
            h = hand(float(Fz[i, 0]), float(kappa[j]), 0.08, 0.02)
            assert r.Fy[i, j] == pytest.approx(h["Fy"], rel=REL)
            assert r.Mz[i, j] == pytest.approx(h["Mz"], rel=REL)


def test_terms_the_example_file_switches_off(tyre) -> None:
    """p_Ex4 (23), p_Tx2/p_Tx3 (88), p_Dx3 (22): zero in the example file, set here."""
    t = tyre.with_params(PEX4=0.2, PTX2=0.3, PTX3=0.5, PDX3=4.0)
    Fz, gamma = 5000.0, 0.06
    dfz = (Fz - FZ0) / FZ0                                                  # (14)
    for kappa in (0.08, -0.08):
        r = t.evaluate(Fz, kappa, 0.0, gamma)
        Ex = (PEX1 + PEX2 * dfz + PEX3 * dfz**2) * (1 - 0.2 * sgn(kappa))    # (23), S_Hx = 0
        assert float(r.Ex) == pytest.approx(Ex, rel=1e-14)
        mux = (PDX1 + PDX2 * dfz) * (1 - 4.0 * gamma**2)                    # (22)
        assert float(r.mux) == pytest.approx(mux, rel=1e-14)
        sk = Fz * (PTX1 + 0.3 * dfz) * math.exp(-0.5 * dfz) * R0 / FZ0      # (88)
        assert float(r.sigma_kappa) == pytest.approx(sk, rel=1e-14)


def test_normal_load_and_deflection() -> None:
    """(1) F_z = C_z·ρ + K_z·ρ̇ and (3) ρ = F_z/C_z."""
    from models.mf52 import prepare
    from models.mf52.radius import deflection, normal_load

    p = prepare(load_tyre(MANUAL_TYRE).params)
    assert float(normal_load(p, 0.02, 0.1)) == pytest.approx(CZ * 0.02 + 50.0 * 0.1)
    assert float(deflection(p, 4000.0)) == pytest.approx(4000.0 / CZ)
    np.testing.assert_allclose(normal_load(p, deflection(p, np.array([1e3, 5e3]))), [1e3, 5e3])
