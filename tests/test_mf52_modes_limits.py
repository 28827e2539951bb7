"""USE_MODE (Table 18) output masks and mirroring, validity ranges and their flags, low and
zero load, and robustness far outside the fitted range."""

from __future__ import annotations

import numpy as np
import pytest

from models import load_tyre
from models.errors import TyreFileError
from models.limits import ValidityRange
from models.mf52 import evaluate, prepare
from models.use_mode import parse_use_mode, steady_state_part
from tests.conftest import MANUAL_TYRE, shared_tir_files

OUT = ("Fx", "Fy", "Mx", "My", "Mz")


@pytest.fixture(scope="module")
def tyre():
    # Overturning coefficients switched on so that M_x is not trivially zero.
    return load_tyre(MANUAL_TYRE).with_params(QSX1=0.01, QSX2=0.2, QSX3=0.05)


POINT = (4500.0, -0.06, 0.07, 0.03)


@pytest.mark.parametrize(
    ("mode", "delivered"),
    [(0, set()), (1, {"Fx", "My"}), (2, {"Fy", "Mx", "Mz"}), (3, set(OUT)), (4, set(OUT))],
)
def test_use_mode_output_masks(tyre, mode, delivered) -> None:
    """Table 18: which of F_x, F_y, M_x, M_y, M_z a mode gives; F_z always."""
    r = tyre.evaluate(*POINT, use_mode=mode)
    for name in OUT:
        value = float(r[name])
        assert (value != 0.0) == (name in delivered), (mode, name, value)
    assert float(r.Fz) == POINT[0]
    # The intermediates are there in every mode (the teaching view needs them).
    assert float(r.Kx) > 0 and float(r.Ky) < 0


def test_modes_1_2_3_give_the_pure_slip_values(tyre) -> None:
    r1, r2, r3, r4 = (tyre.evaluate(*POINT, use_mode=m) for m in (1, 2, 3, 4))
    assert float(r1.Fx) == float(r3.Fx) == float(r4.Fx0)
    assert float(r2.Fy) == float(r3.Fy) == float(r4.Fy0)
    assert float(r2.Mz) == float(r3.Mz) == float(r4.Mz0)
    assert float(r4.Fx) != float(r3.Fx) and float(r4.Fy) != float(r3.Fy)


def test_steady_state_part_of_use_mode() -> None:
    assert [steady_state_part(m) for m in (24, -12, 14, 3, 0, -4, 21)] == [4, -2, 4, 3, 0, -4, 1]
    for bad in (5, 9, 35, -7, 2.5, "x"):
        with pytest.raises(ValueError):
            parse_use_mode(bad)


def test_file_use_mode_is_reduced(tyre) -> None:
    """The example file says USE_MODE = 24 (SWIFT); steady state is 4 (combined)."""
    assert tyre.use_mode == 24
    r = tyre.evaluate(*POINT)
    assert r.use_mode == 4
    assert float(r.Fx) == float(tyre.evaluate(*POINT, use_mode=4).Fx)
    assert tyre.evaluate(*POINT, use_mode=14).use_mode == 4


@pytest.mark.parametrize("mode", [1, 2, 3, 4])
def test_negative_use_mode_mirrors_the_tyre(tyre, mode) -> None:
    """Mirroring: evaluate at −α, −γ and change the sign of F_y, M_x, M_z."""
    Fz, kappa, alpha, gamma = POINT
    alpha = np.linspace(-0.3, 0.3, 7)
    mirrored = tyre.evaluate(Fz, kappa, alpha, gamma, use_mode=-mode)
    normal = tyre.evaluate(Fz, kappa, -alpha, -gamma, use_mode=mode)
    assert mirrored.use_mode == -mode
    for name in ("Fx", "My"):
        np.testing.assert_array_equal(mirrored[name], normal[name])
    for name in ("Fy", "Mx", "Mz"):
        np.testing.assert_array_equal(mirrored[name], -normal[name])
    # The lateral force intermediates follow, so F_y = F_y0·G_yκ + S_Vyκ still holds.
    if mode == 4:
        np.testing.assert_allclose(mirrored.Fy, mirrored.Fy0 * mirrored.Gyk + mirrored.SVyk,
                                   rtol=1e-13)


