"""MF-MCTyre 1.1 against points computed by hand, equation by equation, with `math`.

Each expected value below is written out from the manual's equations (numbers in the
comments) on scalars, independently of models/mfmc; a wrong term in the model moves the
result by far more than the tolerance. The parameter set has every term switched on.
"""

from __future__ import annotations

import math

import pytest

import models.mfmc as mc
from tests.mfmc_data import DOCUMENTED

P = DOCUMENTED
FZ0 = P["FNOMIN"]
R0 = P["UNLOADED_RADIUS"]


def sgn(x: float) -> float:
    return 1.0 if x >= 0.0 else -1.0


def mf_arg(B: float, E: float, x: float) -> float:
    return B * x - E * (B * x - math.atan(B * x))


def dfz_of(Fz: float, p=P) -> float:
    return (Fz - p["FNOMIN"] * p.get("LFZO", 1.0)) / (p["FNOMIN"] * p.get("LFZO", 1.0))  # (113)


def hand_fx0(Fz: float, kappa: float, gamma: float, p=P) -> dict[str, float]:
    dfz = dfz_of(Fz, p)
    gx = gamma * p.get("LGAX", 1.0)  # (118)
    Cx = p["PCX1"]  # (119)
    mux = (p["PDX1"] + p["PDX2"] * dfz) * (1 - p["PDX3"] * gx**2)  # (121)
    Dx = mux * Fz  # (120)
    Kx = Fz * (p["PKX1"] + p["PKX2"] * dfz) * math.exp(p["PKX3"] * dfz)  # (123)
    Bx = Kx / (Cx * Dx)  # (124)
    SVx = Fz * (p["PVX1"] + p["PVX2"] * dfz)  # (126)
    SHx = -(p["QSY1"] * Fz + SVx) / Kx  # (125)
    kx = kappa + SHx  # (117)
    Ex = min((p["PEX1"] + p["PEX2"] * dfz + p["PEX3"] * dfz**2) * (1 - p["PEX4"] * sgn(kx)), 1)
    Fx0 = Dx * math.sin(Cx * math.atan(mf_arg(Bx, Ex, kx))) + SVx  # (116)
    return {"Fx0": Fx0, "Kx": Kx, "SHx": SHx, "SVx": SVx, "Dx": Dx}


def hand_fy0(Fz: float, alpha: float, gamma: float, p=P) -> dict[str, float]:
    dfz = dfz_of(Fz, p)
    gy = gamma * p.get("LGAY", 1.0)  # (130)
    SHy = p["PHY1"]  # (137)
    ay = alpha + SHy  # (129)
    Cy = p["PCY1"]  # (131)
    muy = p["PDY1"] * math.exp(p["PDY2"] * dfz) * (1 - p["PDY3"] * gy**2)  # (133)
    Dy = muy * Fz  # (132)
    Ey = min(p["PEY1"] + p["PEY2"] * gy**2 + (p["PEY3"] + p["PEY4"] * gy) * sgn(ay), 1)  # (134)
    Ky = (
        p["PKY1"] * FZ0
        * math.sin(p["PKY2"] * math.atan(Fz / ((p["PKY3"] + p["PKY4"] * gy**2) * FZ0)))
        * (1 - p["PKY5"] * gy**2)
    )  # (135)  # fmt: skip
    By = Ky / (Cy * Dy)  # (136)
    Cg = p["PCY2"]  # (138)
    Kg = (p["PKY6"] + p["PKY7"] * dfz) * Fz  # (139)
    Eg = min(p["PEY5"], 1)  # (140)
    Bg = Kg / (Cg * Dy)  # (141)
    Fy0 = Dy * math.sin(
        Cy * math.atan(mf_arg(By, Ey, ay)) + Cg * math.atan(mf_arg(Bg, Eg, gy))
    )  # (128)
    return {"Fy0": Fy0, "Ky": Ky, "Kgam": Kg, "Bgam": Bg, "Dy": Dy, "muy": muy, "By": By}


def hand_aligning_coefficients(Fz: float, alpha: float, gamma: float) -> dict[str, float]:
    p = P
    dfz = dfz_of(Fz)
    gz = gamma  # (148), λγz = 1
    Bt = (p["QBZ1"] + p["QBZ2"] * dfz + p["QBZ3"] * dfz**2) * (
        1 + p["QBZ4"] * gz + p["QBZ5"] * abs(gz)
    )  # (149)
    Ct = p["QCZ1"]  # (150)
    Dt = Fz * (p["QDZ1"] + p["QDZ2"] * dfz) * (1 + p["QDZ3"] * abs(gz) + p["QDZ4"] * gz**2) * (
        R0 / FZ0
    )  # (151)
    at = alpha  # (145), S_Ht = 0 (153)
    Et = min(
        (p["QEZ1"] + p["QEZ2"] * dfz + p["QEZ3"] * dfz**2)
        * (1 + (p["QEZ4"] + p["QEZ5"] * gz) * (2 / math.pi) * math.atan(Bt * Ct * at)),
        1,
    )  # (152)
    Br = p["QBZ9"]  # (154)
    Dr = (
        Fz
        * (
            (p["QDZ6"] + p["QDZ7"] * dfz)
            + (p["QDZ8"] + p["QDZ9"] * dfz) * gz
            + (p["QDZ10"] + p["QDZ11"] * dfz) * gz * abs(gz)
        )
        * R0
    )  # (155)
    SHr = p["QHZ1"] + p["QHZ2"] * dfz + (p["QHZ3"] + p["QHZ4"] * dfz) * gz  # (156)
    return {"Bt": Bt, "Ct": Ct, "Dt": Dt, "Et": Et, "Br": Br, "Dr": Dr, "ar": alpha + SHr}


