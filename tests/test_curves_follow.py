"""The GUI's fast path with a comparison tyre (B): Session.curves(follow=True) evaluates
the edited tyre only and takes the baseline and B from the previous point when their
sweeps are the same; the complete set (drawn right after) is exactly the full one."""

from __future__ import annotations

import math

import numpy as np

from explorer.compute import compute_curves
from explorer.session import Session
from models import load_tyre
from tests.conftest import PRESETS

PLOTS = ("Fy_alpha", "Fx_kappa")


def _session() -> Session:
    s = Session(load_tyre(PRESETS / "tyres" / "mf52_205_60R15_car.tir"))
    s.load_comparison((PRESETS / "tyres" / "swift_205_60R15_manual.tir").read_bytes(),
                      "swift_205_60R15_manual.tir")
    s.edit("LMUY", 0.9)
    return s


def _full(s: Session):
    st = s.snapshot()
    return compute_curves(st.tyre, st.baseline, st.point, st.settings, plots=PLOTS,
                          comparison=st.comparison, comparison_label=st.comparison_label)


def _series(curves, role: str):
    return {k: p.series[[x.role for x in p.series].index(role)].y
            for k, p in curves.plots.items()}


def test_an_fz_change_draws_the_edited_tyre_at_once_and_b_follows():
    s = _session()
    before = s.curves(plots=PLOTS)  # complete, cached
    s.set_point(Fz=s.point.Fz * 1.2)
    fast = s.curves(plots=PLOTS, follow=True)
    assert not fast.complete and fast.evaluations == 1  # the edited tyre only
    full = _full(s)
    for role in ("current", "marker"):  # the edited tyre's curves: the new point's
        for key, y in _series(fast, role).items():
            np.testing.assert_array_equal(y, _series(full, role)[key])
    for role in ("baseline", "comparison"):  # B and the baseline: the previous point's
        for key, y in _series(fast, role).items():
            np.testing.assert_array_equal(y, _series(before, role)[key])
            assert not np.allclose(y, _series(full, role)[key], equal_nan=True)
    for key in PLOTS:
        np.testing.assert_array_equal(fast.plots[key].x, full.plots[key].x)
    # Nothing of the fast set was cached: the next call is the complete one, exactly.
    complete = s.curves(plots=PLOTS)
    assert complete.complete and complete.evaluations == 3
    for key, plot in complete.plots.items():
        assert plot.layout == full.plots[key].layout
        for a, b in zip(plot.series, full.plots[key].series, strict=True):
            np.testing.assert_array_equal(a.y, b.y)
    # With everything cached, the fast path is complete.
    assert s.curves(plots=PLOTS, follow=True).complete


def test_a_change_that_moves_a_shown_sweep_is_computed_complete():
    s = _session()
    s.curves(plots=PLOTS)
    s.set_point(alpha=math.radians(3.0))  # the α sweep holds the point's α: new grid
    curves = s.curves(plots=PLOTS, follow=True)
    assert curves.complete and curves.evaluations == 3
    s.curves(plots=("Re_Fz",))
    s.set_point(Fz=5000.0)  # Re–Fz sweeps Fz itself
    assert s.curves(plots=("Re_Fz",), follow=True).complete


def test_without_edits_or_comparison_nothing_is_stale():
    s = Session(load_tyre(PRESETS / "tyres" / "mf52_205_60R15_car.tir"))
    s.curves(plots=PLOTS)
    s.set_point(Fz=5000.0)
    curves = s.curves(plots=PLOTS, follow=True)
    assert curves.complete and curves.evaluations == 1  # the baseline is the tyre
