"""MF-MCTyre 1.1 properties: slip-stiffness identities, the camber Magic Formula, combined
reducing to pure slip, scaling semantics, mirroring, USE_MODE, limits and robustness.

Run on the documented parameter set (every term on) and, when present, on the project's
motorcycle preset.
"""

from __future__ import annotations

import importlib
import math

import numpy as np
import pytest

import models.blocks
import models.mfmc as mc
from tests.mfmc_data import DOCUMENTED, motorcycle_preset

mc_params = importlib.import_module("models.mfmc.params")


def _preset_params():
    path = motorcycle_preset()
    from models.tyre import load_tyre

    return dict(load_tyre(path).params)


@pytest.fixture(params=["documented", "preset"])
def params(request) -> dict[str, float]:
    return dict(DOCUMENTED) if request.param == "documented" else _preset_params()


LIMIT_KEYS = ("FZMIN", "FZMAX", "KPUMIN", "KPUMAX", "ALPMIN", "ALPMAX", "CAMMIN", "CAMMAX")


def no_limits(params):
    return {k: v for k, v in params.items() if k not in LIMIT_KEYS}


# -- slip stiffnesses are the slopes they claim to be ---------------------------------------


def test_Kx_is_the_slope_of_Fx0_at_zero_kappa_x(params):
    Fz, h = 1.2 * params["FNOMIN"], 1e-6
    r = mc.evaluate(params, Fz, 0.0, 0.0, 0.1, use_mode=3)
    k0 = -float(r["SHx"])  # κ_x = 0 (117)
    f = mc.evaluate(params, Fz, np.array([k0 - h, k0 + h]), 0.0, 0.1, use_mode=3).Fx
    assert (f[1] - f[0]) / (2 * h) == pytest.approx(float(r["Kx"]), rel=1e-6)  # (123)


def test_Ky_is_the_slope_of_Fy0_at_zero_alpha_y(params):
    Fz, h = 0.8 * params["FNOMIN"], 1e-6
    r = mc.evaluate(params, Fz, 0.0, 0.0, 0.0, use_mode=3)
    a0 = -float(r["SHy"])  # α_y = 0 (129)
    f = mc.evaluate(params, Fz, 0.0, np.array([a0 - h, a0 + h]), 0.0, use_mode=3).Fy
    assert (f[1] - f[0]) / (2 * h) == pytest.approx(float(r["Ky"]), rel=1e-6)  # (135)


def test_Kz_is_the_slope_of_Mz_at_zero_slip_angle(params):
    """(157) K_z = −t·K_y ≈ ∂M_z/∂α at α = 0; exact once the shifts are off (S_Hy = 0,
    S_Hr = 0: then F_y0(0) = 0 and M_zr has zero slope), with t(0) = D_t since S_Ht = 0."""
    p = {**params, "LHY": 0.0, "QHZ1": 0.0, "QHZ2": 0.0, "QHZ3": 0.0, "QHZ4": 0.0}
    Fz, h = 1.2 * p["FNOMIN"], 1e-6
    r = mc.evaluate(p, Fz, 0.0, 0.0, 0.0, use_mode=3)
    f = mc.evaluate(p, Fz, 0.0, np.array([-h, h]), 0.0, use_mode=3).Mz
    assert float(r["Kz"]) > 0  # ISO: K_y < 0, t > 0
    assert (f[1] - f[0]) / (2 * h) == pytest.approx(float(r["Kz"]), rel=1e-6)
    assert float(r["Kz"]) == pytest.approx(-float(r["Dt"]) * float(r["Ky"]), rel=1e-14)


@pytest.mark.parametrize("lgay", [1.0, 1.3])
def test_Kgamma_is_the_slope_of_Fy0_in_camber_at_zero_slip(params, lgay):
    """(139): K_γ = ∂F_y0/∂γ_y at α_y = 0, γ = 0; with (130) ∂F_y0/∂γ = K_γ·λ_γy."""
    p = {**params, "LGAY": lgay}
    Fz, h = 1.1 * p["FNOMIN"], 1e-6
    r = mc.evaluate(p, Fz, 0.0, 0.0, 0.0, use_mode=3)
    a0 = -float(r["SHy"])
    f = mc.evaluate(p, Fz, 0.0, a0, np.array([-h, h]), use_mode=3).Fy
    assert (f[1] - f[0]) / (2 * h) == pytest.approx(float(r["Kgam"]) * lgay, rel=1e-6)


