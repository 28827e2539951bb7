"""The explorer's session logic without a browser: edits → curves, export, uploads, tabs.

Expected values are written out from the manual's equations and the example file's
coefficients (presets/tyres/swift_205_60R15_manual.tir), not computed the way the
explorer computes them.
"""

from __future__ import annotations

import itertools
import math
import threading

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from explorer.batch import Batch
from explorer.compute import (
    CAMBER_FAMILY_DEG,
    LOAD_FAMILY,
    N_ALPHA,
    N_ELLIPSE,
    N_GAMMA,
    N_KAPPA,
    N_LOAD,
    N_SPEED,
    OperatingPoint,
    Settings,
    compute_curves,
    nice_range,
)
from explorer.session import MAX_UPLOAD_BYTES, LatestOnly, Session
from models import load_tyre
from models.errors import TyreFileError
from models.schema import ModelKind
from tests.conftest import MANUAL_TYRE, PRESETS

# The example file: FNOMIN = 4000 N, LFZO = 1, PDY1 = -0.99006, LVY = 0, PKY1 = -14.946.
FNOMIN = 4000.0
PDY1 = -0.99006
_MANUAL = load_tyre(MANUAL_TYRE)


@pytest.fixture(scope="module")
def manual_tyre():
    return load_tyre(MANUAL_TYRE)


@pytest.fixture
def session(manual_tyre) -> Session:
    return Session(manual_tyre)


def _peak(plot, label="Fy") -> float:
    return float(np.max(np.abs(plot.series_named(label).y)))


# -- edits → curves ----------------------------------------------------------------------
def test_default_point_is_straight_running_at_nominal_load(session):
    p = session.point
    assert (p.Fz, p.alpha, p.kappa, p.gamma) == (FNOMIN, 0.0, 0.0, 0.0)
    assert p.Vx == pytest.approx(16.667)  # LONGVL


def test_lmuy_scales_the_peak_and_keeps_the_cornering_stiffness(session):
    before = session.curves()
    session.edit("LMUY", 0.8)
    after = session.curves()
    # (33)-(34) at Fz = Fz0 (df_z = 0, (14)) and γ = 0: D_y = PDY1·Fz·λμy.
    assert before.point["Dy"] == pytest.approx(PDY1 * FNOMIN, rel=1e-12)
    assert after.point["Dy"] == pytest.approx(PDY1 * FNOMIN * 0.8, rel=1e-12)
    # LVY = 0, so S_Vy = 0 at γ = 0 (39) and the curve's peak is |D_y|: scaled by 0.8
    # (to the sampling of the α grid, where the curve is flat).
    ratio = _peak(after.plots["Fy_alpha"]) / _peak(before.plots["Fy_alpha"])
    assert ratio == pytest.approx(0.8, rel=2e-4)
    # K_y (36) does not contain λμy: the slope at the origin is unchanged, B_y grows 1/0.8.
    assert after.point["Ky"] == pytest.approx(before.point["Ky"], rel=1e-12)
    # (to the signed 1e-6 guard on C·D in (37))
    assert after.point["By"] == pytest.approx(before.point["By"] / 0.8, rel=1e-9)
    # The baseline (the file as loaded) still has the old peak.
    base = after.plots["Fy_alpha"].series_named("as loaded").y
    assert np.max(np.abs(base)) == pytest.approx(_peak(before.plots["Fy_alpha"]), rel=1e-12)


def test_an_edit_costs_one_evaluation_and_a_point_change_two(session):
    session.curves()
    session.edit("LKY", 1.2)
    assert session.curves().evaluations == 1  # baseline samples come from the cache
    session.set_point(alpha=math.radians(2.0))
    assert session.curves().evaluations == 2  # tyre and baseline at the new point
    session.reset()
    assert session.curves().evaluations == 1  # unedited: the tyre is its own baseline


def test_baseline_samples_of_recent_points_are_kept(session):
    """Dragging a slider back over its steps with an edited tyre: the baseline (the file
    as loaded) at a revisited point comes from the cache; a new baseline tyre clears it."""
    from explorer.session import BASELINE_CACHE

    session.edit("LMUY", 0.9)
    loads = [3000.0 + 10.0 * i for i in range(5)]
    for fz in loads:
        session.set_point(Fz=fz)
        assert session.curves().evaluations == 2
    for fz in reversed(loads):
        session.set_point(Fz=fz)
        again = session.curves()
        assert again.evaluations == 1
        # ... and they are the right samples: those of the file as loaded at that load.
        fresh = compute_curves(session.baseline, session.baseline, session.point,
                               session.settings)
        np.testing.assert_array_equal(again.plots["Fy_alpha"].series_named("as loaded").y,
                                      fresh.plots["Fy_alpha"].current.y)
    for i in range(BASELINE_CACHE + 1):  # the oldest falls out
        session.set_point(Fz=5000.0 + i)
        session.curves()
    session.set_point(Fz=loads[0])
    assert session.curves().evaluations == 2
    session.load(MANUAL_TYRE.read_bytes(), "again.tir")  # a new baseline tyre
    session.edit("LMUY", 0.9)
    session.set_point(Fz=loads[0])
    assert session.curves().evaluations == 2


class CountingTyre:
    """A tyre that records the broadcast shape of the inputs of each evaluate call."""

    def __init__(self, tyre):
        self._tyre, self.params, self.calls = tyre, tyre.params, []
        self.spec = tyre.spec  # what the model takes (compute asks its registry spec)
        self.use_mode = tyre.use_mode

    def evaluate(self, *args, **kwargs):
        self.calls.append(np.broadcast_shapes(*map(np.shape, args[:5])))
        return self._tyre.evaluate(*args, **kwargs)


