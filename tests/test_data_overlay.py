"""The Data tab's live residuals (explorer.panels.data_overlay): the group's rows prepared
once, scored per redraw against the model at the measured inputs."""

from __future__ import annotations

import math

import numpy as np
import pytest

from explorer.panels.data_overlay import GroupOverlay, thinned
from models import load_tyre
from models.measured.sweeps import split_sweeps
from models.measured.synthetic import flat_track_programme, synthetic_measurement
from tests.conftest import PRESETS

CAR = PRESETS / "tyres" / "mf52_205_60R15_car.tir"


@pytest.fixture(scope="module")
def tyre():
    return load_tyre(CAR)


def _data(tyre, *, noise=0.0, kappa_noise=0.0, points=201):
    prog = flat_track_programme(4000.0, loads=(1.0,), cambers_deg=(0.0,),
                                kappa_alphas_deg=(0.0,), kappa_loads=(1.0,),
                                combined_kappas=(), points=points)
    lateral = prog["kappa"] == 0.0
    if kappa_noise:
        prog["kappa"] = np.where(lateral, kappa_noise * np.sin(np.arange(lateral.size)),
                                 prog["kappa"])
    data = synthetic_measurement(tyre, prog, noise=noise, load_variation=0.01, drift=0.0)
    # The κ sweep's rows near κ = 0 would count as α-sweep rows, and the α sweep's rows
    # near α = 0 as κ-sweep rows: left out, so each kind has its other slip exactly 0.
    alpha = np.abs(prog["alpha"])
    return data.subset((lateral & ((alpha == 0.0) | (alpha > math.radians(0.25))))
                       | (~lateral & (np.abs(prog["kappa"]) > 0.005)))


def _overlay(data, channel="Fy", x_key="alpha", rows=400, shown=150):
    group = split_sweeps(data).groups[0]
    return group, GroupOverlay(data, group, channel, x_key, 180 / math.pi,
                               evaluated_rows=rows, shown_points=shown)


def test_thinned_keeps_the_ends_and_at_most_the_count() -> None:
    rows = np.arange(10, 1010)
    few = thinned(rows, 7)
    assert few.size == 7 and few[0] == 10 and few[-1] == 1009
    assert np.all(np.diff(few) > 0)
    np.testing.assert_array_equal(thinned(rows[:5], 7), rows[:5])


@pytest.mark.parametrize("kappa_noise", [0.0, 1e-3])
def test_noise_free_data_of_the_tyre_itself_scores_zero(tyre, kappa_noise) -> None:
    """With κ = 0 the α sweeps are scored with the pure-slip mode (as the fit does);
    with a little measured κ with combined slip, which made the data: zero either way."""
    data = _data(tyre, kappa_noise=kappa_noise)
    _, overlay = _overlay(data)
    assert overlay.batches["lateral"].use_mode == (4 if kappa_noise else 2)
    assert overlay.batches["longitudinal"].use_mode == 1
    scores = overlay.score(tyre)
    assert set(scores.rms) == {"Fx", "Fy", "Mz", "Mx"}
    tol = {"Fy": 1e-9, "Mx": 1e-9, "Fx": 1e-9, "Mz": 1e-9}
    if not kappa_noise:
        # Pure Mz (41) differs from the combined (76) that made the data by s·F_x of
        # (76) at κ = 0: small, not zero.
        tol["Mz"] = 0.01
    for name, (points, rms, nrms) in scores.rms.items():
        assert points > 0
        if math.isnan(nrms):  # a channel measured as zero (this tyre's M_x): no peak
            assert rms < 1e-9, name
        else:
            assert nrms <= tol[name], (name, rms)
    assert np.max(np.abs(scores.residual)) < 1e-9 * np.max(np.abs(scores.measured))


def test_scores_are_measured_minus_the_full_evaluation_at_those_rows(tyre) -> None:
    data = _data(tyre, noise=0.01, kappa_noise=1e-3)
    group, overlay = _overlay(data, channel="Mz")
    edited = tyre.with_params(LMUY=0.8, LKY=1.2)
    scores = overlay.score(edited)
    # The chart: the shown rows sorted by α, against an evaluation with every output.
    rows = group.rows[np.abs(data["kappa"][group.rows]) <= 0.005]
    rows = thinned(rows, 150)
    x = data["alpha"][rows]
    order = np.argsort(x, kind="stable")
    full = edited.evaluate(data["Fz"][rows], data["kappa"][rows], data["alpha"][rows],
                           data["gamma"][rows], data["Vx"][rows], use_mode=4)
    np.testing.assert_array_equal(scores.x, x[order] * (180 / math.pi))
    np.testing.assert_allclose(scores.model, np.asarray(full["Mz"])[order], rtol=1e-12,
                               atol=0.0)
    np.testing.assert_allclose(scores.residual, data["Mz"][rows][order]
                               - np.asarray(full["Mz"])[order], rtol=1e-12, atol=1e-12)
    assert np.all(np.diff(scores.x) >= 0)


def test_a_lambda_moves_the_lateral_scores_and_not_fx(tyre) -> None:
    data = _data(tyre, noise=0.01)
    _, overlay = _overlay(data)
    before = overlay.score(tyre).rms
    after = overlay.score(tyre.with_params(LMUY=0.8)).rms
    assert after["Fy"][1] > 2 * before["Fy"][1]
    assert after["Fx"] == before["Fx"]


def test_a_chart_without_its_rows_says_so(tyre) -> None:
    data = _data(tyre)
    keep = np.abs(data["alpha"]) > 0.01  # no κ sweep rows left
    data = data.subset(keep)
    _, overlay = _overlay(data, channel="Fx", x_key="kappa")
    assert not overlay.shows
    scores = overlay.score(tyre)
    assert scores.x.size == 0 and "Fy" in scores.rms and "Fx" not in scores.rms