def test_mirrored_tyre_file(tyre) -> None:
    """A file with a negative USE_MODE is mirrored by default."""
    mirrored = tyre.with_params(USE_MODE=-4)
    assert mirrored.use_mode == -4
    a = mirrored.evaluate(4000.0, 0.0, 0.05, 0.0)
    b = tyre.evaluate(4000.0, 0.0, -0.05, 0.0)
    assert float(a.Fy) == -float(b.Fy) and float(a.Fy) < 0  # ... and turns right as before


# --- validity ranges -----------------------------------------------------------------
def test_validity_range_of_the_example_file(tyre) -> None:
    v = ValidityRange.from_params(tyre.params)
    assert v.kappa == (-1.5, 1.5) and v.alpha == (-1.5708, 1.5708)
    assert v.gamma == (-0.2619, 0.2619) and v.Fz == (0.0, 9000.0)


@pytest.mark.parametrize(
    ("index", "outside", "bound", "flag"),
    [(1, 2.5, 1.5, "kappa"), (1, -3.0, -1.5, "kappa"), (2, 2.0, 1.5708, "alpha"),
     (2, -1.7, -1.5708, "alpha"), (3, 0.4, 0.2619, "gamma"), (3, -0.3, -0.2619, "gamma"),
     (0, 12000.0, 9000.0, "Fz_high")],
)  # fmt: skip
def test_inputs_are_clipped_and_flagged(tyre, index, outside, bound, flag) -> None:
    inputs = [4000.0, 0.1, 0.1, 0.02]
    at_bound = list(inputs)
    inputs[index], at_bound[index] = outside, bound
    r, b = tyre.evaluate(*inputs), tyre.evaluate(*at_bound)
    for name in ("Fx", "Fy", "Mz", "My", "Mx"):
        assert float(r[name]) == float(b[name]), name
    assert bool(getattr(r.clipped, flag)) and bool(r.clipped.any)
    assert not bool(b.clipped.any)
    others = set(r.clipped.FIELDS) - {flag}
    assert not any(bool(getattr(r.clipped, name)) for name in others)
    # Without limits the formulas see the input as given.
    free = tyre.evaluate(*inputs, limits=False)
    assert not bool(free.clipped.any)
    assert float(free.Fy) != float(b.Fy) or float(free.Fx) != float(b.Fx)
    if flag == "Fz_high":
        assert float(r.Fz) == 12000.0  # the load output is the load, not the clipped one


def test_flags_are_per_point(tyre) -> None:
    kappa = np.array([-2.0, -1.0, 0.0, 1.0, 2.0])
    r = tyre.evaluate(4000.0, kappa, 0.0, 0.0)
    np.testing.assert_array_equal(r.clipped.kappa, [True, False, False, False, True])
    assert r.clipped.alpha.shape == (5,) and not r.clipped.alpha.any()
    assert r.clipped.counts()["kappa"] == 2


def test_load_below_FZMIN_scales_the_outputs_at_FZMIN(tyre) -> None:
    """0 ≤ F_z < FZMIN: outputs at FZMIN scaled by F_z/FZMIN."""
    t = tyre.with_params(FZMIN=500.0)
    low, at_min = t.evaluate(200.0, 0.05, 0.05, 0.02), t.evaluate(500.0, 0.05, 0.05, 0.02)
    for name in OUT:
        assert float(low[name]) == pytest.approx(0.4 * float(at_min[name]), rel=1e-14), name
        assert float(at_min[name]) != 0.0
    assert bool(low.clipped.Fz_low) and not bool(at_min.clipped.Fz_low)
    assert float(low.Fz) == 200.0
    # Continuous at FZMIN, linear to zero below it.
    Fz = np.array([0.0, 100.0, 250.0, 499.999999, 500.0])
    Fx = t.evaluate(Fz, 0.05, 0.0, 0.0).Fx
    np.testing.assert_allclose(Fx, Fx[-1] * Fz / 500.0, rtol=1e-12)
    # Limits off: the formulas at the load itself.
    free = t.evaluate(200.0, 0.05, 0.05, 0.02, limits=False)
    assert float(free.Fx) != pytest.approx(float(low.Fx), rel=1e-3)