def test_one_vectorised_call_per_tyre():
    tyre = CountingTyre(load_tyre(MANUAL_TYRE))
    calls = tyre.calls
    settings = Settings(load_family=True, camber_family=True)
    point = OperatingPoint(Fz=3000.0, alpha=math.radians(3.0), kappa=0.05, Vx=20.0)
    curves = compute_curves(tyre, tyre, point, settings)
    assert len(calls) == 1 and curves.evaluations == 1
    # Every curve, family and marker in that one call: the operating point itself (1);
    # each sweep has the point's own x inserted (+1); the friction circles are 7
    # constant-α rows (κ sweeps) and 7 constant-κ rows (α sweeps); κ ≠ 0 adds the κ = 0
    # teaching sweep (α), α ≠ 0 the α = 0 one (κ, the Fx0 teaching plot); 3 loads × (α,
    # κ, γ sweeps) and 5 cambers × (α, κ sweeps).
    na, nk, ng = N_ALPHA + 1, N_KAPPA + 1, N_GAMMA + 1
    main = 1 + na + nk + ng + (N_SPEED + 1) + (N_LOAD + 1) + 2 * 7 * N_ELLIPSE + na + nk
    families = 3 * (na + nk + ng) + 5 * (na + nk)
    assert calls[0] == (main + families,)


def test_only_the_plots_asked_for_are_evaluated():
    """The GUI asks for the plots on screen: only their sweeps enter the one call."""
    tyre = CountingTyre(load_tyre(MANUAL_TYRE))
    calls = tyre.calls
    point = OperatingPoint(Fz=3000.0, alpha=math.radians(3.0), kappa=0.05, Vx=20.0)
    na, nk = N_ALPHA + 1, N_KAPPA + 1
    curves = compute_curves(tyre, tyre, point, Settings(), plots=("Fy_alpha", "Fx_kappa"))
    assert set(curves.plots) == {"Fy_alpha", "Fx_kappa"}
    assert calls[-1] == (1 + na + nk,)
    # Families only of the plots that draw them: Gxα–α and Gyκ–κ (Combined) draw none.
    families = Settings(load_family=True, camber_family=True)
    compute_curves(tyre, tyre, point, families, plots=("Gxa_alpha", "Gyk_kappa"))
    assert calls[-1] == (1 + na + nk,)
    # Fy–α with its families is a grid: one row per distinct (Fz, γ) — the point's, 3
    # loads, 5 cambers of which γ = 0 is the point's row again — over the point and the
    # α sweep.
    compute_curves(tyre, tyre, point, families, plots=("Fy_alpha",))
    assert calls[-1] == (1 + 3 + 4, 1 + na)
    # The teaching plot at κ = 0 is the α sweep itself; no plots: the point alone.
    at_zero = OperatingPoint(Fz=3000.0, alpha=math.radians(3.0), kappa=0.0)
    assert set(compute_curves(tyre, tyre, at_zero, Settings(), plots=("teach_t",)).plots) \
        == {"teach_t"}
    assert calls[-1] == (1 + na,)
    nothing = compute_curves(tyre, tyre, point, Settings(), plots=())
    assert nothing.plots == {} and calls[-1] == (1,)
    assert nothing.point["Fy"] == pytest.approx(
        float(tyre._tyre.evaluate(3000.0, 0.05, math.radians(3.0), 0.0, 20.0).Fy), rel=1e-12)
    with pytest.raises(KeyError, match="Fz_t"):
        compute_curves(tyre, tyre, point, Settings(), plots=("Fz_t",))


def test_batch_passes_an_input_that_is_constant_over_all_blocks_as_one_number():
    batch = Batch()
    batch.add("a", Fz=4000.0, kappa=0.0, alpha=np.linspace(-0.1, 0.1, 5), gamma=0.0, Vx=10.0)
    batch.add("b", Fz=4000.0, kappa=np.array([0.1, 0.2]), alpha=0.0, gamma=0.0, Vx=10.0)
    x = batch.layout().inputs
    assert x["Fz"].shape == () and float(x["Fz"]) == 4000.0
    assert x["gamma"].shape == () and x["Vx"].shape == ()
    np.testing.assert_array_equal(x["kappa"], [0, 0, 0, 0, 0, 0.1, 0.2])
    np.testing.assert_array_equal(x["alpha"], [*np.linspace(-0.1, 0.1, 5), 0, 0])
    batch.add("c", Fz=np.array([1000.0, 2000.0]), kappa=0.0, alpha=0.0, gamma=0.0, Vx=10.0)
    np.testing.assert_array_equal(batch.layout().inputs["Fz"], [4000.0] * 7 + [1000.0, 2000.0])
    only = Batch()
    only.add("point", Fz=3000.0, kappa=0.0, alpha=0.0, gamma=0.0, Vx=10.0)
    assert only.layout().columns == 1  # the result keeps the batch's length
    assert max(np.ndim(v) for v in only.layout().inputs.values()) == 1


def _grid_and_flat(tyre, batch, quantities=("Fx", "Fy", "Mz", "Re", "Gyk")):
    grid = batch.evaluate(tyre, None, True, quantities, point=("point", 0),
                          point_names=("Fx", "Fy", "Dy"))
    flat_batch = Batch()
    for name, block in batch._blocks.items():  # the same blocks, not declared alike
        flat_batch.add(name, **block.values)
    assert not flat_batch.layout().grid
    flat = flat_batch.evaluate(tyre, None, True, quantities, point=("point", 0),
                               point_names=("Fx", "Fy", "Dy"))
    return grid, flat


