"""MF-Tyre 6.x USE_MODE (6.x definition), output masks, mirroring, validity ranges incl.
PRESMIN/PRESMAX, low speed, turn slip, and finiteness over 3× the validity ranges."""

from __future__ import annotations

import numpy as np
import pytest

from models import mf6x
from models.mf6x.parameters import TURN_SLIP_DEFAULTS
from tests.mf6x_data import synthetic, synthetic_params

OUTPUTS = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")


@pytest.fixture(scope="module")
def p6():
    return synthetic()


@pytest.mark.parametrize(("use_mode", "mode", "turn_slip", "mirrored"), [
    (124, 4, False, False), (4, 4, False, False), (111, 1, False, False),
    (125, 4, True, False), (5, 4, True, False), (-124, 4, False, True), (433, 3, False, False),
    (2, 2, False, False), (0, 0, False, False),
])  # fmt: skip
def test_use_mode_by_the_6x_definition(use_mode, mode, turn_slip, mirrored) -> None:
    parsed = mf6x.parse_use_mode(use_mode)
    assert (parsed.steady.mode, parsed.turn_slip, parsed.steady.mirrored) == (
        mode, turn_slip, mirrored)


@pytest.mark.parametrize("bad", [6, 149, 634, 1000, 2.5])
def test_use_mode_outside_the_definition_is_refused(bad) -> None:
    with pytest.raises(ValueError, match="USE_MODE"):
        mf6x.parse_use_mode(bad)


def test_output_masks(p6) -> None:
    full = mf6x.evaluate(p6, 4000.0, 0.05, 0.05, 0.02, use_mode=124)
    expected = {0: {"Fz"}, 1: {"Fx", "Fz", "My"}, 2: {"Fy", "Fz", "Mx", "Mz"},
                3: set(OUTPUTS), 4: set(OUTPUTS)}
    for mode, given in expected.items():
        r = mf6x.evaluate(p6, 4000.0, 0.05, 0.05, 0.02, use_mode=100 + mode)
        for name in OUTPUTS:
            assert (float(r[name]) != 0.0) == (name in given), (mode, name)
    pure = mf6x.evaluate(p6, 4000.0, 0.05, 0.05, 0.02, use_mode=3)
    assert float(pure.Fx) == float(full.Fx0) and float(pure.Fy) == float(full.Fy0)
    assert float(pure.Mz) == pytest.approx(float(full.Mz0), rel=1e-14)


def test_mirroring(p6) -> None:
    """A negative USE_MODE evaluates at (−α, −γ, −φ_t) and negates F_y, M_x, M_z."""
    for ts in (False, True):
        right = mf6x.evaluate(p6, 4000.0, 0.05, 0.07, 0.03, p=2.5e5, use_mode=4,
                              turn_slip=ts, phit=0.05)
        left = mf6x.evaluate(p6, 4000.0, 0.05, -0.07, -0.03, p=2.5e5, use_mode=-4,
                             turn_slip=ts, phit=-0.05)
        for name in ("Fx", "My"):
            assert float(left[name]) == pytest.approx(float(right[name]), rel=1e-14)
        for name in ("Fy", "Mx", "Mz", "Fy0", "Mzr"):
            assert float(left[name]) == pytest.approx(-float(right[name]), rel=1e-14), name


def test_limits_clip_slips_camber_pressure_and_high_load(p6) -> None:
    inside = mf6x.evaluate(p6, p6.FZMAX, p6.KPUMAX, p6.ALPMAX, p6.CAMMAX, p=p6.PRESMAX)
    outside = mf6x.evaluate(p6, 1.5 * p6.FZMAX, 2 * p6.KPUMAX, 2 * p6.ALPMAX, 2 * p6.CAMMAX,
                            p=2 * p6.PRESMAX)
    for name in ("Fx", "Fy", "Mx", "Mz"):
        assert float(outside[name]) == pytest.approx(float(inside[name]), rel=1e-13), name
    assert float(outside.Fz) == 1.5 * p6.FZMAX  # the load is the input
    # M_y (A48) takes the input load and κ (readings 8, 11): more load, more resistance
    assert float(outside.My) < float(inside.My) < 0.0
    flags = outside.clipped
    assert all(bool(getattr(flags, f)) for f in ("kappa", "alpha", "gamma", "Fz_high"))
    assert bool(outside.p_clipped) and float(outside.p_eval) == p6.PRESMAX
    low = mf6x.evaluate(p6, 4000.0, 0.0, 0.0, 0.0, p=0.5 * p6.PRESMIN)
    assert float(low.p_eval) == p6.PRESMIN and bool(low.p_clipped)
    # limits off: nothing clipped
    free = mf6x.evaluate(p6, 1.5 * p6.FZMAX, 2 * p6.KPUMAX, 2 * p6.ALPMAX, 2 * p6.CAMMAX,
                         p=2 * p6.PRESMAX, limits=False)
    assert float(free.p_eval) == 2 * p6.PRESMAX and not bool(free.clipped.any)
    assert float(free.Fx) != pytest.approx(float(inside.Fx), rel=1e-3)


