"""MF-Tyre 6.x identities: slip stiffnesses as slopes (4.E15), (4.E25) with their pressure
polynomials, the pressure polynomials of μx (4.E13), μy (4.E23) and C_z (paper 5),
combined slip reducing to pure slip (4.E51), (4.E59), and the neutral-coefficient
reductions to MF-Tyre 5.2 (Pacejka 2012 §4.3.2 vs the 2002 manual (14)–(85)).

Neutral values used for the 5.2 reduction (each 6.x equation → its 5.2 equation):
  dp_i = 0 (p = NOMPRES): PPX1–4, PPY1–5, PPZ1–2, PPMX1, PFZ1, QSY8 drop out;
  PKY4 = 2, PKY5 = 0 (4.E25 → 36); γ = 0: PKY6–7, PEY5, RBX3, RBY4, QDZ10–11, PVY3–4 drop;
  QSX4–14 = 0 (4.E69 → 83, λMx = 1); QSY5 = QSY6 = 0, QSY7 = 1 (A48 → 84);
  λFz0 = 1 (t·λFz0 of reading 10); FZMIN = 0 (no low-load forms), V_x ≥ VXLOW.
"""

from __future__ import annotations

import numpy as np
import pytest

from models import mf6x, mf52
from models.mf6x import radius
from tests.mf6x_data import synthetic, synthetic_params

H = 1e-6


def central(f, x0: float) -> float:
    return (f(x0 + H) - f(x0 - H)) / (2 * H)


@pytest.fixture(scope="module")
def p6():
    return synthetic()


PRESSURES = [1.6e5, 2.2e5, 3.1e5]  # below, at and above NOMPRES = 2.2e5


@pytest.mark.parametrize("pres", PRESSURES)
@pytest.mark.parametrize("Fz", [1500.0, 4000.0, 7000.0])
def test_Kx_is_the_slope_of_Fx0_and_has_its_pressure_polynomial(p6, pres, Fz) -> None:
    """(4.E15) K_xκ = F_z·(p_Kx1 + p_Kx2·df_z)·exp(p_Kx3·df_z)·(1 + p_px1·dp_i + p_px2·dp_i²)·λKx
    = ∂F_x0/∂κ at κ_x = 0 (κ = −S_Hx)."""
    at = mf6x.evaluate(p6, Fz, 0.0, 0.0, 0.0, p=pres, use_mode=1)
    SHx = float(at.SHx)
    assert SHx != 0.0
    slope = central(lambda k: float(mf6x.evaluate(p6, Fz, k, 0.0, 0.0, p=pres,
                                                  use_mode=1).Fx), -SHx)
    assert slope == pytest.approx(float(at.Kx), rel=1e-6)
    dfz, dpi = (Fz - p6.Fz0s) / p6.Fz0s, (pres - p6.NOMPRES) / p6.NOMPRES
    expected = (Fz * (p6.PKX1 + p6.PKX2 * dfz) * np.exp(p6.PKX3 * dfz)
                * (1 + p6.PPX1 * dpi + p6.PPX2 * dpi**2) * p6.LKX)
    assert float(at.Kx) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("pres", PRESSURES)
@pytest.mark.parametrize("Fz", [1500.0, 4000.0, 7000.0])
def test_Ky_is_the_slope_of_Fy0_and_has_its_pressure_polynomial(p6, pres, Fz) -> None:
    """(4.E25) K_yα = p_Ky1·F'_z0·(1 + p_py1·dp_i)
    ·sin[p_Ky4·arctan{(F_z/F'_z0)/(p_Ky2·(1 + p_py2·dp_i))}]·λKy at γ = 0
    = ∂F_y0/∂α at α_y = 0 (α = −S_Hy)."""
    at = mf6x.evaluate(p6, Fz, 0.0, 0.0, 0.0, p=pres, use_mode=2)
    SHy = float(at.SHy)
    slope = central(lambda a: float(mf6x.evaluate(p6, Fz, 0.0, a, 0.0, p=pres,
                                                  use_mode=2).Fy), -SHy)
    assert slope == pytest.approx(float(at.Ky), rel=1e-6)
    dpi = (pres - p6.NOMPRES) / p6.NOMPRES
    expected = (p6.PKY1 * p6.Fz0s * (1 + p6.PPY1 * dpi)
                * np.sin(p6.PKY4 * np.arctan(Fz / p6.Fz0s / (p6.PKY2 * (1 + p6.PPY2 * dpi))))
                * p6.LKY)
    assert float(at.Ky) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("pres", [1.6e5, 3.1e5])