def test_family_blocks_on_a_grid_give_what_the_flat_batch_gives(manual_tyre):
    """Rows of (Fz, γ) over shared κ, α columns: the same numbers as end to end."""
    alpha, kappa = np.linspace(-0.3, 0.3, 41), np.linspace(-0.5, 0.5, 31)
    batch = Batch()
    batch.add("point", Fz=3500.0, kappa=0.02, alpha=0.05, gamma=0.01, Vx=15.0)
    batch.add("alpha", Fz=3500.0, kappa=0.02, alpha=alpha, gamma=0.01, Vx=15.0)
    batch.add("kappa", Fz=3500.0, kappa=kappa, alpha=0.05, gamma=0.01, Vx=15.0)
    for j, fz in enumerate((2000.0, 3500.0, 6000.0)):  # 3500: the point's row again
        batch.add(f"alpha.load{j}", like="alpha", Fz=fz, kappa=0.02, alpha=alpha, gamma=0.01,
                  Vx=15.0)
        batch.add(f"kappa.load{j}", like="kappa", Fz=fz, kappa=kappa, alpha=0.05, gamma=0.01,
                  Vx=15.0)
    batch.add("alpha.camber0", like="alpha", Fz=3500.0, kappa=0.02, alpha=alpha, gamma=0.1,
              Vx=15.0)
    lay = batch.layout()
    assert lay.grid and lay.inputs["Fz"].shape == (4, 1) and lay.columns == 1 + 41 + 31
    assert lay.inputs["Vx"].shape == ()  # one speed everywhere: one number
    (g_out, g_pt, g_flags), (f_out, f_pt, f_flags) = _grid_and_flat(manual_tyre, batch)
    assert g_out.keys() == f_out.keys()
    for name in f_out:
        for q in f_out[name]:
            np.testing.assert_allclose(g_out[name][q], f_out[name][q], rtol=1e-12, atol=1e-9,
                                       err_msg=f"{name} {q}")
    assert g_pt == pytest.approx(f_pt, rel=1e-12) and g_flags == f_flags
    # The families really are other loads: Fz = 6000 N has the larger peak.
    assert np.abs(g_out["alpha.load2"]["Fy"]).max() > np.abs(g_out["alpha"]["Fy"]).max()


def test_batch_falls_back_to_end_to_end_blocks(manual_tyre):
    alpha = np.linspace(-0.3, 0.3, 41)
    sweeping_load = Batch()  # a block sweeping Fz cannot be a row
    sweeping_load.add("point", Fz=3500.0, kappa=0.0, alpha=0.05, gamma=0.0, Vx=15.0)
    sweeping_load.add("load", Fz=np.linspace(500.0, 8000.0, 20), kappa=0.0, alpha=0.05,
                      gamma=0.0, Vx=15.0)
    assert not sweeping_load.layout().grid
    sparse = Batch()  # rows that would need few of many columns: more waste than points
    sparse.add("point", Fz=3500.0, kappa=0.0, alpha=0.05, gamma=0.0, Vx=15.0)
    sparse.add("alpha", Fz=3500.0, kappa=0.0, alpha=alpha, gamma=0.0, Vx=15.0)
    sparse.add("speed", Fz=3500.0, kappa=0.0, alpha=0.05, gamma=0.0,
               Vx=np.linspace(0.0, 40.0, 200))
    sparse.add("alpha.load0", like="alpha", Fz=2000.0, kappa=0.0, alpha=alpha, gamma=0.0,
               Vx=15.0)
    assert not sparse.layout().grid
    (g_out, *_), (f_out, *_) = _grid_and_flat(manual_tyre, sparse)
    np.testing.assert_array_equal(g_out["alpha.load0"]["Fy"], f_out["alpha.load0"]["Fy"])
    with pytest.raises(ValueError, match="not in the batch"):
        sparse.add("kappa.load0", like="kappa", Fz=2000.0, kappa=0.1, alpha=0.0, gamma=0.0,
                   Vx=15.0)


def test_a_subset_of_plots_equals_the_same_plots_of_the_full_set(session):
    session.set_point(Fz=4100.0, alpha=math.radians(-2.5), kappa=0.03, gamma=math.radians(1.0))
    session.set_settings(load_family=True, camber_family=True)
    session.edit("LMUY", 0.9)
    full = session.curves()
    for keys in (("Fy_alpha", "Fx_kappa"), ("Mz_alpha", "Mx_alpha", "My_Vx"),
                 ("Fy_Fx", "Gxa_alpha", "Gyk_kappa"), ("Fy_gamma", "Re_Fz"),
                 ("teach_Fy", "teach_t"), ("Fy_Fx", "Fy_Fx_alpha"),
                 ("teach_Fx", "teach_Mz")):
        part = session.curves(plots=keys)
        assert set(part.plots) == set(keys)
        for key in keys:
            a, b = part.plots[key], full.plots[key]
            assert a.layout == b.layout
            np.testing.assert_allclose(a.x, b.x, rtol=1e-12)
            for sa, sb in zip(a.series, b.series, strict=True):
                np.testing.assert_allclose(sa.y, sb.y, rtol=1e-9, atol=1e-9)


def test_every_marker_is_the_operating_point_on_its_curve(session, manual_tyre):
    session.set_point(Fz=5200.0, alpha=math.radians(4.3), kappa=-0.04, gamma=math.radians(1.5))
    curves = session.curves()
    p = session.point
    direct = manual_tyre.evaluate(p.Fz, p.kappa, p.alpha, p.gamma, p.Vx)
    x_now = {"Fy_alpha": 4.3, "Mz_alpha": 4.3, "Mx_alpha": 4.3, "Fx_kappa": -0.04,
             "Fy_gamma": 1.5, "My_Vx": p.Vx, "Re_Fz": 5200.0}
    value = {"Fy_alpha": direct.Fy, "Mz_alpha": direct.Mz, "Mx_alpha": direct.Mx,
             "Fx_kappa": direct.Fx, "Fy_gamma": direct.Fy, "My_Vx": direct.My,
             "Re_Fz": direct["Re"] * 1000.0}
    for key, x in x_now.items():
        plot = curves.plots[key]
        marker = plot.series_named("operating point").y
        (index,) = np.flatnonzero(np.isfinite(marker))
        assert plot.x[index] == pytest.approx(x, abs=1e-12)
        assert marker[index] == pytest.approx(float(value[key]), rel=1e-12, abs=1e-12)
        assert np.all(np.diff(plot.x) >= 0)  # uPlot needs a sorted x