def trail(c, alpha, x):  # (144)/(179)
    return c["Dt"] * math.cos(c["Ct"] * math.atan(mf_arg(c["Bt"], c["Et"], x))) * math.cos(alpha)


def residual(c, alpha, x):  # (146)/(181)
    return c["Dr"] * math.cos(math.atan(c["Br"] * x)) * math.cos(alpha)


def G(B, C, E, x, SH):  # (166)/(177)
    return math.cos(C * math.atan(mf_arg(B, E, x))) / math.cos(C * math.atan(mf_arg(B, E, SH)))


def hand_combined(Fz, kappa, alpha, gamma, Vx):
    p = P
    dfz = dfz_of(Fz)
    lon = hand_fx0(Fz, kappa, gamma)
    lat = hand_fy0(Fz, alpha, gamma)
    lat0 = hand_fy0(Fz, alpha, 0.0)
    # (158)–(166)
    Bxa = (p["RBX1"] + p["RBX3"] * gamma**2) * math.cos(math.atan(p["RBX2"] * kappa))
    Exa = min(p["REX1"] + p["REX2"] * dfz, 1)
    Fx = lon["Fx0"] * G(Bxa, p["RCX1"], Exa, alpha + p["RHX1"], p["RHX1"])
    # (167)–(177)
    def Gyk(g):
        Byk = (p["RBY1"] + p["RBY4"] * g**2) * math.cos(math.atan(p["RBY2"] * (alpha - p["RBY3"])))
        SHyk = p["RHY1"] + p["RHY2"] * dfz
        return G(Byk, p["RCY1"], p["REY1"] + p["REY2"] * dfz, kappa + SHyk, SHyk)

    DVyk = (lat["muy"] * Fz * (p["RVY1"] + p["RVY2"] * dfz + p["RVY3"] * gamma)
            * math.cos(math.atan(p["RVY4"] * alpha)))  # (176)  # fmt: skip
    SVyk = DVyk * math.sin(p["RVY5"] * math.atan(p["RVY6"] * kappa))  # (175)
    Fy = lat["Fy0"] * Gyk(gamma) + SVyk  # (167)
    # (178)–(184)
    c = hand_aligning_coefficients(Fz, alpha, gamma)
    r2 = (lon["Kx"] / lat["Ky"]) ** 2 * kappa**2
    at_eq = math.atan(math.sqrt(math.tan(alpha) ** 2 + r2)) * sgn(alpha)  # (183)
    ar_eq = math.atan(math.sqrt(math.tan(c["ar"]) ** 2 + r2)) * sgn(c["ar"])  # (184)
    Fy_prime = lat0["Fy0"] * Gyk(0.0)  # (180): F_y − S_Vyκ at γ = 0
    s = (p["SSZ1"] + p["SSZ2"] * Fy / FZ0 + (p["SSZ3"] + p["SSZ4"] * dfz) * gamma) * R0  # (182)
    Mz = -trail(c, alpha, at_eq) * Fy_prime + residual(c, alpha, ar_eq) + s * Fx  # (178)
    # (185), (186) with V_ref = LONGVL, signs as the note reads (84)
    Mx = R0 * Fz * (p["QSX1"] + (-p["QSX2"] * gamma + p["QSX3"] * Fy / FZ0))
    v = Vx / p["LONGVL"]
    My = -R0 * Fz * (p["QSY1"] + p["QSY2"] * Fx / FZ0 + p["QSY3"] * abs(v) + p["QSY4"] * v**4)
    return {"Fx": Fx, "Fy": Fy, "Mz": Mz, "Mx": Mx, "My": My, "SVyk": SVyk}


@pytest.mark.parametrize(
    ("Fz", "kappa", "gamma"), [(2000.0, 0.08, 0.2), (1200.0, -0.15, -0.6), (2600.0, 0.0, 0.9)]
)
def test_pure_longitudinal_force(Fz, kappa, gamma):
    r = mc.evaluate(P, Fz, kappa, 0.0, gamma, use_mode=3)
    h = hand_fx0(Fz, kappa, gamma)
    assert float(r.Fx) == pytest.approx(h["Fx0"], rel=1e-8)
    assert float(r["SHx"]) == pytest.approx(h["SHx"], rel=1e-8)