def test_low_load_reaches_only_the_moments() -> None:
    """Reading 8: below FZMIN the forces use F_z itself; D_t, D_r use FZMIN; M_x, M_y
    take F_z·(F_z/FZMIN)² and F_z·(F_z/FZMIN), with limits on or off."""
    p6 = synthetic(FZMIN=600.0, QSY7=1.0)
    Fz = 0.5 * p6.FZMIN
    r = mf6x.evaluate(p6, Fz, 0.02, 0.03, 0.01)
    off = mf6x.evaluate(p6, Fz, 0.02, 0.03, 0.01, limits=False)
    assert float(r.Fx) == pytest.approx(float(off.Fx), rel=1e-14)
    assert float(r.Dt) == pytest.approx(float(off.Dt) * p6.FZMIN / Fz, rel=1e-12)
    assert bool(r.clipped.Fz_low)
    assert float(r.My) == pytest.approx(float(off.My), rel=1e-14)
    # with QSY7 = 1, (A48) ∝ F_z·(F_z/F_z0) → F_z²/FZMIN: a quarter of the load gives 1/16
    quarter = mf6x.evaluate(p6, 0.25 * p6.FZMIN, 0.0, 0.0, 0.0)
    at_min = mf6x.evaluate(p6, p6.FZMIN, 0.0, 0.0, 0.0)
    assert float(quarter.My) == pytest.approx(float(at_min.My) / 16, rel=0.02)  # F_x small


def test_standstill_and_low_speed(p6) -> None:
    """Reading 6: at V_x = 0 with limits on κ and α act as 0 and the shifts vanish: no
    F_x, F_y, M_y, M_z; between 0 and VXLOW the slips are reduced in proportion."""
    r = mf6x.evaluate(p6, 4000.0, 0.1, 0.1, 0.0, 0.0)
    for name in ("Fx", "Fy", "My", "Mz"):
        assert float(r[name]) == 0.0, name
    half = 0.5 * p6.VXLOW
    slow = mf6x.evaluate(p6, 4000.0, 0.1, 0.0, 0.0, half)
    assert float(slow.kappa_eval) == pytest.approx(0.05, rel=1e-14)
    fast = mf6x.evaluate(p6, 4000.0, 0.1, 0.0, 0.0, 2 * p6.VXLOW)
    assert float(fast.kappa_eval) == 0.1
    backwards = mf6x.evaluate(p6, 4000.0, 0.1, 0.0, 0.0, -20.0)
    forwards = mf6x.evaluate(p6, 4000.0, 0.1, 0.0, 0.0, 20.0)
    assert float(backwards.Fx0) == pytest.approx(-float(forwards.Fx0), rel=1e-14)  # reading 7
    assert float(backwards.My) * float(forwards.My) < 0.0


def test_pressure_must_be_positive(p6) -> None:
    with pytest.raises(ValueError, match="pressure"):
        mf6x.evaluate(p6, 4000.0, 0.0, 0.0, 0.0, p=np.array([2e5, 0.0]))


def test_turn_slip_switch(p6) -> None:
    """Off by default; with the switch on γ acts through spin even at φ_t = 0 (4.76), and
    a path curvature reduces the peak forces through ζ1, ζ2 (4.105), (4.77)."""
    off = mf6x.evaluate(p6, 4000.0, 0.05, 0.05, 0.05)
    explicit_zero = mf6x.evaluate(p6, 4000.0, 0.05, 0.05, 0.05, phit=0.3)
    assert float(explicit_zero.Fy) == float(off.Fy)  # φ_t has no effect while off
    on = mf6x.evaluate(p6, 4000.0, 0.05, 0.05, 0.05, turn_slip=True)
    assert float(on.phi) != 0.0
    assert float(on.Fy) != pytest.approx(float(off.Fy), rel=1e-6)
    flat = mf6x.evaluate(p6, 4000.0, 0.05, 0.05, 0.0, turn_slip=True)
    assert float(flat.phi) == 0.0
    assert float(flat.Fx) == pytest.approx(float(mf6x.evaluate(p6, 4000.0, 0.05, 0.05,
                                                               0.0).Fx), rel=1e-12)
    curved = mf6x.evaluate(p6, 4000.0, 0.2, 0.0, 0.0, turn_slip=True, phit=0.5)
    straight = mf6x.evaluate(p6, 4000.0, 0.2, 0.0, 0.0, turn_slip=True)
    assert abs(float(curved.Dx)) < abs(float(straight.Dx))
    via_mode = mf6x.evaluate(p6, 4000.0, 0.05, 0.05, 0.05, use_mode=125)
    assert float(via_mode.Fy) == float(on.Fy)