def test_families_are_the_curves_at_their_own_load_and_camber(session, manual_tyre):
    session.set_settings(load_family=True, camber_family=True)
    session.set_point(alpha=math.radians(2.0))
    curves = session.curves()
    plot = curves.plots["Fy_alpha"]
    alpha = np.radians(plot.x)
    for f in LOAD_FAMILY:
        family = plot.series_named(f"Fz = {f * FNOMIN:.0f} N").y
        expected = manual_tyre.evaluate(f * FNOMIN, 0.0, alpha, 0.0).Fy
        np.testing.assert_allclose(family, expected, rtol=1e-12, atol=1e-9)
    for g in CAMBER_FAMILY_DEG:
        family = plot.series_named(f"γ = {g:+.0f}°").y
        expected = manual_tyre.evaluate(FNOMIN, 0.0, alpha, math.radians(g)).Fy
        np.testing.assert_allclose(family, expected, rtol=1e-12, atol=1e-9)
    session.set_settings(load_family=False, camber_family=False)
    roles = {s.role for s in session.curves().plots["Fy_alpha"].series}
    assert "family" not in roles


def test_use_mode_masks_outputs_as_table_18(session):
    session.set_point(alpha=math.radians(3.0), kappa=0.05)
    session.set_settings(use_mode=2)  # Fy, Mx, Mz only
    curves = session.curves()
    assert np.all(curves.plots["Fx_kappa"].series_named("Fx").y == 0.0)
    assert np.any(curves.plots["Fy_alpha"].series_named("Fy").y != 0.0)
    session.set_settings(use_mode=1)  # Fx, My only
    curves = session.curves()
    assert np.all(curves.plots["Fy_alpha"].series_named("Fy").y == 0.0)
    with pytest.raises(ValueError):
        session.set_settings(use_mode=14)  # transient: not a steady-state curve


def test_clipping_is_reported_and_can_be_switched_off(session):
    session.set_point(Fz=12000.0)  # FZMAX = 9000 N in the file
    assert session.curves().clipped["Fz_high"]
    session.set_settings(limits=False)
    assert not session.curves().clipped["Fz_high"]


def test_teaching_slope_is_bcd_at_the_shifted_origin(session):
    curves = session.curves()
    p = curves.point
    # (37), to the signed 1e-6 guard on C·D
    assert p["Ky"] == pytest.approx(p["By"] * p["Cy"] * p["Dy"], rel=1e-9)
    plot = curves.plots["teach_Fy"]
    # Central difference of the plotted Fy0 at the shifted origin α = −S_Hy (30), (36).
    x0 = -math.degrees(p["SHy"])
    h = 1e-3
    fy = np.interp([x0 - h, x0 + h], plot.x, plot.series_named("Fy0 (κ = 0)").y)
    slope_per_deg = p["Ky"] * math.pi / 180.0
    # The grid is 0.17° wide, so compare with the secant through the two grid points.
    i = int(np.searchsorted(plot.x, x0))
    secant = (plot.series_named("Fy0 (κ = 0)").y[i] - plot.series_named("Fy0 (κ = 0)").y[i - 1]) / (
        plot.x[i] - plot.x[i - 1])
    assert secant == pytest.approx(slope_per_deg, rel=2e-3)
    assert (fy[1] - fy[0]) / (2 * h) == pytest.approx(slope_per_deg, rel=2e-3)
    # Peak and asymptote guides: S_V ± D and S_V ± D·sin(Cπ/2) (12).
    right = plot.x > x0 + 1.0
    peak = plot.series_named("peak D").y[right]
    np.testing.assert_allclose(peak, p["SVy"] + p["Dy"], rtol=1e-12)
    asym = plot.series_named("asymptote D·sin(Cπ/2)").y[right]
    np.testing.assert_allclose(asym, p["SVy"] + p["Dy"] * math.sin(p["Cy"] * math.pi / 2))


def test_friction_circle_blocks_are_separate_and_inside_the_x_range(session):
    session.set_point(alpha=math.radians(5.0))
    plot = session.curves().plots["Fy_Fx"]
    assert plot.parametric
    finite_x = plot.x[1:-1]
    assert plot.x[0] < finite_x.min() and plot.x[-1] > finite_x.max()
    blocks = []
    for s in plot.series:
        idx = np.flatnonzero(np.isfinite(s.y))
        assert idx.size and np.all(np.diff(idx) == 1)  # one contiguous block each
        blocks.append((idx[0], idx[-1]))
    blocks.sort()
    assert all(a[1] < b[0] for a, b in itertools.pairwise(blocks))  # no overlap
    # The current-α curve at κ = 0 passes through the point's own Fy.
    marker = plot.series_named("operating point").y
    assert np.nanmax(marker) == pytest.approx(session.curves().point["Fy"], rel=1e-12)


# -- export and upload -------------------------------------------------------------------
def test_exported_file_reloads_to_the_edit(session):
    original = MANUAL_TYRE.read_bytes()
    assert session.export() == original  # unedited: byte for byte
    session.edit("LMUY", 0.8)
    session.edit("pky1", -16.5)  # keys in any case
    data = session.export()
    reloaded = load_tyre(data, name="edited.tir")
    assert reloaded.params["LMUY"] == 0.8
    assert reloaded.params["PKY1"] == -16.5
    changed = {k for k in reloaded.params if reloaded.params[k] != session.baseline.params[k]}
    assert changed == {"LMUY", "PKY1"}
    assert [(k, old, new) for k, old, new in session.edits()] == [
        ("LMUY", 1.0, 0.8), ("PKY1", -14.946, -16.5)]
    assert session.export_name() == "swift_205_60R15_manual_edited.tir"
    session.reset()
    assert session.export() == original


def test_editing_back_to_the_loaded_value_is_no_edit(session):
    session.edit("LMUY", 0.5)
    session.edit("LMUY", 1.0)
    assert session.edits() == []
    assert session.tyre is session.baseline


