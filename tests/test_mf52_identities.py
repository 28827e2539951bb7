"""MF-Tyre 5.2 identities that hold whatever the parameter values: slip stiffnesses as
derivatives (24), (36), the aligning stiffness (55), and combined slip reducing to pure
slip where the manual says it does (64), (75), (81)."""

from __future__ import annotations

import numpy as np
import pytest

from models import load_tyre
from tests.conftest import MANUAL_TYRE

H = 1e-6  # finite-difference step in κ and α (central differences: error O(H²))


@pytest.fixture(scope="module")
def tyre():
    # Shifts switched on (the file switches them off with LHX = LVX = LHY = LVY = 0) and a
    # residual torque (LRES = 0 in the file), so every identity is tested with offsets.
    return load_tyre(MANUAL_TYRE).with_params(
        LHX=1.0, LVX=1.0, PVX1=0.02, PVX2=-0.01, LHY=1.0, LVY=1.0, LRES=1.0
    )


def central(f, x0: float) -> float:
    return (f(x0 + H) - f(x0 - H)) / (2 * H)


@pytest.mark.parametrize("Fz", [1500.0, 4000.0, 7000.0])
@pytest.mark.parametrize("gamma", [0.0, 0.05])
def test_Kx_is_the_slope_of_Fx0_at_kappa_x_zero(tyre, Fz, gamma) -> None:
    """(24): K_x = B_x·C_x·D_x = ∂F_x0/∂κ_x at κ_x = 0, i.e. at κ = −S_Hx (18)."""
    at = tyre.evaluate(Fz, 0.0, 0.0, gamma, use_mode=1)
    SHx = float(at.SHx)
    assert SHx != 0.0
    slope = central(lambda k: float(tyre.evaluate(Fz, k, 0.0, gamma, use_mode=1).Fx), -SHx)
    Kx = float(at.Kx)
    assert slope == pytest.approx(Kx, rel=1e-6)
    assert Kx == pytest.approx(float(at.Bx * at.Cx * at.Dx), rel=1e-9)  # (25)


@pytest.mark.parametrize("Fz", [1500.0, 4000.0, 7000.0])
@pytest.mark.parametrize("gamma", [0.0, 0.05])
def test_Ky_is_the_slope_of_Fy0_at_alpha_y_zero(tyre, Fz, gamma) -> None:
    """(36): K_y = B_y·C_y·D_y = ∂F_y0/∂α_y at α_y = 0, i.e. at α = −S_Hy (30)."""
    at = tyre.evaluate(Fz, 0.0, 0.0, gamma, use_mode=2)
    SHy = float(at.SHy)
    slope = central(lambda a: float(tyre.evaluate(Fz, 0.0, a, gamma, use_mode=2).Fy), -SHy)
    Ky = float(at.Ky)
    assert Ky < 0  # ISO W-axes: α > 0 gives F_y < 0 (note, Conventions)
    assert slope == pytest.approx(Ky, rel=1e-6)
    assert Ky == pytest.approx(float(at.By * at.Cy * at.Dy), rel=1e-9)  # (37)


@pytest.mark.parametrize("Fz", [2000.0, 4000.0, 6500.0])
@pytest.mark.parametrize("mode", [3, 4])
def test_aligning_stiffness_is_minus_t_times_Ky(Fz, mode) -> None:
    """(55) K_z = −t·K_y with t at α = 0, against a finite-difference ∂M_z/∂α.

    With the file's shifts off and γ = 0, F_y0(0) = 0 and M_zr = 0 (LRES = 0), so the
    slope of M_z = −t·F_y0 + M_zr at α = 0 is exactly −t·K_y. The sign is ∂M_z/∂α: the
    printed "≈ −∂M_z/∂α" of (55) is in the other sign convention (in ISO axes K_y < 0,
    t > 0 and M_z rises with α).
    """
    tyre = load_tyre(MANUAL_TYRE)
    at = tyre.evaluate(Fz, 0.0, 0.0, 0.0, use_mode=mode)
    Kz = -float(at.t) * float(at.Ky)
    slope = central(lambda a: float(tyre.evaluate(Fz, 0.0, a, 0.0, use_mode=mode).Mz), 0.0)
    assert Kz > 0
    assert slope == pytest.approx(Kz, rel=1e-6)
    # The result's K_z is (55) at α = 0 whatever α the point has.
    assert float(tyre.evaluate(Fz, 0.0, 0.2, 0.0, use_mode=mode).Kz) == pytest.approx(Kz)


KAPPAS = np.linspace(-0.8, 0.8, 33)
ALPHAS = np.linspace(-0.5, 0.5, 33)


@pytest.mark.parametrize("Fz", [800.0, 4000.0, 8500.0])
@pytest.mark.parametrize("gamma", [-0.1, 0.0, 0.07])
def test_combined_Fx_reduces_to_pure_at_zero_slip_angle(tyre, Fz, gamma) -> None:
    """(64): G_xα = 1 at α = 0, so (56) F_x = F_x0."""
    r = tyre.evaluate(Fz, KAPPAS, 0.0, gamma, use_mode=4)
    np.testing.assert_allclose(r.Gxa, 1.0, rtol=0, atol=1e-15)
    np.testing.assert_allclose(r.Fx, r.Fx0, rtol=1e-15, atol=0)
    assert np.all(np.abs(r.Fx) > 0)  # not trivially zero


@pytest.mark.parametrize("Fz", [800.0, 4000.0, 8500.0])
@pytest.mark.parametrize("gamma", [-0.1, 0.0, 0.07])
def test_combined_Fy_reduces_to_pure_at_zero_slip(tyre, Fz, gamma) -> None:
    """(75), (73): G_yκ = 1 and S_Vyκ = 0 at κ = 0, so (65) F_y = F_y0; and α_t,eq = α_t
    (81), so (76) M_z = M_z0 + s·F_x."""
    r = tyre.evaluate(Fz, 0.0, ALPHAS, gamma, use_mode=4)
    np.testing.assert_allclose(r.Gyk, 1.0, rtol=0, atol=1e-15)
    np.testing.assert_array_equal(r.SVyk, 0.0)
    np.testing.assert_allclose(r.Fy, r.Fy0, rtol=1e-15, atol=0)
    np.testing.assert_allclose(r.alpha_t_eq, r.alpha_t, rtol=1e-14, atol=1e-17)
    np.testing.assert_allclose(r.Mz, r.Mz0 + r.s * r.Fx, rtol=1e-10, atol=1e-9)


def test_combined_slip_reduces_the_forces(tyre) -> None:
    """Away from the axes the weighting functions are below 1 (and positive) for this tyre."""
    k, a = np.meshgrid(np.linspace(0.05, 0.5, 10), np.linspace(0.05, 0.4, 10))
    r = tyre.evaluate(4000.0, k, a, 0.0, use_mode=4)
    assert np.all((r.Gxa > 0) & (r.Gxa < 1)) and np.all((r.Gyk > 0) & (r.Gyk < 1))


def test_friction_circle_is_respected_at_nominal_load() -> None:
    """Combined forces stay within the friction ellipse of the pure peaks, roughly: the
    physical sanity a teacher checks first (a loose bound, not a manual equation)."""
    tyre = load_tyre(MANUAL_TYRE)
    k, a = np.meshgrid(np.linspace(-1, 1, 41), np.linspace(-0.5, 0.5, 41))
    r = tyre.evaluate(4000.0, k, a, 0.0, use_mode=4)
    ellipse = (r.Fx / r.Dx) ** 2 + (r.Fy / r.Dy) ** 2
    assert ellipse.max() < 1.1