def test_camber_force_alone_follows_the_camber_magic_formula(params):
    """At α_y = 0 the slip term of (128) vanishes: F_y0 = D_y(γ)·sin[C_γ·arctan{…γ_y…}]."""
    p = no_limits(params)
    Fz = 1.3 * p["FNOMIN"]
    gammas = np.linspace(-1.0, 1.0, 41)
    r0 = mc.evaluate(p, Fz, 0.0, 0.0, 0.0, use_mode=3)
    a0 = -float(r0["SHy"])
    r = mc.evaluate(p, Fz, 0.0, a0, gammas, use_mode=3)
    q = mc.prepare(p)
    dfz = (Fz - q.FNOMIN * q.LFZO) / (q.FNOMIN * q.LFZO)
    for gamma, Fy in zip(gammas, r.Fy, strict=True):
        gy = gamma * q.LGAY
        Dy = q.PDY1 * math.exp(q.PDY2 * dfz) * (1 - q.PDY3 * gy**2) * q.LMUY * Fz  # (132)
        Cg = q.PCY2 * q.LCC  # (138)
        Kg = (q.PKY6 + q.PKY7 * dfz) * Fz * q.LKC  # (139)
        Eg = min(q.PEY5 * q.LEC, 1.0)  # (140)
        Bg = Kg / (Cg * Dy)  # (141)
        expected = Dy * math.sin(Cg * math.atan(Bg * gy - Eg * (Bg * gy - math.atan(Bg * gy))))
        assert Fy == pytest.approx(expected, rel=1e-8, abs=1e-9)


def test_positive_camber_pushes_like_positive_slip_angle():
    """W-axis (ISO): α > 0 gives F_y < 0, and camber adds to it (Table 34's figure)."""
    r = mc.evaluate(DOCUMENTED, 1600.0, 0.0, np.array([0.0, 0.05]), np.array([0.3, 0.0]))
    assert (r.Fy < 0).all()


# -- combined slip reduces to pure slip ------------------------------------------------


