"""Transient runs of MF-Tyre 6.x at a given inflation pressure: the model's manoeuvres
(p=), `tyre-explorer transient --pressure` (kPa, as the GUI's slider) and the GUI's
Transient view at the pressure slider's value. Reads ../shared/tyre-files/tir6."""

from __future__ import annotations

import math

import numpy as np
import pytest

import models.transient as tr
from explorer.cli import main
from explorer.compute import OperatingPoint, Settings, compute_curves
from explorer.transient_view import transient_plots
from models import load_tyre
from tests.conftest import PRESETS
from tests.mf6x_data import MF61_FILE

MF52_FILE = PRESETS / "tyres" / "mf52_205_60R15_car.tir"


@pytest.fixture(scope="module")
def tyre():
    if not MF61_FILE.is_file():
        pytest.skip(f"MF-Tyre 6.x example files not available: {MF61_FILE} is absent")
    return load_tyre(MF61_FILE)


def test_a_run_at_a_pressure_has_that_pressures_forces_and_relaxation(tyre) -> None:
    lo, _hi, default = tyre.spec.pressure_range(tyre.params)
    low_p = 0.5 * (lo + default)
    at_default = tr.step_alpha(tyre, math.radians(2.0), speed=15.0, Fz=4000.0)
    at_none = tr.step_alpha(tyre, math.radians(2.0), speed=15.0, Fz=4000.0, p=default)
    np.testing.assert_array_equal(at_default.Fy, at_none.Fy)  # None is INFLPRES
    low = tr.step_alpha(tyre, math.radians(2.0), speed=15.0, Fz=4000.0, p=low_p)
    sigma = tr.relaxation_lengths(tyre, 4000.0, 0.0, 15.0, use_mode=4, p=low_p)[1]
    assert float(low.sigma_alpha[-1]) == pytest.approx(float(sigma), rel=1e-12)
    assert float(low.sigma_alpha[-1]) != pytest.approx(float(at_default.sigma_alpha[-1]),
                                                       rel=1e-3)
    steady = tyre.evaluate(4000.0, 0.0, math.radians(2.0), 0.0, 15.0, p=low_p)
    assert low.Fy[-1] == pytest.approx(float(steady.Fy), rel=1e-4)  # settled at that p
    assert low.Fy[-1] != pytest.approx(float(at_default.Fy[-1]), rel=1e-3)
    np.testing.assert_allclose(low.steady().Fy[-1], steady.Fy, rtol=1e-12)
    assert low.p == low_p and at_default.p is None


def test_sweep_at_a_pressure_uses_its_relaxation_length(tyre) -> None:
    lo, _, _default = tyre.spec.pressure_range(tyre.params)
    f = np.array([0.5, 4.0])
    a = tr.frequency_sweep(tyre, speed=20.0, frequencies=f, Fz=4000.0)
    b = tr.frequency_sweep(tyre, speed=20.0, frequencies=f, Fz=4000.0, p=lo)
    sigma_b = float(tr.relaxation_lengths(tyre, 4000.0, 0.0, 20.0, use_mode=4, p=lo)[1])
    assert b.sigma_alpha == pytest.approx(sigma_b, rel=1e-12)
    assert b.sigma_alpha != pytest.approx(a.sigma_alpha, rel=1e-3)


def test_cli_pressure_in_kpa(tyre, tmp_path, capsys) -> None:
    out = tmp_path / "run.csv"
    assert main(["transient", str(MF61_FILE), "--fz", "4000", "--speed", "15",
                 "--alpha", "2deg", "--pressure", "200", "-o", str(out)]) == 0
    err = capsys.readouterr().err
    assert "at inflation pressure 200 kPa" in err and "INFLPRES" not in err
    data = np.genfromtxt(out, delimiter=",", names=True)
    run = tr.step_alpha(tyre, math.radians(2.0), speed=15.0, Fz=4000.0, p=2e5)
    np.testing.assert_allclose(data["Fy"], run.Fy, rtol=1e-9, atol=1e-6)
    out2 = tmp_path / "run2.csv"
    assert main(["transient", str(MF61_FILE), "--fz", "4000", "--speed", "15",
                 "--alpha", "2deg", "--pressure", "2bar", "-o", str(out2)]) == 0
    np.testing.assert_array_equal(np.genfromtxt(out2, delimiter=",", names=True)["Fy"],
                                  data["Fy"])