@pytest.mark.parametrize(
    ("Fz", "alpha", "gamma"),
    [(2000.0, 0.05, 0.4), (1200.0, -0.12, -0.8), (1600.0, 0.2, 0.0), (900.0, 0.0, 1.0)],
)
def test_pure_lateral_force_with_camber_inside_the_sine(Fz, alpha, gamma):
    r = mc.evaluate(P, Fz, 0.0, alpha, gamma, use_mode=3)
    h = hand_fy0(Fz, alpha, gamma)
    assert float(r.Fy) == pytest.approx(h["Fy0"], rel=1e-8)
    for name in ("Ky", "Kgam", "Bgam"):
        assert float(r[name]) == pytest.approx(h[name], rel=1e-8)


@pytest.mark.parametrize(("Fz", "alpha", "gamma"), [(2000.0, 0.05, 0.4), (1300.0, -0.1, -0.7)])
def test_pure_aligning_torque_uses_side_force_at_zero_camber(Fz, alpha, gamma):
    r = mc.evaluate(P, Fz, 0.0, alpha, gamma, use_mode=3)
    c = hand_aligning_coefficients(Fz, alpha, gamma)
    Fy0_g0 = hand_fy0(Fz, alpha, 0.0)["Fy0"]
    Mz0 = -trail(c, alpha, alpha) * Fy0_g0 + residual(c, alpha, c["ar"])  # (143)
    assert float(r.Mz) == pytest.approx(Mz0, rel=1e-8)
    # The trail multiplies the zero-camber force: with the cambered one it would differ.
    Fy0_cambered = hand_fy0(Fz, alpha, gamma)["Fy0"]
    wrong = -trail(c, alpha, alpha) * Fy0_cambered + residual(c, alpha, c["ar"])
    assert abs(wrong - Mz0) > 1e-3 * abs(Mz0)


@pytest.mark.parametrize(
    ("Fz", "kappa", "alpha", "gamma", "Vx"),
    [
        (2000.0, 0.05, 0.06, 0.3, 20.0),
        (1300.0, -0.1, -0.15, -0.5, 35.0),
        (2500.0, 0.2, 0.02, 0.8, 8.0),
    ],
)
def test_combined_slip_point(Fz, kappa, alpha, gamma, Vx):
    r = mc.evaluate(P, Fz, kappa, alpha, gamma, Vx, use_mode=4)
    h = hand_combined(Fz, kappa, alpha, gamma, Vx)
    for name in ("Fx", "Fy", "Mz", "Mx", "My"):
        assert float(r[name]) == pytest.approx(h[name], rel=1e-8, abs=1e-9), name
    assert float(r["SVyk"]) == pytest.approx(h["SVyk"], rel=1e-8)


def test_normal_load_from_compression_with_cross_section_radius():
    r_t = P["WIDTH"] / 2
    # (99) at γ = 0: ρ = R0 − h_a
    assert float(mc.normal_load(P, R0 - 0.01, 0.0)) == pytest.approx(P["VERTICAL_STIFFNESS"] * 0.01)
    # (99) cambered: ρ' = r_t + (R0 − r_t)·cos γ − h_a; (100) with damping from dρ/dt
    h_a, gamma, h_dot = 0.25, 0.6, -0.05
    rho = r_t + (R0 - r_t) * math.cos(gamma) - h_a
    assert rho > 0.0
    Fz = P["VERTICAL_STIFFNESS"] * rho + P["VERTICAL_DAMPING"] * (-h_dot)
    assert float(mc.normal_load(P, h_a, gamma, h_a_dot=h_dot)) == pytest.approx(Fz, rel=1e-8)
    # lifted off: ρ = max(0, ρ') = 0 and no load, whatever the rate
    assert float(mc.normal_load(P, R0 + 0.01, 0.0, h_a_dot=-1.0)) == 0.0


def test_effective_rolling_radius_and_relaxation_lengths():
    Fz, gamma = 2200.0, 0.5
    r = mc.evaluate(P, Fz, 0.0, 0.0, gamma)
    Cz = P["VERTICAL_STIFFNESS"]
    rho_fz0 = FZ0 / Cz  # (104)
    rho_d = (Fz / Cz) / rho_fz0  # (102), (105)
    Re = R0 - rho_fz0 * (P["DREFF"] * math.atan(P["BREFF"] * rho_d) + P["FREFF"] * rho_d)
    assert float(r["Re"]) == pytest.approx(Re, rel=1e-8)  # (103)
    dfz = dfz_of(Fz)
    sk = Fz * (P["PTX1"] + P["PTX2"] * dfz) * math.exp(-P["PTX3"] * dfz) * R0 / FZ0  # (189)
    sa = (
        P["PTY1"] * math.sin(P["PTY2"] * math.atan(Fz / ((P["PTY3"] + P["PKY4"] * gamma**2) * FZ0)))
        * (1 - P["PKY5"] * gamma**2) * R0
    )  # (190)  # fmt: skip
    assert float(r["sigma_kappa"]) == pytest.approx(sk, rel=1e-8)
    assert float(r["sigma_alpha"]) == pytest.approx(sa, rel=1e-8)
