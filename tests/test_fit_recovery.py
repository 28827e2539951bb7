"""Fitting: known λ's and coefficients recovered, noise within standard errors, bounds,
constraints, cancel, progress, every bad-input path, both models, the fitted `.tir`."""

from __future__ import annotations

import threading

import numpy as np
import pytest

from models import load_tyre
from models.errors import TyreFileError
from models.fit import MODES, fit
from models.measured.data import finalise
from models.measured.synthetic import flat_track_programme, synthetic_measurement
from tests.conftest import PRESETS

CAR = PRESETS / "tyres" / "mf52_205_60R15_car.tir"
MC = PRESETS / "tyres" / "mfmc_120_70R17_front.tir"


@pytest.fixture(scope="module")
def car():
    return load_tyre(CAR)


def _clean(truth, **kw):
    return synthetic_measurement(truth, noise=0.0, drift=0.0, **kw)


def test_lambda_fit_recovers_known_lambdas(car):
    truth = car.with_params(LMUY=0.9, LKY=1.1, LCY=1.05, LEY=0.8)
    result = fit(car, _clean(truth), mode="pure-fy", lambdas=True)
    assert [p.key for p in result.report.parameters] == ["LCY", "LMUY", "LEY", "LKY"]
    for key in ("LMUY", "LKY", "LCY", "LEY"):
        assert result.edits[key] == pytest.approx(truth.params[key], abs=1e-6), key
    assert result.report.rms_after["Fy"] < 1e-3 < result.report.rms_before["Fy"]
    assert result.report.status == "converged"


def test_pure_fy_coefficients_recovered_to_1e6(car):
    p = car.params
    truth = car.with_params(PDY1=p["PDY1"] * 1.05, PKY1=p["PKY1"] * 0.9,
                            PEY1=p["PEY1"] + 0.1, PHY3=0.08, PVY3=-0.5, PKY2=2.3)
    result = fit(car, _clean(truth), mode="pure-fy")
    fitted = {q.key for q in result.report.parameters}
    assert {"PCY1", "PDY1", "PDY2", "PDY3", "PEY1", "PKY1", "PKY3", "PVY4"} <= fitted
    for key in fitted:
        assert result.edits[key] == pytest.approx(truth.params[key], abs=1e-6), key
    # the preset's LHY = LVY = 0 switch PHY1, PHY2, PVY1, PVY2 off: not fitted, and said
    assert "PHY1" not in fitted
    assert any("PHY1 has no effect" in w for w in result.report.warnings())


def test_pure_fx_and_mz_recovered(car):
    p = car.params
    truth = car.with_params(PDX1=p["PDX1"] * 0.95, PKX1=p["PKX1"] * 1.1, LMUY=0.95,
                            QBZ1=p["QBZ1"] * 1.1, QDZ1=p["QDZ1"] * 0.9)
    data = _clean(truth)
    fx = fit(car, data, mode="pure-fx", params=["PDX1", "PKX1", "PEX1", "PCX1"])
    for key in ("PDX1", "PKX1", "PEX1", "PCX1"):
        assert fx.edits[key] == pytest.approx(truth.params[key], abs=1e-6), key
    # in the sequence: Mz on the fitted Fx, with Fy as the truth (pure Fy before Mz)
    mz = fit(fx.tyre.with_params(LMUY=0.95), data, mode="pure-mz", params=["QBZ1", "QDZ1"])
    assert mz.edits["QBZ1"] == pytest.approx(truth.params["QBZ1"], abs=1e-6)
    assert mz.edits["QDZ1"] == pytest.approx(truth.params["QDZ1"], abs=1e-6)


def test_noisy_fit_within_three_standard_errors(car):
    truth = car.with_params(LMUY=0.93, LKY=1.07, LCY=0.97, LEY=0.9)
    data = synthetic_measurement(truth, noise=0.01, drift=0.0, seed=11)
    result = fit(car, data, mode="pure-fy", lambdas=True, loss="linear")
    for q in result.report.parameters:
        assert 0 < q.standard_error < 0.05, q
        assert abs(q.value - truth.params[q.key]) <= 3 * q.standard_error, q
    # the residual RMS is the noise (1 % of Fz, Fz ≈ 2–8 kN)
    assert 30 < result.report.rms_after["Fy"] < 70


def test_bounds_respected_and_said(car):
    data = _clean(car)
    zero = finalise("zero.csv", {**data.channels, "Fy": np.zeros(len(data))})
    result = fit(car, zero, mode="pure-fy", params=["LMUY"])
    lmuy = result.report.parameters[0]
    assert lmuy.value >= lmuy.lower == 1e-6
    assert any("LMUY ended at its bound" in w for w in result.report.warnings())


def test_peak_keeps_its_sign_over_the_fitted_range(car):
    # data from a tyre whose μy changes sign at the highest load (PDY1 + PDY2·dfz = 0 at
    # dfz = 0.76): the fit may not follow it there (D keeps the sign it has at the data's
    # centre in the tyre as loaded)
    truth = car.with_params(PDY2=1.3)
    start = car.with_params(PDY2=1.2)
    result = fit(start, _clean(truth), mode="pure-fy", params=["PDY2"])
    assert any("fitted again with them held" in w for w in result.report.warnings())
    Fz = np.array([2000.0, 4000.0, 8000.0])
    r = result.tyre.evaluate(Fz, 0.0, 0.1, 0.0, use_mode=2)
    assert np.all(np.asarray(r["Dy"]) <= 1e-6 * Fz)  # PDY1 < 0: Dy ≤ 0 everywhere
    assert result.edits["PDY2"] < 1.3