@pytest.mark.parametrize("limits", [True, False])
@pytest.mark.parametrize("Fz", [0.0, -100.0])
def test_no_force_without_load(tyre, Fz, limits) -> None:
    r = tyre.evaluate(Fz, np.array([-0.5, 0.0, 0.3]), 0.2, 0.05, limits=limits)
    for name in (*OUT, "Fz"):
        np.testing.assert_array_equal(r[name], 0.0)
    assert r.clipped.lift_off.all()
    for name in r:
        assert np.isfinite(r[name]).all(), name


def test_robust_far_outside_the_validity_range(tyre) -> None:
    """10⁶ random points from three times the validity range, F_z = 0 and V_x = 0
    included, with and without limits: every output and intermediate is finite."""
    rng = np.random.default_rng(20021)
    n = 1_000_000
    Fz = rng.uniform(-9000.0, 27000.0, n)
    kappa = rng.uniform(-4.5, 4.5, n)
    alpha = rng.uniform(-3 * 1.5708, 3 * 1.5708, n)
    gamma = rng.uniform(-3 * 0.2619, 3 * 0.2619, n)
    Vx = rng.uniform(-50.0, 50.0, n)
    Fz[:1000], Vx[1000:2000], kappa[2000:3000], alpha[3000:4000] = 0.0, 0.0, 0.0, 0.0
    alpha[4000:4100] = np.pi / 2  # tan α in (81) at its pole
    for limits in (True, False):
        r = tyre.evaluate(Fz, kappa, alpha, gamma, Vx, use_mode=4, limits=limits)
        bad = [name for name in r if not np.isfinite(r[name]).all()]
        assert not bad, (limits, bad)


def test_robust_for_every_shared_file() -> None:
    """Every real .tir file evaluates to finite numbers over three times its ranges."""
    files = shared_tir_files()
    if not files:
        pytest.skip("real .tir files not available (../shared/tyre-files/tir is absent)")
    rng = np.random.default_rng(7)
    n = 20_000
    Fz = np.concatenate([[0.0], rng.uniform(-1000.0, 30000.0, n)])
    kappa = np.concatenate([[0.0], rng.uniform(-4.5, 4.5, n)])
    alpha = np.concatenate([[0.0], rng.uniform(-4.7, 4.7, n)])
    gamma = np.concatenate([[0.0], rng.uniform(-0.8, 0.8, n)])
    checked = 0
    for path in files:
        try:
            tyre = load_tyre(path)
        except TyreFileError:  # files made to be rejected; the reader's tests cover them
            continue
        if tyre.model not in ("MF-Tyre 5.2", "SWIFT-Tyre 1.0"):
            continue
        for limits in (True, False):
            r = tyre.evaluate(Fz, kappa, alpha, gamma, limits=limits)
            bad = [name for name in r if not np.isfinite(r[name]).all()]
            assert not bad, (path.name, limits, bad)
        checked += 1
    assert checked > 0


def test_plain_mapping_needs_only_the_basics() -> None:
    """The model runs from a bare mapping: λ = 1 and coefficients 0 when missing."""
    p = prepare({"FNOMIN": 4000.0, "UNLOADED_RADIUS": 0.3, "PCX1": 1.6, "PDX1": 1.0,
                 "PKX1": 20.0, "PCY1": 1.3, "PDY1": -1.0, "PKY1": -15.0, "PKY2": 2.0})
    r = evaluate(p, 4000.0, 0.05, 0.05, 0.0)
    assert p.LMUX == 1.0 and p.PEX1 == 0.0
    assert float(r.Kx) == pytest.approx(80000.0)
    assert np.isfinite([float(r[n]) for n in r]).all()