def test_friction_and_vertical_stiffness_pressure_polynomials(p6, pres) -> None:
    """(4.E13) μx ∝ 1 + p_px3·dp_i + p_px4·dp_i², (4.E23) μy ∝ 1 + p_py3·dp_i + p_py4·dp_i²,
    (5) C_z = C_z0·(1 + p_Fz1·dp_i), at p ≠ NOMPRES against p = NOMPRES."""
    dpi = (pres - p6.NOMPRES) / p6.NOMPRES
    at_p = mf6x.evaluate(p6, 4000.0, 0.0, 0.0, 0.03, p=pres)
    at_0 = mf6x.evaluate(p6, 4000.0, 0.0, 0.0, 0.03, p=p6.NOMPRES)
    assert float(at_p.mux / at_0.mux) == pytest.approx(1 + p6.PPX3 * dpi + p6.PPX4 * dpi**2,
                                                       rel=1e-12)
    assert float(at_p.muy / at_0.muy) == pytest.approx(1 + p6.PPY3 * dpi + p6.PPY4 * dpi**2,
                                                       rel=1e-12)
    Cz = radius.vertical_stiffness(p6, dpi)
    assert Cz == pytest.approx(p6.VERTICAL_STIFFNESS * (1 + p6.PFZ1 * dpi), rel=1e-15)
    # and the 6.1 deflection solves its load equation (A3.3) with that pressure factor
    Fx, Fy, omega = 500.0, -800.0, 40.0
    rho = float(radius.deflection_61(p6, 4000.0, Fx, Fy, omega, dpi))
    x = rho / p6.R0
    load = ((p6.Q_FZ1 * x + p6.Q_FZ2 * x * x)
            * (1 + p6.Q_V2 * p6.R0 / p6.LONGVL * omega - (p6.Q_FCX * Fx / p6.Fz0) ** 2
               - (p6.Q_FCY * Fy / p6.Fz0) ** 2) * (1 + p6.PFZ1 * dpi) * p6.Fz0)
    assert load == pytest.approx(4000.0, rel=1e-12)


@pytest.mark.parametrize("kappa", [-0.2, 0.03, 0.15])
@pytest.mark.parametrize("gamma", [0.0, 0.05])
def test_combined_reduces_to_pure(p6, kappa, gamma) -> None:
    """(4.E51) G_xα = 1 at α = 0 (α_s = S_Hxα): F_x = F_x0; (4.E59), (4.E66) G_yκ = 1 and
    S_Vyκ = 0 at κ = 0: F_y = F_y0."""
    r = mf6x.evaluate(p6, 4000.0, kappa, 0.0, gamma, p=2.5e5)
    assert float(r.Fx) == pytest.approx(float(r.Fx0), rel=1e-12)
    alpha = 0.6 * kappa
    r = mf6x.evaluate(p6, 4000.0, 0.0, alpha, gamma, p=2.5e5)
    assert float(r.Fy) == pytest.approx(float(r.Fy0), rel=1e-12)
    assert float(r.SVyk) == 0.0
    # M_z at κ = 0: −t·F'_y + M_zr + s·F_x with t = t0·λFz0 and M_zr = M_zr0/cos α'
    # (readings 9, 10: the combined M_zr has no cos α'), F'_y = F_y0(γ = 0)
    expected = (-float(r.t0) * p6.LFZO * float(r.Fy0_gamma0)
                + float(r.Mzr0) / float(r.cos_alpha_prime) + float(r.s) * float(r.Fx))
    assert float(r.Mz) == pytest.approx(expected, rel=1e-9)


NEUTRAL = {"PKY4": 2.0, "PKY5": 0.0, "QSX4": 0.0, "QSX10": 0.0, "QSY5": 0.0, "QSY6": 0.0,
           "QSY7": 1.0, "LFZO": 1.0, "FZMIN": 0.0, "QSY1": 0.012, "QSY3": 0.002,
           "QSY4": 0.0004}  # fmt: skip


@pytest.mark.parametrize("Fz", [2000.0, 4000.0, 6500.0])
@pytest.mark.parametrize("kappa", [-0.1, 0.0, 0.07])
@pytest.mark.parametrize("alpha", [-0.12, 0.0, 0.05])
def test_neutral_coefficients_give_mf52(Fz, kappa, alpha) -> None:
    """With the neutral values of the module docstring, F_x, F_y, M_x, M_y, M_z equal 5.2's."""
    params = synthetic_params(**NEUTRAL)
    p6, p5 = mf6x.prepare(params), mf52.prepare(params)
    r6 = mf6x.evaluate(p6, Fz, kappa, alpha, 0.0, 20.0, p=p6.NOMPRES)
    r5 = mf52.evaluate(p5, Fz, kappa, alpha, 0.0, 20.0)
    for name, rel in (("Fx0", 1e-12), ("Fy0", 1e-12), ("Fx", 1e-12), ("Fy", 1e-12),
                      ("Mx", 1e-12), ("My", 1e-12)):
        assert float(r6[name]) == pytest.approx(float(r5[name]), rel=rel, abs=1e-9), name
    # M_z: cos α' = V_x/(V_c + ε) (reading 4) and K'_yα = K_yα + ε differ from 5.2's cos α
    # and K_y by ~1e-7 relative
    assert float(r6.Mz) == pytest.approx(float(r5.Mz), rel=1e-6, abs=1e-6)