def test_cancel_returns_the_best_values_so_far(car):
    data = _clean(car.with_params(LMUY=0.9))
    stop = threading.Event()
    seen = []

    def progress(p):
        seen.append(p.evaluations)
        if p.evaluations >= 3:
            stop.set()

    result = fit(car, data, mode="pure-fy", lambdas=True, cancel=stop, progress=progress,
                 progress_interval=0.0)
    assert result.report.status == "cancelled"
    assert result.report.evaluations == 3
    assert seen == sorted(seen) and seen[-1] == 3
    assert result.report.rms_after["Fy"] <= result.report.rms_before["Fy"]
    calls = iter(range(100))
    result = fit(car, data, mode="pure-fy", lambdas=True, cancel=lambda: next(calls) > 0)
    assert result.report.status == "cancelled" and result.report.evaluations == 1


def test_joint_fit_with_params_fits_every_channel_they_influence(car):
    truth = car.with_params(LMUX=0.9, LMUY=0.95)
    result = fit(car, _clean(truth), params=["LMUX", "LMUY"])
    assert {"Fx", "Fy"} <= set(result.report.rms_after)
    assert result.edits["LMUX"] == pytest.approx(0.9, abs=1e-6)
    assert result.edits["LMUY"] == pytest.approx(0.95, abs=1e-6)


def test_fitted_tir_changes_only_the_fitted_values(car):
    truth = car.with_params(LMUY=0.9, LKY=1.1)
    result = fit(car, _clean(truth), mode="pure-fy", params=["LMUY", "LKY"])
    text = result.to_tir().decode()
    before = CAR.read_text()
    changed = [(a, b) for a, b in zip(before.splitlines(), text.splitlines(), strict=True)
               if a != b]
    assert [a.split("=")[0].strip() for a, _ in changed] == ["LKY", "LMUY"] or \
        sorted(a.split("=")[0].strip() for a, _ in changed) == ["LKY", "LMUY"]
    back = load_tyre(text.encode(), name="fitted.tir")
    assert back.params["LMUY"] == result.edits["LMUY"]


def test_mfmc_lambda_fit():
    mc = load_tyre(MC)
    truth = mc.with_params(LMUY=0.9, LKY=1.15)
    prog = flat_track_programme(1600.0, loads=(0.5, 1.0, 1.5), cambers_deg=(0.0, 20.0, 40.0))
    data = synthetic_measurement(truth, prog, noise=0.0, drift=0.0)
    result = fit(mc, data, mode="pure-fy", params=["LMUY", "LKY"])
    assert result.edits["LMUY"] == pytest.approx(0.9, abs=1e-6)
    assert result.edits["LKY"] == pytest.approx(1.15, abs=1e-6)


@pytest.mark.parametrize(("kwargs", "words"), [
    ({"mode": "pure-q"}, "unknown fit mode"),
    ({"lambdas": True}, "needs a mode"),
    ({}, "give a fit mode"),
    ({"mode": "pure-fy", "params": ["PXY9"]}, "unknown parameter 'PXY9'"),
    ({"mode": "pure-fy", "params": ["LMUY", "lmuy"]}, "listed twice"),
])
def test_bad_choices_refused(car, kwargs, words):
    data = _clean(car)
    with pytest.raises(TyreFileError, match=words):
        fit(car, data, **kwargs)


def test_data_that_cannot_feed_the_mode_is_refused(car):
    data = _clean(car)
    no_fx = finalise("nofx.csv", {k: v for k, v in data.channels.items() if k != "Fx"})
    with pytest.raises(TyreFileError, match="no Fx channel"):
        fit(car, no_fx, mode="pure-fx")
    sae = finalise("sae.csv", {**data.channels, "Fz": -data["Fz"]})
    with pytest.raises(TyreFileError, match="probably SAE"):
        fit(car, sae, mode="pure-fy")
    lateral = finalise("lat.csv", {**data.channels, "alpha": np.full(len(data), 0.1),
                                   "kappa": np.full(len(data), 0.1)})
    with pytest.raises(TyreFileError, match="no rows"):
        fit(car, lateral, mode="pure-fy")


def test_parameters_the_data_cannot_tell_apart_are_left_out(car):
    # one speed: QSY3·|Vx/Vref| and QSY4·(Vx/Vref)⁴ act on My exactly as QSY1 does
    data = _clean(car.with_params(QSY1=0.012))
    result = fit(car, data, mode="mx-my", params=["QSY1", "QSY3", "QSY4"])
    assert [p.key for p in result.report.parameters] == ["QSY1"]
    assert result.edits["QSY1"] == pytest.approx(0.012, abs=1e-6)
    assert any("QSY3 acts on these data as a combination of QSY1" in w
               for w in result.report.warnings())


def test_every_mode_runs_on_the_shipped_kind_of_data(car):
    data = synthetic_measurement(car.with_params(LMUY=0.95, LMUX=1.05), seed=5)
    for name, mode in MODES.items():
        result = fit(car, data, mode=name, lambdas=True, max_evaluations=60)
        assert set(result.report.rms_after) <= set(mode.channels)
        assert result.report.status in ("converged", "stopped")