def test_unknown_parameter_is_refused_and_nothing_changes(session):
    tyre = session.tyre
    with pytest.raises(TyreFileError, match="NOT_A_KEY"):
        session.edit("NOT_A_KEY", 1.0)
    with pytest.raises(TyreFileError, match="LMUY"):
        session.edit("LMUY", float("nan"))
    assert session.tyre is tyre


def test_bad_upload_keeps_tyre_edits_and_point(session):
    session.edit("LMUX", 0.9)
    session.set_point(alpha=math.radians(3.0))
    tyre, point = session.tyre, session.point
    broken = MANUAL_TYRE.read_bytes().replace(b"[LATERAL_COEFFICIENTS]",
                                               b"[LATERAL_COEFFICIENTS")
    with pytest.raises(TyreFileError) as err:
        session.load(broken, "broken.tir")
    assert str(err.value).startswith("broken.tir:")  # FILE:LINE: message
    assert str(err.value).split(":")[1].isdigit()
    with pytest.raises(TyreFileError, match="limited to 5 MiB"):
        session.load(b"$" * (MAX_UPLOAD_BYTES + 1), "huge.tir")
    assert session.tyre is tyre and session.point == point
    assert session.edits() == [("LMUX", 1.0, 0.9)]


def test_upload_of_an_mf6x_file_evaluates_it_as_its_model(session, shared_tir_dir):
    data = (shared_tir_dir / "dannyhsu_mf61_template_ws_after_sections.tir").read_bytes()
    session.load(data, "mf61.tir")
    assert session.model == "MF-Tyre 6.1"
    assert session.model_labels() == ["MF-Tyre 6.1", "MF-Tyre 6.2", "MF-Tyre 5.2"]
    assert np.isfinite(session.curves(plots=["Fy_alpha"]).plots["Fy_alpha"].current.y).all()


def test_upload_replaces_tyre_and_clears_edits(session):
    session.edit("LMUY", 0.7)
    warnings = session.load(MANUAL_TYRE.read_bytes(), "again.tir")
    assert isinstance(warnings, list)
    assert session.edits() == [] and session.tyre.document.name == "again.tir"
    assert session.point.Fz == FNOMIN


# -- tabs, model, subscribers ------------------------------------------------------------
def test_two_sessions_are_independent(manual_tyre):
    a, b = Session(manual_tyre), Session(manual_tyre)
    a.edit("LMUY", 0.5)
    a.set_point(Fz=2000.0)
    assert b.tyre.params["LMUY"] == 1.0 and b.point.Fz == FNOMIN
    assert b.curves().point["Dy"] == pytest.approx(PDY1 * FNOMIN, rel=1e-12)
    assert a.curves().point["Dy"] != b.curves().point["Dy"]


def test_swift_file_evaluated_as_mf52_gives_the_same_curves(session):
    before = session.curves().plots["Fy_alpha"].series_named("Fy").y
    assert session.model_choices()[0] == ModelKind.SWIFT10
    session.edit("LMUY", 0.9)
    session.set_model(ModelKind.MF52)
    assert session.model == ModelKind.MF52 and session.edits() == [("LMUY", 1.0, 0.9)]
    after = session.curves().plots["Fy_alpha"].series_named("as loaded").y
    np.testing.assert_array_equal(after, before)  # SWIFT's steady state is MF-Tyre 5.2


def test_subscribers_hear_tyre_and_road_changes_only(session):
    heard = []
    unsubscribe = session.subscribe(lambda s: heard.append((s.tyre, s.road)))
    session.set_point(alpha=0.1)
    session.set_settings(load_family=True)
    assert heard == []
    session.edit("LMUY", 0.9)
    session.set_road("a road")
    assert len(heard) == 2 and heard[1][1] == "a road"
    session.subscribe(lambda s: 1 / 0)  # a failing subscriber does not break the edit
    session.reset()
    assert len(heard) == 3
    unsubscribe()
    session.edit("LMUY", 0.8)
    assert len(heard) == 3


# -- coalescing --------------------------------------------------------------------------
def test_latest_only_runs_the_newest_job_and_drops_the_backlog():
    runner = LatestOnly()
    started, release = threading.Event(), threading.Event()
    ran: list[int] = []

    def job(i: int):
        def run():
            if i == 0:
                started.set()
                release.wait(5)
            ran.append(i)
        return run

    first = threading.Thread(target=runner.submit, args=(job(0),))
    first.start()
    assert started.wait(5)
    threads = [threading.Thread(target=runner.submit, args=(job(i),)) for i in range(1, 21)]
    for t in threads:  # submitted one after another while job 0 runs
        t.start()
        t.join()
    release.set()
    first.join(5)
    assert ran == [0, 20]
    assert runner.runs == 2 and runner.dropped == 19


def test_a_redraw_during_a_drag_computes_only_the_newest_state(session):
    seen: list[float] = []
    gate = threading.Event()
    started = threading.Event()

    def render():
        state = session.snapshot()
        if not seen:
            started.set()
            gate.wait(5)  # the first redraw is slow; the slider keeps moving
            state = session.snapshot() if seen else state
        seen.append(state.point.Fz)

    worker = threading.Thread(target=session.redraw.submit, args=(render,))
    worker.start()
    assert started.wait(5)  # the first redraw is running
    for fz in range(3000, 3500, 10):  # 50 slider events while the first redraw runs
        session.set_point(Fz=float(fz))
        session.redraw.submit(render)
    gate.set()
    worker.join(5)
    assert len(seen) == 2 and seen[-1] == 3490.0


def test_nice_range_holds_data_with_hysteresis():
    lo, hi = nice_range(-3960.0, 3960.0)
    assert lo < -3960.0 and hi > 3960.0 and lo == -hi
    assert nice_range(-3500.0, 3500.0, current=(lo, hi)) == (lo, hi)  # still fits: kept
    assert nice_range(-1000.0, 1000.0, current=(lo, hi)) != (lo, hi)  # too small: new
    assert nice_range(0.3, 10.0)[0] == 0.0  # a positive quantity keeps zero as its floor
    assert nice_range(5.0, 5.0)[0] < 5.0 < nice_range(5.0, 5.0)[1]