def test_combined_reduces_to_pure_slip(params):
    Fz = params["FNOMIN"]
    kappa = np.linspace(-0.3, 0.3, 13)
    alpha = np.linspace(-0.2, 0.2, 11)
    gamma = 0.4
    # No slip angle: α_s = S_Hxα (160) makes G_xα = 1 (166), so F_x = F_x0.
    r4 = mc.evaluate(params, Fz, kappa, 0.0, gamma, use_mode=4)
    r3 = mc.evaluate(params, Fz, kappa, 0.0, gamma, use_mode=3)
    np.testing.assert_allclose(r4.Fx, r3.Fx, rtol=1e-12)
    # No longitudinal slip: κ_s = S_Hyκ gives G_yκ = 1 (177) and S_Vyκ(κ = 0) = 0 (175).
    r4 = mc.evaluate(params, Fz, 0.0, alpha, gamma, use_mode=4)
    r3 = mc.evaluate(params, Fz, 0.0, alpha, gamma, use_mode=3)
    np.testing.assert_allclose(r4.Fy, r3.Fy, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(r4["Gyk"], 1.0, rtol=1e-12)
    # ... and M_z (178) becomes (143) plus the moment of the rolling-resistance F_x.
    np.testing.assert_allclose(r4.Mz, r3.Mz + r4["s"] * r4.Fx, rtol=1e-10, atol=1e-9)


def test_free_rolling_carries_the_rolling_resistance_force(params):
    """(125): S_Hx makes F_x0(κ = 0) ≈ K_x·S_Hx + S_Vx = −q_sy1·F_z·λ_My (drag, ISO)."""
    for lmy in (1.0, 2.0):
        p = {**params, "LMY": lmy}
        Fz = p["FNOMIN"]
        r = mc.evaluate(p, Fz, 0.0, 0.0, 0.0, use_mode=3)
        drag = -p.get("QSY1", 0.0) * Fz * lmy
        assert float(r.Fx) == pytest.approx(drag, rel=1e-3, abs=1e-6)


# -- scaling factors of Tables 28–30 ---------------------------------------------------------


@pytest.mark.parametrize(
    ("key", "quantity"),
    [
        ("LMUY", "Dy"), ("LKY", "Ky"), ("LKC", "Kgam"), ("LCC", "Cgam"), ("LEC", "Egam"),
        ("LCY", "Cy"), ("LMUX", "Dx"), ("LKX", "Kx"), ("LCX", "Cx"), ("LTR", "Dt"),
        ("LKYKA", "SVyk"), ("LXAL", "Bxa"), ("LYKA", "Byk"), ("LSGKP", "sigma_kappa"),
        ("LSGAL", "sigma_alpha"),
    ],
)  # fmt: skip
def test_a_scaling_factor_multiplies_its_quantity(key, quantity):
    base = {**DOCUMENTED, "PEY5": -0.5}  # keep E_γ·λ_Eγ below its clip at 1
    args = (1700.0, 0.07, 0.05, 0.35)
    r1 = mc.evaluate(base, *args)
    r2 = mc.evaluate({**base, key: 1.37}, *args)
    assert float(r2[quantity]) == pytest.approx(1.37 * float(r1[quantity]), rel=1e-8)


def test_camber_scalings_act_on_gamma():
    """(118), (130), (148): λ_γ scales the camber angle seen by its own formulas only."""
    Fz, kappa, alpha = 1800.0, 0.05, 0.04
    scaled = mc.evaluate({**DOCUMENTED, "LGAY": 1.5}, Fz, kappa, alpha, 0.2, use_mode=3)
    plain = mc.evaluate(DOCUMENTED, Fz, kappa, alpha, 0.3, use_mode=3)
    assert float(scaled["Fy0"]) == pytest.approx(float(plain["Fy0"]), rel=1e-12)
    assert float(scaled["Fx0"]) != pytest.approx(float(plain["Fx0"]), rel=1e-6)
    scaled = mc.evaluate({**DOCUMENTED, "LGAX": 2.0}, Fz, kappa, alpha, 0.2, use_mode=3)
    plain = mc.evaluate(DOCUMENTED, Fz, kappa, alpha, 0.4, use_mode=3)
    assert float(scaled["Fx0"]) == pytest.approx(float(plain["Fx0"]), rel=1e-12)
    scaled = mc.evaluate({**DOCUMENTED, "LGAZ": 0.5}, Fz, kappa, alpha, 0.4, use_mode=3)
    plain = mc.evaluate(DOCUMENTED, Fz, kappa, alpha, 0.2, use_mode=3)
    for name in ("Dt", "Bt", "Dr", "SHr"):
        assert float(scaled[name]) == pytest.approx(float(plain[name]), rel=1e-12)


def test_shift_scalings_switch_ply_steer_and_rolling_resistance_off():
    r = mc.evaluate({**DOCUMENTED, "LHY": 0.0}, 1600.0, 0.0, 0.0, 0.0)
    assert float(r["SHy"]) == 0.0  # (137)
    r = mc.evaluate({**DOCUMENTED, "LVX": 0.0, "LMY": 0.0}, 1600.0, 0.0, 0.0, 0.0, use_mode=3)
    assert float(r["SHx"]) == 0.0 and float(r.Fx) == 0.0  # (125), (126)


def test_nominal_load_scaling_changes_the_load_increment():
    r = mc.evaluate({**DOCUMENTED, "LFZO": 1.25}, 2000.0, 0.0, 0.0, 0.0)
    assert float(r["dfz"]) == pytest.approx(0.0, abs=1e-15)  # (113)–(114)


# -- USE_MODE (Table 40), mirroring, limits ---------------------------------------------------


def test_use_mode_masks_follow_table_40():
    args = (1600.0, 0.05, 0.05, 0.2)
    full = mc.evaluate(DOCUMENTED, *args, use_mode=3)
    expect = {0: {"Fz"}, 1: {"Fx", "Fz", "My"}, 2: {"Fy", "Fz", "Mx", "Mz"}}
    for mode, present in expect.items():
        r = mc.evaluate(DOCUMENTED, *args, use_mode=mode)
        for name in ("Fx", "Fy", "Fz", "Mx", "My", "Mz"):
            if name in present:
                assert float(r[name]) == pytest.approx(float(full[name]), rel=1e-14), (mode, name)
            else:
                assert float(r[name]) == 0.0, (mode, name)
    # dynamic USE_MODEs evaluate their steady-state part here (14 → 4)
    assert float(mc.evaluate(DOCUMENTED, *args, use_mode=14).Fy) == float(
        mc.evaluate(DOCUMENTED, *args, use_mode=4).Fy
    )


def test_negative_use_mode_mirrors_the_tyre():
    Fz, kappa, alpha, gamma = 1600.0, 0.05, np.linspace(-0.2, 0.2, 9), 0.3
    left = mc.evaluate(DOCUMENTED, Fz, kappa, alpha, gamma, use_mode=-4)
    right = mc.evaluate(DOCUMENTED, Fz, kappa, -alpha, -gamma, use_mode=4)
    np.testing.assert_allclose(left.Fx, right.Fx, rtol=1e-14)
    np.testing.assert_allclose(left.My, right.My, rtol=1e-14)
    for name in ("Fy", "Mx", "Mz", "Fy0_gamma0", "Fy_prime", "Mzr", "Mzr0", "s"):
        np.testing.assert_allclose(left[name], -right[name], rtol=1e-14)
    # the mirrored result still satisfies (178)
    np.testing.assert_allclose(
        left.Mz, -left["t"] * left["Fy_prime"] + left["Mzr"] + left["s"] * left.Fx, rtol=1e-12
    )


def test_validity_ranges_clip_and_scale():
    p = DOCUMENTED
    r = mc.evaluate(p, 1600.0, 0.0, np.array([0.2, 0.5]), 0.0)
    assert r.clipped.alpha.tolist() == [False, True]
    assert r.Fy[1] == pytest.approx(float(mc.evaluate(p, 1600.0, 0.0, p["ALPMAX"], 0.0).Fy))
    # below FZMIN: the outputs at FZMIN scaled by Fz/FZMIN
    low = mc.evaluate(p, 50.0, 0.05, 0.05, 0.1)
    at_min = mc.evaluate(p, p["FZMIN"], 0.05, 0.05, 0.1)
    for name in ("Fx", "Fy", "Mx", "My", "Mz"):
        assert float(low[name]) == pytest.approx(float(at_min[name]) * 50.0 / p["FZMIN"])
    assert bool(low.clipped.Fz_low)
    # lifted off: no force, even with limits off
    for limits in (True, False):
        r = mc.evaluate(p, -10.0, 0.1, 0.1, 0.5, limits=limits)
        assert all(float(r[name]) == 0.0 for name in ("Fx", "Fy", "Fz", "Mx", "My", "Mz"))


# -- large camber, robustness, vectorisation -----------------------------------------------


@pytest.mark.parametrize("limits", [True, False])
def test_camber_up_to_60_degrees_is_finite_and_smooth(params, limits):
    """No jumps over γ ∈ [−60°, 60°]: the second difference stays O(h²)."""
    gamma = np.linspace(-math.radians(60), math.radians(60), 2401)
    Fz = params["FNOMIN"]
    p = params if limits else no_limits(params)
    for kappa, alpha in ((0.0, 0.0), (0.05, 0.05), (-0.1, -0.08)):
        r = mc.evaluate(p, Fz, kappa, alpha, gamma)
        for name in ("Fx", "Fy", "Mx", "My", "Mz"):
            y = r[name]
            assert np.isfinite(y).all(), name
            scale = Fz if name[0] == "F" else Fz * params["UNLOADED_RADIUS"]
            d2 = np.abs(np.diff(y, 2))
            # A jump of 1 % of the scale would show as d2 ≈ 0.01·scale; a smooth curve
            # has d2 ≈ |y''|·h² ≈ scale·h² here. A kink (clip of E at 1) gives ≈ h·Δy'.
            assert d2.max() < 1e-3 * scale, (name, kappa, alpha, d2.max() / scale)


def test_zero_and_extreme_inputs_give_no_nan():
    p = no_limits(DOCUMENTED)
    Fz = np.array([0.0, 1e-9, 1.0, 1600.0, 1e5])[:, None]
    kappa = np.array([-1.0, -1e-12, 0.0, 1e-12, 1.0, 50.0])[None, :]
    for alpha in (0.0, -1.5, 1.5):
        for gamma in (0.0, -1.4, 1.4):
            r = mc.evaluate(p, Fz, kappa, alpha, gamma, Vx=0.0)
            for name, value in r.as_dict().items():
                assert np.isfinite(value).all(), name


@pytest.mark.parametrize("key", [k for k in mc_params.SCALING_FACTORS if k != "LFZO"])
def test_any_scaling_factor_at_zero_gives_finite_output(key):
    """A GUI slider pulled to 0 must not divide by zero anywhere. (λ_Fz0 = 0 is no tyre:
    df_z (113) becomes F_z/ε and exp(p_Kx3·df_z) overflows; it is left out.)"""
    r = mc.evaluate({**DOCUMENTED, key: 0.0}, np.array([0.0, 800.0, 1600.0, 3000.0]),
                    0.05, 0.05, np.array([0.0, 0.3, -0.8, 1.0]))  # fmt: skip
    for name, value in r.as_dict().items():
        assert np.isfinite(value).all(), (key, name)


def test_broadcasting_and_chunked_path_agree_with_pointwise_evaluation(monkeypatch):
    rng = np.random.default_rng(7)
    n = 3000
    Fz = rng.uniform(200, 3500, n)
    kappa = rng.uniform(-0.4, 0.4, n)
    alpha = rng.uniform(-0.3, 0.3, n)
    gamma = rng.uniform(-1.0, 1.0, n)
    whole = mc.evaluate(DOCUMENTED, Fz, kappa, alpha, gamma, 20.0)
    monkeypatch.setattr(models.blocks, "BLOCK", 128)  # force the sliced path
    sliced = mc.evaluate(DOCUMENTED, Fz, kappa, alpha, gamma, 20.0)
    assert sliced.names() == whole.names()
    for name, value in whole.as_dict().items():
        np.testing.assert_array_equal(sliced[name], value, err_msg=name)
    for name, flag in whole.clipped.as_dict().items():
        np.testing.assert_array_equal(getattr(sliced.clipped, name), flag)
    i = 1234
    one = mc.evaluate(DOCUMENTED, Fz[i], kappa[i], alpha[i], gamma[i], 20.0)
    for name in ("Fx", "Fy", "Mz", "Mx", "My"):
        assert float(one[name]) == whole[name][i]
    grid = mc.evaluate(DOCUMENTED, 1600.0, kappa[:5, None], alpha[None, :7], 0.2)
    assert grid.shape == (5, 7) and grid.Fy.shape == (5, 7)


# -- the data-set checks -----------------------------------------------------------------


def test_documented_set_has_no_warnings():
    assert mc.check_parameters(DOCUMENTED) == []


def test_cy_plus_cgamma_not_below_two_is_warned():
    warnings = mc.check_parameters({**DOCUMENTED, "PCY2": 1.2})
    assert len(warnings) == 1
    assert "C_y + C_γ" in warnings[0] and "(129)" in warnings[0] and "2.13" in warnings[0]
    # the scaled shape factors count: LCC can push a legal set over the edge
    assert mc.check_parameters({**DOCUMENTED, "LCC": 1.9})
    assert not mc.check_parameters({**DOCUMENTED, "LCY": 0.5, "PCY2": 1.2})
    named = mc.check_parameters({**DOCUMENTED, "PCY2": 1.2}, source="bike.tir")
    assert named[0].startswith("bike.tir: PCY1, PCY2: ")


def test_other_data_set_checks():
    assert "(138)" in mc.check_parameters({**DOCUMENTED, "PCY2": 0.0})[0]
    assert "(140)" in mc.check_parameters({**DOCUMENTED, "PEY5": 1.5})[0]
    assert "(99)" in mc.check_parameters({**DOCUMENTED, "WIDTH": 0.0})[0]


def test_missing_scale_is_a_tyre_file_error():
    from models.errors import TyreFileError

    with pytest.raises(TyreFileError, match="FNOMIN"):
        mc.evaluate({k: v for k, v in DOCUMENTED.items() if k != "FNOMIN"}, 1.0, 0, 0, 0)


def test_tyre_layer_dispatches_to_mfmc():
    path = motorcycle_preset()
    from models.schema import ModelKind
    from models.tyre import load_tyre

    tyre = load_tyre(path)
    assert tyre.model == ModelKind.MC11
    args = (1500.0, 0.04, np.linspace(-0.1, 0.1, 5), 0.6)
    r = tyre.evaluate(*args, Vx=12.0)
    direct = mc.evaluate(dict(tyre.params), *args, 12.0, use_mode=abs(tyre.use_mode) % 10)
    assert r.model == mc.MODEL_NAME
    for name in ("Fx", "Fy", "Mz", "Mx", "My", "Kgam", "Bgam", "Cgam", "Egam"):
        np.testing.assert_array_equal(r[name], direct[name])


def test_mc_specific_terms_of_the_shared_5_2_functions():
    """The MF-Tyre 5.2 functions MF-MCTyre shares keep the MC differences: E_xα ≤ 1 (164)
    (no limit in (62)), S_Vyκ scaled by LKYKA (175) not LVYKA (73), and (186) without the
    (85) fallback when q_sy1 = q_sy2 = 0."""
    from models.mf52 import combined as shared

    p = mc.prepare({**DOCUMENTED, "REX1": 1.5, "REX2": 0.0})
    r = mc.evaluate(p, 1600.0, 0.05, 0.1, 0.2)
    assert float(r["Exa"]) == 1.0  # (164)
    assert float(shared.longitudinal(p, 0.0, 0.05, 0.1, 1.0)["Exa"]) == 1.5  # (62), 5.2 terms
    base = mc.evaluate(DOCUMENTED, 1600.0, 0.05, 0.1, 0.2)
    assert float(base.SVyk) != 0.0
    half = mc.evaluate({**DOCUMENTED, "LKYKA": 0.5}, 1600.0, 0.05, 0.1, 0.2)
    assert float(half.SVyk) == pytest.approx(0.5 * float(base.SVyk), rel=1e-14)
    assert float(mc.evaluate({**DOCUMENTED, "LVYKA": 0.5}, 1600.0, 0.05, 0.1, 0.2).SVyk) == (
        float(base.SVyk))
    q = {**DOCUMENTED, "QSY1": 0.0, "QSY2": 0.0, "QSY3": 0.01, "QSY4": 0.002, "LONGVL": 20.0}
    Fz, Vx = 1500.0, 30.0
    v = Vx / 20.0
    expected = -q["UNLOADED_RADIUS"] * Fz * (0.01 * v + 0.002 * v**4) * q.get("LMY", 1.0)
    assert float(mc.evaluate(q, Fz, 0.02, 0.0, 0.0, Vx).My) == pytest.approx(expected, rel=1e-13)


# -- what the review asked for: mode-independent intermediates, curve-level scaling -------


def test_intermediates_are_the_same_in_every_mode():
    """`eval --all` and the teaching view get the same quantities whatever the mode; in
    modes 0–3 the combined-moment intermediates are those of mode 4, t and M_zr the pure
    ones (as MF-Tyre 5.2 gives them)."""
    args = (1700.0, 0.06, 0.08, 0.3)
    r4 = mc.evaluate(DOCUMENTED, *args, use_mode=4)
    for mode in (1, 2, 3):
        r = mc.evaluate(DOCUMENTED, *args, use_mode=mode)
        assert set(r.names()) == set(r4.names()), mode
        for name in ("alpha_t_eq", "alpha_r_eq", "s", "Fy_prime"):
            assert float(r[name]) == pytest.approx(float(r4[name]), rel=1e-12), name
        assert float(r["t"]) == pytest.approx(float(r["t0"]), rel=1e-12)


def _fy0_curve(params, alpha):
    return np.asarray(mc.evaluate(params, 1600.0, 0.0, alpha, 0.0, use_mode=2).Fy)


def test_lmuy_scales_the_peak_and_lky_the_slope_of_the_curve():
    """(132)–(133): λμy multiplies D_y, not K_y (135); λKy multiplies K_y, not D_y. On the
    curve: the peak |F_y0| follows λμy, the slope at α = 0 follows λKy."""
    # No ply-steer shift (the origin at α = 0) and C_y > 1, so the curve reaches its peak
    # D_y inside the sweep (with C_y ≤ 1 the sweep ends below the asymptote, at a level
    # that depends on B_y too).
    base = {**no_limits(DOCUMENTED), "PHY1": 0.0, "PCY1": 1.4}
    alpha = np.linspace(-0.6, 0.6, 24001)
    h = 1e-6
    slope = lambda p: (_fy0_curve(p, h) - _fy0_curve(p, -h)) / (2 * h)  # noqa: E731
    peak = lambda p: np.abs(_fy0_curve(p, alpha)).max()  # noqa: E731
    p0, pmu, pky = base, {**base, "LMUY": 0.8}, {**base, "LKY": 1.3}
    assert peak(pmu) / peak(p0) == pytest.approx(0.8, rel=1e-6)
    assert slope(pmu) == pytest.approx(slope(p0), rel=1e-6)
    assert slope(pky) / slope(p0) == pytest.approx(1.3, rel=1e-6)
    assert peak(pky) == pytest.approx(peak(p0), rel=1e-6)


def test_nominal_load_scaling_scales_the_cornering_stiffness_with_the_load():
    """(135): K_y(λFz0·F_z; λFz0) = λFz0·K_y(F_z; 1): the stiffness curve stretches with
    the scaled nominal load (the sine's argument sees F_z/(…·F_z0·λFz0))."""
    lam = 1.25
    for Fz in (600.0, 1600.0, 3000.0):
        plain = float(mc.evaluate(DOCUMENTED, Fz, 0.0, 0.0, 0.2)["Ky"])
        scaled = float(mc.evaluate({**DOCUMENTED, "LFZO": lam}, lam * Fz, 0.0, 0.0, 0.2)["Ky"])
        assert scaled == pytest.approx(lam * plain, rel=1e-9)


def test_a_million_random_points_are_finite(params):
    """As for MF-Tyre 5.2: 10⁶ points from three times the fitted ranges (standstill,
    lift-off and α = ±π/2 included), limits on and off."""
    rng = np.random.default_rng(11)
    n = 1_000_000
    Fz = rng.uniform(0.0, 3 * 4000.0, n)
    Fz[:1000] = 0.0
    kappa = rng.uniform(-3.0, 3.0, n)
    alpha = rng.uniform(-math.pi / 2, math.pi / 2, n)
    alpha[1000:1010] = math.pi / 2
    gamma = rng.uniform(-1.5, 1.5, n)
    Vx = rng.uniform(0.0, 90.0, n)
    Vx[:2000] = 0.0
    for p in (params, no_limits(params)):
        r = mc.evaluate(p, Fz, kappa, alpha, gamma, Vx=Vx)
        for name in ("Fx", "Fy", "Mx", "My", "Mz"):
            assert np.isfinite(getattr(r, name)).all(), name