def test_cli_pressure_outside_the_range_is_said(tyre, tmp_path, capsys) -> None:
    _lo, hi, _ = tyre.spec.pressure_range(tyre.params)
    above = hi / 1e3 + 50.0
    assert main(["transient", str(MF61_FILE), "--pressure", f"{above:g}kPa",
                 "-o", str(tmp_path / "a.csv")]) == 0
    err = capsys.readouterr().err
    assert f"{above:g} kPa is outside PRESMIN-PRESMAX" in err
    assert f"evaluated at {hi / 1e3:g} kPa" in err
    assert main(["transient", str(MF61_FILE), "--pressure", f"{above:g}", "--no-limits",
                 "-o", str(tmp_path / "b.csv")]) == 0
    assert "outside" not in capsys.readouterr().err


@pytest.mark.parametrize("bad", ["0", "-200", "1e9", "nan", "2 psi", "abc"])
def test_cli_refuses_an_absurd_pressure(bad, capsys) -> None:
    with pytest.raises(SystemExit) as err:
        main(["transient", str(MF52_FILE), "--pressure", bad])
    assert err.value.code == 2 and "--pressure" in capsys.readouterr().err


def test_cli_refuses_a_pressure_for_a_model_without_one(tmp_path, capsys) -> None:
    assert main(["transient", str(MF52_FILE), "--pressure", "230",
                 "-o", str(tmp_path / "x.csv")]) == 2
    assert "takes no inflation pressure" in capsys.readouterr().err
    assert not (tmp_path / "x.csv").exists()


def test_help_says_the_unit(capsys) -> None:
    with pytest.raises(SystemExit):
        main(["transient", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "inflation pressure in kPa" in text


def test_the_transient_view_runs_at_the_sliders_pressure(tyre) -> None:
    lo, _, _default = tyre.spec.pressure_range(tyre.params)
    point = OperatingPoint(Fz=4000.0, alpha=math.radians(2.0), Vx=15.0, p=lo)
    plots = transient_plots(tyre, tyre, point, Settings(), ["tr_Fy"])
    y = plots["tr_Fy"].current.y
    steady = float(tyre.evaluate(4000.0, 0.0, math.radians(2.0), 0.0, 15.0, p=lo).Fy)
    steady_default = float(tyre.evaluate(4000.0, 0.0, math.radians(2.0), 0.0, 15.0).Fy)
    # five relaxation lengths after the step: within 1 − e^−5 of the steady F_y at p
    assert abs(y[-1] - steady) <= 0.01 * abs(steady) < 0.5 * abs(steady_default - steady)
    at_default = transient_plots(tyre, tyre, OperatingPoint(Fz=4000.0, alpha=math.radians(2.0),
                                                            Vx=15.0), Settings(), ["tr_Fy"])
    assert at_default["tr_Fy"].current.y[-1] != pytest.approx(y[-1], rel=1e-3)
    sigma = float(tr.relaxation_lengths(tyre, 4000.0, 0.0, 15.0, use_mode=4, p=lo)[1])
    assert f"σα = {sigma * 1000:.0f} mm" in [s.label for s in plots["tr_Fy"].series][-1]
    # through compute_curves as the GUI asks for it
    curves = compute_curves(tyre, tyre, point, Settings(), plots=["tr_Fy"])
    np.testing.assert_array_equal(curves.plots["tr_Fy"].current.y, y)
