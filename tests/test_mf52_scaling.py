"""Scaling factors of Tables 6–8 do what the manual says: λμ the peak, λK the slope at
the origin, λC the shape, λH/λV the shifts, λFz0 the nominal load of (14)–(15)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from models import load_tyre
from tests.conftest import MANUAL_TYRE

FZ = 5200.0
H = 1e-6


@pytest.fixture(scope="module")
def tyre():
    return load_tyre(MANUAL_TYRE)


def peak(f, lo: float, hi: float) -> float:
    """The largest |f| on [lo, hi]: a grid, then a bounded refinement around its best point."""
    grid = np.linspace(lo, hi, 4001)
    values = np.abs(f(grid))
    i = int(np.argmax(values))
    a, b = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]
    best = minimize_scalar(lambda x: -abs(float(f(x))), bounds=(a, b), method="bounded",
                           options={"xatol": 1e-12})
    return max(-best.fun, values[i])


def fx0(t, gamma: float = 0.0):
    return lambda k: t.evaluate(FZ, k, 0.0, gamma, use_mode=1).Fx


def fy0(t, gamma: float = 0.0):
    return lambda a: t.evaluate(FZ, 0.0, a, gamma, use_mode=2).Fy


def slope(f, x0: float = 0.0) -> float:
    return float((f(x0 + H) - f(x0 - H)) / (2 * H))


@pytest.mark.parametrize("factor", [0.6, 1.3])
def test_LMUX_scales_the_Fx_peak_not_the_slope(tyre, factor) -> None:
    scaled = tyre.with_params(LMUX=factor)
    assert peak(fx0(scaled), 0, 1) == pytest.approx(factor * peak(fx0(tyre), 0, 1), rel=1e-7)
    assert peak(fx0(scaled), -1, 0) == pytest.approx(factor * peak(fx0(tyre), -1, 0), rel=1e-7)
    assert slope(fx0(scaled)) == pytest.approx(slope(fx0(tyre)), rel=1e-6)      # (24)


@pytest.mark.parametrize("factor", [0.6, 1.3])
def test_LMUY_scales_the_Fy_peak_not_the_slope(tyre, factor) -> None:
    scaled = tyre.with_params(LMUY=factor)
    assert peak(fy0(scaled), 0, 0.6) == pytest.approx(factor * peak(fy0(tyre), 0, 0.6), rel=1e-7)
    assert slope(fy0(scaled)) == pytest.approx(slope(fy0(tyre)), rel=1e-6)      # (36)
    # The trail slope B_t (48) and residual slope B_r (53) carry λKy/λμy.
    base, sc = tyre.evaluate(FZ, 0, 0.05, 0), scaled.evaluate(FZ, 0, 0.05, 0)
    assert float(sc.Bt) == pytest.approx(float(base.Bt) / factor, rel=1e-12)
    assert float(sc.Br) == pytest.approx(float(base.Br) / factor, rel=1e-12)


@pytest.mark.parametrize("factor", [0.5, 1.7])
def test_LKX_scales_the_slope_at_the_origin_not_the_peak(tyre, factor) -> None:
    scaled = tyre.with_params(LKX=factor)
    assert slope(fx0(scaled)) == pytest.approx(factor * slope(fx0(tyre)), rel=1e-6)
    assert peak(fx0(scaled), 0, 1.5) == pytest.approx(peak(fx0(tyre), 0, 1.5), rel=1e-7)


@pytest.mark.parametrize("factor", [0.5, 1.7])
def test_LKY_scales_the_cornering_stiffness_not_the_peak(tyre, factor) -> None:
    scaled = tyre.with_params(LKY=factor)
    assert slope(fy0(scaled)) == pytest.approx(factor * slope(fy0(tyre)), rel=1e-6)
    assert peak(fy0(scaled), 0, 1.2) == pytest.approx(peak(fy0(tyre), 0, 1.2), rel=1e-7)


@pytest.mark.parametrize(("key", "curve", "name"), [("LCX", fx0, "Cx"), ("LCY", fy0, "Cy")])
def test_LC_changes_the_shape_only(tyre, key, curve, name) -> None:
    """λC scales C (20), (32): same slope and peak, different fall-off beyond the peak."""
    scaled = tyre.with_params(**{key: 0.9})
    base_r, scaled_r = tyre.evaluate(FZ, 0.0, 0.0, 0.0), scaled.evaluate(FZ, 0.0, 0.0, 0.0)
    assert float(scaled_r[name]) == pytest.approx(0.9 * float(base_r[name]), rel=1e-15)
    f, g = curve(tyre), curve(scaled)
    assert slope(g) == pytest.approx(slope(f), rel=1e-6)
    assert peak(g, 0, 1.5) == pytest.approx(peak(f, 0, 1.5), rel=1e-7)
    # Far beyond the peak, a smaller C keeps more force (sin(C·π/2) grows as C → 1).
    assert abs(float(g(1.5))) > abs(float(f(1.5))) * 1.01


def test_LEX_LEY_scale_the_curvature(tyre) -> None:
    scaled = tyre.with_params(LEX=0.5, LEY=0.5)
    b, s = tyre.evaluate(FZ, 0.1, 0.1, 0.0), scaled.evaluate(FZ, 0.1, 0.1, 0.0)
    assert float(s.Ex) == pytest.approx(0.5 * float(b.Ex), rel=1e-14)          # (23)
    assert float(s.Ey) == pytest.approx(0.5 * float(b.Ey), rel=1e-14)          # (35)


def test_zero_shift_factors_remove_the_shifts(tyre) -> None:
    """The file's LHX = LVX = LHY = LVY = 0 switch the shifts off (Table 1: 5.2 change);
    with them 1 the curves no longer pass through the origin."""
    on = tyre.with_params(LHX=1, LVX=1, LHY=1, LVY=1, PVX1=0.02)
    off = tyre  # as the file says: 0
    r_on, r_off = on.evaluate(FZ, 0.0, 0.0, 0.0, use_mode=3), off.evaluate(FZ, 0, 0, 0, use_mode=3)
    for name in ("SHx", "SVx", "SHy", "SVy"):
        assert float(r_off[name]) == 0.0, name
        assert float(r_on[name]) != 0.0, name
    assert float(r_off.Fx) == 0.0 and float(r_off.Fy) == 0.0
    assert float(r_on.Fx) != 0.0 and float(r_on.Fy) != 0.0
    # Camber still shifts F_y: P_Hy3 and P_Vy3 are outside λHy, λVy in (38), (39).
    assert float(off.evaluate(FZ, 0.0, 0.0, 0.05).SHy) != 0.0


def test_LFZO_moves_the_nominal_load(tyre) -> None:
    """(14)–(15): with λFz0 = 1.25 the tyre behaves at F_z = 1.25·F_z0 as it did at F_z0."""
    lam = 1.25
    scaled = tyre.with_params(LFZO=lam)
    at_nominal = tyre.evaluate(4000.0, 0.1, 0.1, 0.0)
    moved = scaled.evaluate(4000.0 * lam, 0.1, 0.1, 0.0)
    assert float(moved["dfz"]) == 0.0
    assert float(moved.mux) == float(at_nominal.mux) == pytest.approx(1.2096)  # p_Dx1 (22)
    assert float(moved.muy) == float(at_nominal.muy)
    assert float(moved.Kx) / (4000 * lam) == pytest.approx(float(at_nominal.Kx) / 4000)  # (24)
    # (36): K_y(λ·F_z; λ) = λ·K_y(F_z; 1), the stiffness curve stretched in load and value.
    for Fz in (1000.0, 4000.0, 7000.0):  # λ·F_z within FZMAX = 9000
        Ky1 = float(tyre.evaluate(Fz, 0, 0, 0).Ky)
        assert float(scaled.evaluate(lam * Fz, 0, 0, 0).Ky) == pytest.approx(lam * Ky1, rel=1e-12)
    # ... and so does σα (89)
    s1 = float(tyre.evaluate(3000.0, 0, 0, 0).sigma_alpha)
    assert float(scaled.evaluate(lam * 3000.0, 0, 0, 0).sigma_alpha) == pytest.approx(lam * s1)


@pytest.mark.parametrize(
    ("key", "name", "mode"),
    [("LTR", "t", 3), ("LS", "s", 4), ("LXAL", "Bxa", 4), ("LYKA", "Byk", 4),
     ("LVYKA", "SVyk", 4), ("LSGKP", "sigma_kappa", 4), ("LSGAL", "sigma_alpha", 4),
     ("LMY", "My", 4)],
)  # fmt: skip
def test_linear_scaling_factors(tyre, key, name, mode) -> None:
    """Factors that multiply one quantity: (50)→t, (80)→s, (59), (68), (73), (88), (89), (84)."""
    point = (FZ, -0.07, 0.06, 0.03)
    base = float(tyre.evaluate(*point, use_mode=mode)[name])
    scaled = float(tyre.with_params(**{key: 0.7}).evaluate(*point, use_mode=mode)[name])
    assert base != 0.0
    assert scaled == pytest.approx(0.7 * base, rel=1e-12)


def test_LRES_scales_the_camber_free_residual_torque(tyre) -> None:
    """(54): λMr multiplies the q_Dz6, q_Dz7 part of D_r; the camber part stays."""
    on = tyre.with_params(LRES=1.0)
    dr0, dr1 = (float(t.evaluate(FZ, 0, 0.02, 0.0).Dr) for t in (tyre, on))
    assert dr0 == 0.0 and dr1 != 0.0  # the file's LRES = 0 removes it at γ = 0
    assert float(tyre.evaluate(FZ, 0, 0.02, 0.05).Dr) != 0.0


def test_camber_scalings(tyre) -> None:
    """λγy scales the camber seen by F_y0 (31): F_y0(γ; λγy = 0.5) = F_y0(γ/2; 1)."""
    half = tyre.with_params(LGAY=0.5)
    a = np.linspace(-0.3, 0.3, 13)
    np.testing.assert_allclose(half.evaluate(FZ, 0, a, 0.08, use_mode=2).Fy,
                               tyre.evaluate(FZ, 0, a, 0.04, use_mode=2).Fy, rtol=1e-13)
    # λγx (19) with p_Dx3 set, λγz (47) through S_Ht (52)
    t = tyre.with_params(PDX3=5.0)
    assert float(t.with_params(LGAX=0.5).evaluate(FZ, 0, 0, 0.08).mux) == pytest.approx(
        float(t.evaluate(FZ, 0, 0, 0.04).mux), rel=1e-14)
    assert float(tyre.with_params(LGAZ=0.5).evaluate(FZ, 0, 0, 0.08).SHt) == pytest.approx(
        float(tyre.evaluate(FZ, 0, 0, 0.04).SHt), rel=1e-14)


def test_overturning_scalings(tyre) -> None:
    """(83): λVMx on q_sx1, λMx on the camber and F_y parts."""
    t = tyre.with_params(QSX1=0.01, QSX2=0.3, QSX3=0.05)
    point = (FZ, 0.0, 0.05, 0.03)
    base = float(t.evaluate(*point).Mx)
    only_shift = float(t.with_params(LMX=0.0).evaluate(*point).Mx)
    assert only_shift == pytest.approx(t.params["UNLOADED_RADIUS"] * FZ * 0.01, rel=1e-12)
    assert float(t.with_params(LVMX=0.0).evaluate(*point).Mx) == pytest.approx(
        base - only_shift, rel=1e-12)