def test_presets_load(session):
    for path in sorted((PRESETS / "tyres").glob("*.tir")):
        session.load_path(path)
        assert np.isfinite(session.curves().plots["Fy_alpha"].current.y).all()


# -- the GUI's callback guard (no browser: a stand-in client) --------------------------
class _Client:
    def __init__(self) -> None:
        self.notes: list[tuple[str, str, str]] = []

    def add_notification(self, title, body, *, color=None, auto_close_seconds=None):
        self.notes.append((title, body, color))


class _Event:
    def __init__(self, client) -> None:
        self.client = client


def test_a_failing_callback_notifies_and_logs_no_traceback(caplog):
    from explorer.view import TabView

    view = TabView.__new__(TabView)  # only what guard and notify use
    view.client = _Client()
    view._event_time = 0.0

    def bad_file(_event):
        raise TyreFileError("not a number", file="x.tir", line=3, key="PDY1")

    def bug(_event):
        raise ZeroDivisionError("division by zero")

    ran = []
    view.guard(bad_file)(_Event(view.client))
    view.guard(bug)(_Event(view.client))
    view.guard(lambda e: ran.append(e))(_Event(None))  # set from Python: ignored
    titles = [(t, b) for t, b, _ in view.client.notes]
    assert titles[0] == ("Not applied", "x.tir:3: PDY1: not a number")
    assert titles[1] == ("Something went wrong", "ZeroDivisionError: division by zero")
    assert ran == []
    assert all(record.exc_info is None for record in caplog.records)


def test_motorcycle_tyre_gets_its_camber_range_and_family(session):
    session.load_path(PRESETS / "tyres" / "mfmc_120_70R17_front.tir")  # CAMMIN/MAX = ±60°
    assert session.model == ModelKind.MC11
    r = session.ranges()["gamma"]
    assert (r.lo, r.hi) == (-60.0, 60.0)
    session.set_settings(camber_family=True)
    labels = [s.label for s in session.curves().plots["Fy_alpha"].series if s.role == "family"]
    assert labels == ["γ = -40°", "γ = -20°", "γ = +0°", "γ = +20°", "γ = +40°"]
    assert session.ranges()["Fz"].lo == 100  # FZMIN of the file


@settings(max_examples=25, deadline=None)
@given(
    alpha=st.floats(-30.0, 30.0), kappa=st.floats(-1.5, 1.5), gamma=st.floats(-22.5, 22.5),
    Fz=st.floats(0.0, 13500.0), Vx=st.floats(0.0, 75.0), limits=st.booleans(),
    families=st.booleans(), use_mode=st.sampled_from([None, 0, 1, 2, 3, 4, -4]),
)
def test_any_point_in_the_beyond_ranges_gives_consistent_plots(
        alpha, kappa, gamma, Fz, Vx, limits, families, use_mode):
    session = Session(_MANUAL)
    session.set_settings(beyond=True, limits=limits, load_family=families,
                         camber_family=families, use_mode=use_mode)
    session.set_point(alpha=math.radians(alpha), kappa=kappa, gamma=math.radians(gamma),
                      Fz=Fz, Vx=Vx)
    curves = session.curves()
    for plot in curves.plots.values():
        assert all(len(s.y) == len(plot.x) for s in plot.series)
        lo, hi = nice_range(*plot.y_extent())
        assert math.isfinite(lo) and math.isfinite(hi) and lo < hi
    for key in ("Fx", "Fy", "Mz", "Mx", "My"):
        assert math.isfinite(curves.point[key])
    if Fz == 0.0:  # lift-off: no force (docs/readings.md, Validity ranges)
        assert curves.point["Fy"] == 0.0 and curves.point["Fx"] == 0.0


def test_y_extent_skips_nan_guides_and_series_without_a_finite_bound():
    from explorer.compute import Plot, Series

    x = np.arange(5.0)

    def extent(*series):
        return Plot("k", "t", "x", "y", x, tuple(series)).y_extent()

    nan = np.full(5, np.nan)
    assert extent(Series("a", "current", np.array([1.0, np.nan, 3.0, -2.0, 5.0])),
                  Series("m", "marker", nan)) == (-2.0, 5.0)
    # guides (the teaching construction) never widen the range
    assert extent(Series("a", "current", np.ones(5) * 2.0),
                  Series("g", "guide", np.ones(5) * 1e6)) == (2.0, 2.0)
    # a series running to −∞ gives no lower bound; the others still do
    assert extent(Series("a", "current", np.full(5, -np.inf)),
                  Series("b", "baseline", np.array([2.0, 3.0, 4.0, 5.0, 6.0]))) == (2.0, 6.0)
    assert extent(Series("m", "marker", nan)) == (0.0, 0.0)
    # series of unequal lengths are reduced one by one
    assert extent(Series("a", "current", np.array([1.0, 9.0])),
                  Series("b", "baseline", np.array([-3.0, np.nan, 4.0]))) == (-3.0, 9.0)


def test_a_flat_zero_curve_gets_a_readable_axis():
    """USE_MODE 0 masks every force: the y axis is ±1-ish, not ±0.002 with repeats."""
    lo, hi = nice_range(0.0, 0.0)
    assert lo <= -1.0 and hi >= 1.0 and hi - lo <= 4.0
    lo, hi = nice_range(-12.54, -12.54)  # a flat non-zero curve: ±10 % around it
    assert lo < -12.54 < hi and hi - lo < 5.0