def test_missing_turn_slip_keys_take_their_defaults() -> None:
    params = synthetic_params()
    for key in TURN_SLIP_DEFAULTS:
        params.pop(key, None)
    p = mf6x.prepare(params)
    assert {key: getattr(p, key) for key in TURN_SLIP_DEFAULTS} == TURN_SLIP_DEFAULTS
    r = mf6x.evaluate(p, 4000.0, 0.05, 0.05, 0.05, turn_slip=True, phit=0.1)
    assert all(np.isfinite(float(r[name])) for name in OUTPUTS)


@pytest.mark.parametrize("limits", [True, False])
@pytest.mark.parametrize("turn_slip", [False, True])
def test_a_million_points_over_three_times_the_ranges_are_finite(p6, limits, turn_slip) -> None:
    rng = np.random.default_rng(61)
    n = 1_000_000 if not turn_slip else 100_000

    def wide(lo, hi):
        mid, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
        return rng.uniform(mid - 3 * half, mid + 3 * half, n)

    Fz = rng.uniform(-0.5 * p6.FZMAX, 3 * p6.FZMAX, n)
    Fz[:1000] = 0.0
    kappa, alpha = wide(p6.KPUMIN, p6.KPUMAX), wide(p6.ALPMIN, p6.ALPMAX)
    alpha = np.clip(alpha, -1.55, 1.55)  # |α| < 90°: tan α finite
    gamma = wide(p6.CAMMIN, p6.CAMMAX)
    Vx = rng.uniform(-10.0, 3 * p6.LONGVL, n)
    Vx[1000:2000] = 0.0
    pres = rng.uniform(0.5 * p6.PRESMIN, 2 * p6.PRESMAX, n)
    phit = rng.uniform(-1.0, 1.0, n)
    with np.errstate(all="raise"):
        r = mf6x.evaluate(p6, Fz, kappa, alpha, gamma, Vx, p=pres, phit=phit, limits=limits,
                          turn_slip=turn_slip)
        for name in OUTPUTS:
            assert np.isfinite(r[name]).all(), name
        part = np.s_[:50_000]  # the intermediates (radii, relaxation lengths …) on a part
        r = mf6x.evaluate(p6, Fz[part], kappa[part], alpha[part], gamma[part], Vx[part],
                          p=pres[part], phit=phit[part], limits=limits, turn_slip=turn_slip)
        for name in ("Re", "rho", "Rl", "a", "b", "sigma_kappa", "sigma_alpha", "Kx", "Ky",
                     "t", "Mzr", "Cz"):
            assert np.isfinite(r[name]).all(), name


def test_turn_slip_factors_by_hand(p6) -> None:
    """(4.75)–(4.79), (4.90), (4.105)–(4.106) at one point: the spin φ from φ_t and camber,
    then ζ1 on D_x, ζ2 on D_y, ζ3 on K_yα (MFeval's form, models.mf6x.turn_slip)."""
    import math

    Fz, kappa, alpha, gamma, Vx, phit = 4000.0, 0.04, 0.06, 0.05, 15.0, 0.08
    on = mf6x.evaluate(p6, Fz, kappa, alpha, gamma, Vx, p=p6.NOMPRES, phit=phit,
                       turn_slip=True)
    off = mf6x.evaluate(p6, Fz, kappa, alpha, gamma, Vx, p=p6.NOMPRES)
    R0, dfz = p6.UNLOADED_RADIUS, (Fz - p6.Fz0s) / p6.Fz0s
    phit_eval = phit * math.cos(alpha)                                    # reading 13
    eps_g = p6.PECP1 * (1 + p6.PECP2 * dfz)                              # (4.90)
    V = math.hypot(Vx, math.tan(alpha) * Vx)
    omega = float(on.omega)
    phi = (-phit_eval * V - (1 - eps_g) * omega * math.sin(gamma)) / V   # (4.75), (4.76)
    assert float(on.phi) == pytest.approx(phi, rel=1e-12)
    Bxp = p6.PDXP1 * (1 + p6.PDXP2 * dfz) * math.cos(math.atan(p6.PDXP3 * kappa))  # (4.106)
    zeta1 = math.cos(math.atan(Bxp * R0 * phi))                          # (4.105)
    assert float(on.Dx) == pytest.approx(zeta1 * float(off.Dx), rel=1e-12)
    Byp = p6.PDYP1 * (1 + p6.PDYP2 * dfz) * math.cos(math.atan(p6.PDYP3 * math.tan(alpha)))
    zeta2 = math.cos(math.atan(Byp * (R0 * abs(phi) + p6.PDYP4 * math.sqrt(R0 * abs(phi)))))
    assert float(on.Dy) == pytest.approx(zeta2 * float(off.Dy), rel=1e-12)  # (4.77)
    zeta3 = math.cos(math.atan(p6.PKYP1 * R0**2 * phi**2))               # (4.79)
    assert float(on.Ky) == pytest.approx(zeta3 * float(off.Ky), rel=1e-12)
    # R_e ↔ ω (reading 13): ω = (1 + κ)·V_x/R_e at the converged R_e
    assert omega == pytest.approx((1 + kappa) * Vx / float(on.Re), rel=1e-12)
