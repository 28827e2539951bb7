"""The validity-range flags say the pressure clip (MF-Tyre 6.x) and each model's own
low-load rule, in the flags, in the CLI's note and in the GUI's readout; and the limits
reading 8 adds for MF-Tyre 6.x (E_xα ≤ 1)."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from explorer.commands.eval import _report_clipping
from explorer.panels.summary import readout
from models import load_tyre, mf6x
from models.blocks import BLOCK
from models.mf6x.inputs import LOW_LOAD_LIMITS, LOW_LOAD_NO_LIMITS
from models.result import LOW_LOAD_SCALED, Clipped
from tests.conftest import MANUAL_TYRE
from tests.mf6x_data import synthetic


@pytest.fixture(scope="module")
def p6():
    return synthetic(FZMIN=600.0)


def _pressures(p6) -> np.ndarray:
    return np.array([0.5 * p6.PRESMIN, p6.PRESMIN, p6.NOMPRES, p6.PRESMAX, 2 * p6.PRESMAX])


def test_pressure_clip_is_flagged_per_point(p6) -> None:
    r = mf6x.evaluate(p6, 4000.0, 0.0, 0.05, 0.0, p=_pressures(p6))
    np.testing.assert_array_equal(r.clipped.p, [True, False, False, False, True])
    assert r.clipped.counts()["p"] == 2 and r.clipped.any.tolist() == [True, False, False,
                                                                       False, True]
    np.testing.assert_array_equal(r.clipped.p, r.p_clipped)
    free = mf6x.evaluate(p6, 4000.0, 0.0, 0.05, 0.0, p=_pressures(p6), limits=False)
    assert not free.clipped.p.any()


def test_pressure_flag_survives_the_blocks_of_a_large_evaluation(p6) -> None:
    n = BLOCK + 5
    pres = np.full(n, p6.NOMPRES)
    pres[[3, BLOCK + 2]] = 2 * p6.PRESMAX
    r = mf6x.evaluate(p6, 4000.0, 0.0, 0.05, 0.0, p=pres)
    assert r.clipped.p.shape == (n,)
    assert np.flatnonzero(r.clipped.p).tolist() == [3, BLOCK + 2]
    assert r.clipped.low_load == LOW_LOAD_LIMITS


def test_models_without_pressure_have_an_all_false_pressure_flag() -> None:
    tyre = load_tyre(MANUAL_TYRE)
    small = tyre.evaluate(np.array([3000.0, 4000.0]), 0.0, np.array([[0.0], [5.0]]), 0.0)
    assert small.clipped.p.shape == small.shape and not small.clipped.p.any()
    big = tyre.evaluate(np.full(BLOCK + 1, 4000.0), 0.0, 0.0, 0.0)
    assert big.clipped.p.shape == (BLOCK + 1,) and not big.clipped.p.any()
    assert small.clipped.low_load == big.clipped.low_load == LOW_LOAD_SCALED
    assert set(Clipped.FIELDS) == set(small.clipped.as_dict())


def test_6x_low_load_is_flagged_in_its_own_words_with_limits_on_and_off(p6) -> None:
    on = mf6x.evaluate(p6, np.array([300.0, 4000.0]), 0.0, 0.05, 0.0)
    off = mf6x.evaluate(p6, np.array([300.0, 4000.0]), 0.0, 0.05, 0.0, limits=False)
    # M_x, M_y take their low-load factors with limits on or off (reading 8): both flag it
    assert on.clipped.Fz_low.tolist() == off.clipped.Fz_low.tolist() == [True, False]
    assert on.clipped.low_load == LOW_LOAD_LIMITS and off.clipped.low_load == LOW_LOAD_NO_LIMITS
    assert "FZMIN scaled" not in on.clipped.low_load and "forces at Fz itself" in LOW_LOAD_LIMITS
    # what the wording claims: the force is that at F_z itself, the same as without limits
    assert float(on.Fy[0]) == pytest.approx(float(off.Fy[0]), rel=1e-14)


def test_cli_note_names_pressure_and_the_low_load_rule(p6, capsys) -> None:
    r = mf6x.evaluate(p6, np.array([300.0, 4000.0, 4000.0]), 0.0, 0.05, 0.0,
                      p=np.array([p6.NOMPRES, 2 * p6.PRESMAX, 2 * p6.PRESMAX]))
    _report_clipping("six.tir", r.clipped.counts(), r.clipped.low_load)
    err = capsys.readouterr().err
    assert "clipped (p: 2)" in err
    assert f"1 point(s) with 0 < Fz < FZMIN: {LOW_LOAD_LIMITS}" in err
    low52 = load_tyre(MANUAL_TYRE).evaluate(4000.0, 3.0, 0.0, 0.0)
    _report_clipping("five.tir", low52.clipped.counts(), low52.clipped.low_load)
    err = capsys.readouterr().err
    assert "clipped (kappa: 1)" in err and "p:" not in err and "FZMIN" not in err


def _readout(result, limits: bool = True) -> str:
    state = SimpleNamespace(settings=SimpleNamespace(limits=limits))
    curves = SimpleNamespace(point={"Fx": 1.0, "Fy": 2.0, "Mz": 3.0, "Mx": 4.0, "My": 5.0},
                             clipped=result.clipped.at(0), comparison_point={})
    return readout(state, curves)


def test_gui_readout_names_pressure_and_the_models_low_load_rule(p6) -> None:
    text = _readout(mf6x.evaluate(p6, 300.0, 0.0, 0.05, 0.0, p=2 * p6.PRESMAX))
    assert "**Clipped to the validity range:** pressure p" in text
    assert f"**Fz < FZMIN:** {LOW_LOAD_LIMITS}" in text
    text = _readout(mf6x.evaluate(p6, 300.0, 0.0, 0.05, 0.0, limits=False), limits=False)
    assert "Clipped" not in text and LOW_LOAD_NO_LIMITS in text and "extrapolating" in text
    five = load_tyre(MANUAL_TYRE)
    five_low = five.evaluate(4000.0, 0.0, 0.0, 0.0)
    assert "⚠" not in _readout(five_low)
    assert "**Clipped to the validity range:** κ" in _readout(five.evaluate(4000.0, 3.0, 0, 0))


def test_exa_is_at_most_one_with_limits_only() -> None:
    """Reading 8 (MFeval calculateFx): E_xα (4.E56) ≤ 1 with limits on, as printed without."""
    big, one = synthetic(REX1=1.5, REX2=0.0), synthetic(REX1=1.0, REX2=0.0)
    at = (4000.0, 0.1, 0.2, 0.01)  # α_s large enough for E_xα to matter in G_xα
    capped, ref = mf6x.evaluate(big, *at), mf6x.evaluate(one, *at)
    assert float(capped.Exa) == 1.0
    assert float(capped.Gxa) == float(ref.Gxa) and float(capped.Fx) == float(ref.Fx)
    assert float(capped.Mz) == float(ref.Mz)  # through s·F_x (4.E71)
    free, free_one = mf6x.evaluate(big, *at, limits=False), mf6x.evaluate(one, *at, limits=False)
    assert float(free.Exa) == 1.5
    assert float(free.Fx) != pytest.approx(float(free_one.Fx), rel=1e-4)


def test_turn_slip_guards_are_the_named_readings() -> None:
    """Readings 16–18: where MATLAB MFeval gives NaN, ζ7 = 1 at φ_t = 0, M_zφ∞ ≥ 1e-6 at
    F_z = 0 and S_Hyφ = 0 at V_cx = 0; the outputs stay finite there."""
    from models.mf6x import turn_slip as ts

    p6 = synthetic()
    spin = ts.Spin(phi=np.array([0.0, 0.02]), phit=np.array([0.0, 0.02]),
                   eps_gamma=np.asarray(0.0))
    zeta7, _ = ts.zeta7_8(p6, np.array([4000.0, 0.0]), 0.0, 0.0, 1.0, 1.0, spin)
    assert zeta7[0] == 1.0 and np.isfinite(zeta7[1])  # φ_t = 0: 0/0 read as ζ7 = 1
    assert ts.ZETA7_GUARD == 1e-15 and ts.MZP_INF_MIN == 1e-6 and ts.SHYP_AT_STANDSTILL == 0.0
    r = mf6x.evaluate(p6, np.array([0.0, 4000.0, 4000.0]), 0.05, 0.05, 0.02,
                      np.array([10.0, 0.0, 10.0]), phit=0.0, turn_slip=True, limits=False)
    for name in ("Fx", "Fy", "Mz", "Mx", "My"):
        assert np.isfinite(r[name]).all(), name
    assert np.isfinite(r.SHy[1])  # V_cx = 0: D_Hyφ = 0, S_Hyφ taken as 0 in ζ4