def test_family_colours_do_not_depend_on_the_other_family(session):
    from explorer.plots import FAMILY, series_config

    def colours(**families):
        session.set_settings(**families)
        plot = session.curves(plots=("Fy_alpha",)).plots["Fy_alpha"]
        return {s["label"]: s["stroke"] for s in series_config(plot)[1:]}

    camber_only = colours(load_family=False, camber_family=True)
    both = colours(load_family=True, camber_family=True)
    load_only = colours(load_family=True, camber_family=False)
    for label, colour in camber_only.items():
        if label.startswith("γ"):
            assert both[label] == colour, label
    for label, colour in load_only.items():
        if label.startswith("Fz ="):
            assert both[label] == colour, label
    family = [c for label, c in both.items() if label.startswith(("Fz =", "γ ="))]
    assert len(family) == len(set(family)) == 8 and set(family) <= set(FAMILY)


def test_an_absurd_edit_draws_gaps_without_numpy_warnings(manual_tyre):
    import warnings

    # An edit to it is refused, in the GUI and the API (models.param_checks.check_edit);
    # a tyre made so on purpose (check=False) is still drawn, with gaps.
    with pytest.raises(TyreFileError, match="overflow"):
        manual_tyre.with_params(PKY1=1e308)
    session = Session(manual_tyre.with_params(check=False, PKY1=1e308))
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a RuntimeWarning would fail here
        curves = session.curves(plots=("Fy_alpha", "Fx_kappa"))
    assert not np.isfinite(curves.plots["Fy_alpha"].current.y).all()


class _Clock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def test_undo_and_redo_walk_the_edit_history(session):
    clock = _Clock()
    session.clock = clock
    assert not session.undo() and not session.redo()  # nothing yet: no change
    session.edit("LMUY", 0.9)
    clock.now += 5.0
    session.edit("LKY", 1.2)
    clock.now += 5.0
    session.reset(["LMUY"])
    assert session.edits() == [("LKY", 1.0, 1.2)]
    assert session.can_undo == 3
    assert session.undo() and session.edits() == [("LKY", 1.0, 1.2), ("LMUY", 1.0, 0.9)]
    assert session.undo() and session.edits() == [("LMUY", 1.0, 0.9)]
    assert session.tyre.params["LKY"] == 1.0  # the tyre follows, not only the list
    assert session.undo() and session.edits() == [] and session.tyre is session.baseline
    assert not session.undo()
    assert session.redo() and session.redo() and session.can_redo == 1
    assert session.edits() == [("LKY", 1.0, 1.2), ("LMUY", 1.0, 0.9)]
    # A new change drops what could be redone.
    clock.now += 5.0
    session.edit("LCX", 1.1)
    assert session.can_redo == 0 and not session.redo()
    assert session.export() == session.tyre.to_tir()


def test_one_slider_drag_is_one_undo_step(session):
    clock = _Clock()
    session.clock = clock
    for value in (0.95, 0.9, 0.85, 0.8):  # events of one drag, 0.1 s apart
        clock.now += 0.1
        session.edit("LMUY", value)
    assert session.can_undo == 1
    session.undo()
    assert session.edits() == []
    # The same key again after a pause is a new step.
    session.redo()
    clock.now += 2.0
    session.edit("LMUY", 0.7)
    assert session.can_undo == 2
    session.undo()
    assert session.edits() == [("LMUY", 1.0, 0.8)]


def test_edits_inside_one_step_undo_and_redo_at_once(session):
    clock = _Clock()
    session.clock = clock
    session.edit("LMUY", 0.9)
    clock.now += 5.0
    with session.one_step():
        for value in (1.1, 1.2, 1.3):  # different keys, far apart in time: still one
            session.edit_many({"LKY": value, "LCY": value})
            clock.now += 5.0
        assert session.in_step and not session.undo()  # refused while the step is open
    assert not session.in_step and session.can_undo == 2
    assert session.undo() and session.edits() == [("LMUY", 1.0, 0.9)]
    assert session.redo() and session.edits() == [
        ("LCY", 1.0, 1.3), ("LKY", 1.0, 1.3), ("LMUY", 1.0, 0.9)]
    with session.one_step():  # no change: no step
        pass
    assert session.can_undo == 2 and session.can_redo == 0


def test_a_whole_fit_is_one_undo_step_and_a_cancelled_one_too():
    from explorer.panels.fit import fit_as_one_step
    from models.measured.synthetic import synthetic_measurement

    car = load_tyre(PRESETS / "tyres" / "mf52_205_60R15_car.tir")
    data = synthetic_measurement(car.with_params(LMUY=0.9, LKY=1.1), noise=0.0, drift=0.0)
    session = Session(car)
    session.clock = _Clock()
    session.edit("LCX", 1.05)  # an edit the fit does not touch
    updates = []
    result = fit_as_one_step(session, data, mode="pure-fy", keys=["LMUY", "LKY"],
                             progress=lambda p: updates.append(session.can_undo),
                             progress_interval=0.0)
    assert result.report.status == "converged" and len(updates) > 3
    assert set(updates) == {1}  # no step recorded while the fit ran
    fitted = session.edits()
    assert session.value("LMUY") == pytest.approx(0.9, abs=1e-6)
    assert session.can_undo == 2
    assert session.undo() and session.edits() == [("LCX", 1.0, 1.05)]  # the pre-fit edits
    assert session.redo() and session.edits() == fitted  # the fitted values again

    # Cancelled after a few updates: the values reached at cancel stay, as one step.
    session.undo()
    stop = threading.Event()
    reached = []

    def progress(p):
        reached.append(dict(p.values))
        if len(reached) >= 10:  # a few iterations in: the values have moved
            stop.set()

    result = fit_as_one_step(session, data, mode="pure-fy", keys=["LMUY", "LKY"],
                             progress=progress, cancel=stop, progress_interval=0.0)
    assert result.report.status == "cancelled"
    assert session.value("LMUY") == pytest.approx(result.edits["LMUY"], abs=0)
    assert session.value("LMUY") != 1.0 and session.value("LCX") == 1.05
    assert session.can_undo == 2 and session.can_redo == 0
    assert session.undo() and session.edits() == [("LCX", 1.0, 1.05)]


def test_a_refused_value_changes_nothing_and_records_no_step(session):
    session.edit("LMUY", 0.9)
    with pytest.raises(TyreFileError, match="LFZO"):
        session.edit("LFZO", 0.0)  # (15): F'z0 = Fz0·λFz0 must stay positive
    assert session.edits() == [("LMUY", 1.0, 0.9)] and session.can_undo == 1


def test_loading_a_tyre_starts_a_new_history(session):
    session.edit("LMUY", 0.9)
    session.load_path(MANUAL_TYRE)
    assert session.can_undo == 0 and not session.undo() and session.edits() == []


def test_the_history_survives_a_model_switch(session):
    session.edit("LMUY", 0.9)
    session.set_model(ModelKind.MF52)
    assert session.undo() and session.edits() == []
    assert session.model == ModelKind.MF52


def test_a_comparison_tyre_is_drawn_on_every_plot(session):
    other_path = PRESETS / "tyres" / "mfmc_120_70R17_front.tir"
    label = session.load_comparison(other_path.read_bytes(), other_path.name)
    assert label == "B: mfmc_120_70R17_front.tir"
    session.set_point(alpha=math.radians(3.0), gamma=math.radians(2.0), Fz=3500.0)
    curves = session.curves()
    other = load_tyre(other_path)
    p = session.point
    for key, plot in curves.plots.items():
        comp = [s for s in plot.series if s.role == "comparison"]
        assert [s.label for s in comp] == [label], key
        assert len(comp[0].y) == len(plot.x) and np.isfinite(comp[0].y).sum() > 20, key
    # B's curve is B's model at the same sweep (evaluated here on its own).
    plot = curves.plots["Fy_alpha"]
    expected = other.evaluate(Fz=p.Fz, kappa=p.kappa, alpha=np.radians(plot.x), gamma=p.gamma,
                              Vx=p.Vx)["Fy"]
    np.testing.assert_allclose(plot.series_named(label).y, expected, rtol=1e-12)
    # The friction circle: B's block lies inside the x range like every other block.
    fyfx = curves.plots["Fy_Fx"]
    finite = fyfx.x[1:-1][np.isfinite(fyfx.x[1:-1])]
    assert fyfx.x[0] < finite.min() and fyfx.x[-1] > finite.max()
    b = fyfx.series_named(label)
    assert np.isfinite(b.y).sum() == 61 and np.isfinite(fyfx.x[np.isfinite(b.y)]).all()
    # Outputs at the point for the difference readout.
    at = other.evaluate(Fz=p.Fz, kappa=p.kappa, alpha=p.alpha, gamma=p.gamma, Vx=p.Vx)
    assert curves.comparison_point["Fy"] == pytest.approx(float(at["Fy"]), rel=1e-12)
    # An edit of A re-evaluates A only: B's samples come from the cache.
    session.curves(plots=("Fy_alpha",))
    session.edit("LMUY", 0.9)
    assert session.curves(plots=("Fy_alpha",)).evaluations == 1
    session.clear_comparison()
    assert not any(s.role == "comparison" for s in session.curves().plots["Fy_alpha"].series)


def test_a_frozen_snapshot_keeps_the_edits_it_was_taken_with(session):
    session.edit("LMUY", 0.8)
    label = session.freeze_comparison()
    assert label == "B: swift_205_60R15_manual.tir + 1 edit (snapshot)"
    frozen = session.curves(plots=("Fy_alpha",)).plots["Fy_alpha"].current.y.copy()
    session.edit("LMUY", 1.1)
    plot = session.curves(plots=("Fy_alpha",)).plots["Fy_alpha"]
    np.testing.assert_array_equal(plot.series_named(label).y, frozen)
    assert not np.array_equal(plot.current.y, frozen)


def test_the_comparison_follows_the_baseline_in_every_plot(session):
    session.freeze_comparison()
    session.set_settings(load_family=True, camber_family=True)
    for key, plot in session.curves().plots.items():
        roles = [s.role for s in plot.series]
        assert roles[roles.index("baseline") + 1] == "comparison", key


def test_the_alpha_sweep_friction_circle_and_the_friction_ellipse(session):
    session.set_point(alpha=math.radians(3.0), kappa=0.04, Fz=3500.0)
    curves = session.curves(plots=("Fy_Fx_alpha", "Fy_Fx"))
    plot = curves.plots["Fy_Fx_alpha"]
    p = session.point
    current = plot.series_named("Fy at current κ")
    ok = np.isfinite(current.y)
    # The current row: α sweeping at the point's κ, as the model gives it.
    alphas = np.radians(np.linspace(session.ranges()["alpha"].lo, session.ranges()["alpha"].hi,
                                    61))
    r = session.tyre.evaluate(Fz=p.Fz, kappa=p.kappa, alpha=alphas, gamma=p.gamma, Vx=p.Vx)
    np.testing.assert_allclose(plot.x[ok], r["Fx"], rtol=1e-12)
    np.testing.assert_allclose(current.y[ok], r["Fy"], rtol=1e-12)
    # The ellipse (|Dx|, |Dy|) = (|μx|·Fz, |μy|·Fz), (20), (33), on both friction plots.
    for key in ("Fy_Fx", "Fy_Fx_alpha"):
        ring = curves.plots[key].series_named("friction ellipse (|μx|·Fz, |μy|·Fz)")
        on = np.isfinite(ring.y)
        ex, ey = curves.plots[key].x[on], ring.y[on]
        radius = (ex / (abs(curves.point["mux"]) * p.Fz)) ** 2 + (
            ey / (abs(curves.point["muy"]) * p.Fz)) ** 2
        np.testing.assert_allclose(radius, 1.0, rtol=1e-9)
        finite = curves.plots[key].x[1:-1][np.isfinite(curves.plots[key].x[1:-1])]
        assert curves.plots[key].x[0] < finite.min() and curves.plots[key].x[-1] > finite.max()
