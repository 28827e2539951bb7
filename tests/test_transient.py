"""Transient (relaxation) behaviour, USE_MODE 11–14, for MF-Tyre 5.2, MF-MCTyre 1.1 and
SWIFT-Tyre 1.0 without the ring: the first-order lag in travelled distance, convergence to
steady state, standstill, the gyroscopic couple, and the exact integrator itself."""

from __future__ import annotations

import io
import math

import numpy as np
import pytest

import models.transient as tr
from models.schema import ModelKind
from models.transient.integrate import solve_recurrence, step_coefficients
from models.tyre import load_tyre
from tests.conftest import PRESETS

TYRES = {
    "mf52": PRESETS / "tyres" / "mf52_205_60R15_car.tir",
    "mfmc": PRESETS / "tyres" / "mfmc_120_70R17_front.tir",
    "swift": PRESETS / "tyres" / "swift_205_60R15_manual.tir",
}


@pytest.fixture(params=sorted(TYRES))
def tyre(request):
    path = TYRES[request.param]
    if not path.exists():
        pytest.skip(f"preset {path.name} not there")
    return load_tyre(path)


def hand_sigma_alpha(tyre, Fz: float, gamma: float) -> float:
    """(89) for MF-Tyre 5.2, (190) for MF-MCTyre 1.1, written out with `math`."""
    p = tyre.params
    Fz0, R0, lfz = p["FNOMIN"], p["UNLOADED_RADIUS"], p.get("LFZO", 1.0)
    if tyre.model == ModelKind.MC11:
        return (
            p["PTY1"]
            * math.sin(p["PTY2"] * math.atan(Fz / ((p["PTY3"] + p["PKY4"] * gamma**2) * Fz0 * lfz)))
            * (1 - p["PKY5"] * gamma**2) * R0 * lfz * p.get("LSGAL", 1.0)
        )  # fmt: skip
    return (
        p["PTY1"] * math.sin(2 * math.atan(Fz / (p["PTY2"] * Fz0 * lfz)))
        * (1 - p["PKY3"] * abs(gamma)) * R0 * lfz * p.get("LSGAL", 1.0)
    )  # fmt: skip


def hand_sigma_kappa(tyre, Fz: float) -> float:
    """(88) = (189)."""
    p = tyre.params
    Fz0, lfz = p["FNOMIN"], p.get("LFZO", 1.0)
    dfz = (Fz - Fz0 * lfz) / (Fz0 * lfz)
    return (Fz * (p["PTX1"] + p["PTX2"] * dfz) * math.exp(-p["PTX3"] * dfz)
            * p["UNLOADED_RADIUS"] / Fz0 * p.get("LSGKP", 1.0))  # fmt: skip


def distance_to_fraction(run, name: str, fraction: float, at: float, speed: float) -> float:
    """Travelled distance after ``at`` at which output ``name`` has covered ``fraction`` of
    its change from the start to the steady state."""
    y = getattr(run, name)
    final = float(run.steady()[name][-1])
    d = (y - y[0]) / (final - y[0])
    i = int(np.argmax(d >= fraction))
    t = np.interp(fraction, d[i - 1 : i + 1], run.t[i - 1 : i + 1])
    return (t - at) * speed


# -- the first-order lag in travelled distance -----------------------------------------------


@pytest.mark.parametrize("speed", [8.0, 30.0])
def test_side_force_reaches_63_percent_after_sigma_alpha(tyre, speed):
    Fz, gamma = 1.1 * tyre.params["FNOMIN"], 0.0
    run = tr.step_alpha(tyre, math.radians(0.2), speed=speed, Fz=Fz, gamma=gamma, dt=5e-5,
                        duration=0.25, at=0.02)  # fmt: skip
    sigma = float(run.sigma_alpha[0])
    if tyre.model != ModelKind.SWIFT10:  # SWIFT: (237), checked in test_swift_uses_236_237
        assert sigma == pytest.approx(hand_sigma_alpha(tyre, Fz, gamma), rel=1e-8)
    distance = distance_to_fraction(run, "Fy", 1 - math.exp(-1), 0.02, speed)
    assert distance == pytest.approx(sigma, rel=5e-3)
    # two relaxation lengths: 1 − e⁻² (a lag, not a delay or a ramp)
    assert distance_to_fraction(run, "Fy", 1 - math.exp(-2), 0.02, speed) == pytest.approx(
        2 * sigma, rel=5e-3
    )


def test_longitudinal_force_reaches_63_percent_after_sigma_kappa(tyre):
    Fz, speed = 0.9 * tyre.params["FNOMIN"], 15.0
    run = tr.step_kappa(tyre, 0.002, speed=speed, Fz=Fz, dt=5e-5, duration=0.25, at=0.02)
    sigma = float(run.sigma_kappa[0])
    if tyre.model != ModelKind.SWIFT10:
        assert sigma == pytest.approx(hand_sigma_kappa(tyre, Fz), rel=1e-12)
    assert distance_to_fraction(run, "Fx", 1 - math.exp(-1), 0.02, speed) == pytest.approx(
        sigma, rel=5e-3
    )


def test_sine_response_is_the_first_order_lag(tyre):
    """Small amplitude: gain 1/√(1 + (ωσ/V)²), phase −arctan(ωσ/V), up to 8 Hz."""
    speed = 20.0
    fr = tr.frequency_sweep(tyre, speed=speed, amplitude=math.radians(0.1),
                            frequencies=[0.2, 1.0, 3.0, 8.0])  # fmt: skip
    wsv = 2 * math.pi * fr.frequency * fr.sigma_alpha / speed
    np.testing.assert_allclose(fr.normalised_gain, 1 / np.sqrt(1 + wsv**2), rtol=2e-3)
    np.testing.assert_allclose(fr.phase, -np.degrees(np.arctan(wsv)), atol=0.05)
    assert fr.static_gain < 0  # ISO: α > 0 gives F_y < 0
    assert fr.gain[0] == pytest.approx(abs(fr.static_gain), rel=2e-3)


# -- steady state, standstill, the gyroscopic couple --------------------------------------------


def test_transient_output_converges_to_the_steady_state(tyre):
    run = tr.simulate(
        tyre, tr.time_grid(2.0, 1e-3), Vx=25.0, kappa=tr.Step(-0.04, 0.1),
        alpha=tr.Step(math.radians(3), 0.3), gamma=0.05, Fz=tyre.params["FNOMIN"],
    )  # fmt: skip
    steady = run.steady()
    for name in ("Fx", "Fy", "Mz", "Mx", "My"):
        assert getattr(run, name)[-1] == pytest.approx(
            float(steady[name][-1]), rel=1e-9, abs=1e-9
        ), name
    assert run.kappa_prime[-1] == pytest.approx(-0.04, rel=1e-9)
    assert run.alpha_prime[-1] == pytest.approx(math.radians(3), rel=1e-9)
    assert abs(run.Mz_gyr[-1]) < 1e-9 * abs(run.Mz[-1])  # dv/dt = 0: no gyroscopic couple


def test_gyroscopic_couple_during_the_step_and_zero_in_steady_state(tyre):
    t = tyre.with_params(QTZ1=0.3, MBELT=5.0, LGYR=1.5)
    speed, alpha = 20.0, math.radians(1.0)
    run = tr.step_alpha(t, alpha, speed=speed, duration=1.0, at=0.1)
    i = int(np.searchsorted(run.t, 0.1))  # the step instant: v = 0, dv/dt = V_sy
    dv_dt = speed * math.tan(alpha)
    expected = 0.3 * 1.5 * 5.0 * speed * dv_dt  # (95)–(96), V_r = V_x at κ = 0
    # × cos[arctan(B_r·α_r,eq)] (95), (196): 1 here, where α' = 0 (the step instant)
    Br_ar = float(run.result["Br"][i]) * float(run.result["alpha_r_eq"][i])
    expected /= math.sqrt(1 + Br_ar**2)
    assert run.Mz_gyr[i] == pytest.approx(expected, rel=1e-9)
    assert np.all(run.Mz_gyr[:i] == 0.0)
    assert abs(run.Mz_gyr[-1]) < 1e-6 * abs(expected)
    np.testing.assert_allclose(run.Mz - run.Mz_gyr, run.result.Mz, rtol=1e-14)


def test_gyroscopic_factor_is_one_only_for_pure_cornering_in_mf52(tyre):
    """(97): cos[arctan(B_r·α_r,eq)] = 1 "for pure cornering conditions" (USE_MODE 13, no
    combined slip); (95) keeps it in USE_MODE 14, and MF-MCTyre (196) always. At κ = 0
    both modes give the same forces and deflection v, so their couples differ by the
    factor alone."""
    t = tyre.with_params(QTZ1=0.3, MBELT=5.0, LGYR=1.5)
    runs = {mode: tr.step_alpha(t, math.radians(3.0), speed=20.0, duration=0.2, at=0.05,
                                use_mode=mode) for mode in (13, 14)}
    np.testing.assert_allclose(runs[13].v, runs[14].v, rtol=1e-12, atol=1e-15)
    i = int(np.searchsorted(runs[14].t, 0.07))  # α' has built up: B_r·α_r,eq ≠ 0
    Br_ar = float(runs[14].result["Br"][i]) * float(runs[14].result["alpha_r_eq"][i])
    factor = 1.0 / math.sqrt(1.0 + Br_ar**2)
    assert factor < 0.999  # a factor the test can see
    if t.model == ModelKind.MC11:
        assert runs[13].Mz_gyr[i] == pytest.approx(runs[14].Mz_gyr[i], rel=1e-9)
    else:
        assert runs[14].Mz_gyr[i] == pytest.approx(factor * runs[13].Mz_gyr[i], rel=1e-9)


def test_the_run_reports_the_slips_it_was_given(tyre):
    """At standstill a slip angle gives no slip speed (10) and so no force, but the run
    (and its CSV) still says which slip angle was asked for; slips given as slip speeds
    are reported through (9), (10)."""
    run = tr.simulate(tyre, tr.time_grid(0.5, 1e-2), Vx=tr.Ramp(20.0, start=0.2),
                      alpha=math.radians(2.0), kappa=0.03)
    np.testing.assert_allclose(run.alpha, math.radians(2.0), rtol=1e-15)
    np.testing.assert_allclose(run.kappa, 0.03, rtol=1e-15)
    resting = run.Vx == 0.0
    assert resting.sum() > 3 and np.all(run.Fy[resting] == 0.0)
    assert np.all(run.steady().Fy[resting] == 0.0)  # the steady state sees no slip there
    speeds = tr.simulate(tyre, tr.time_grid(0.2, 1e-2), Vx=10.0, Vsx=-0.3, Vsy=0.5)
    np.testing.assert_allclose(speeds.kappa, 0.03, rtol=1e-12)  # κ = −V_sx/V_x (9)
    np.testing.assert_allclose(speeds.alpha, math.atan(0.05), rtol=1e-12)  # tan α = V_sy/|V_x|


@pytest.mark.parametrize("case", ["rest", "ramp_from_rest", "slip_speeds", "lift_off"])
def test_standstill_gives_no_nan(tyre, case):
    t = tr.time_grid(1.0, 1e-3)
    kwargs = {
        "rest": dict(Vx=0.0, kappa=0.1, alpha=0.1),
        "ramp_from_rest": dict(Vx=tr.Ramp(10.0), alpha=0.05, kappa=0.02),
        "slip_speeds": dict(Vx=0.0, Vsx=0.5, Vsy=-0.3),
        "lift_off": dict(Vx=10.0, alpha=0.05, Fz=tr.Step(0.0, 0.5, before=1000.0)),
    }[case]
    run = tr.simulate(tyre, t, **kwargs)
    for name, column in run.columns().items():
        assert np.isfinite(column).all(), name
    if case == "rest":  # no slip speed at standstill: nothing deforms
        assert np.all(run.u == 0.0) and np.all(run.v == 0.0)
    if case == "slip_speeds":  # (86)–(87) with V_x = 0: u̇ = −V_sx, v̇ = V_sy
        np.testing.assert_allclose(run.u, -0.5 * run.t, rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(run.v, -0.3 * run.t, rtol=1e-12, atol=1e-15)
    if case == "lift_off":
        assert np.all(run.Fy[run.t > 0.5] == 0.0)


# -- USE_MODE, mirroring, inputs, CSV ----------------------------------------------------------


def test_use_modes_11_to_14_and_mirroring(tyre):
    t = tr.time_grid(0.5, 1e-3)
    args = dict(Vx=20.0, kappa=tr.Step(0.03, 0.1), alpha=tr.Step(0.03, 0.1), gamma=0.02)
    lon = tr.simulate(tyre, t, use_mode=11, **args)
    assert np.all(lon.Fy == 0) and np.all(lon.Mz == 0) and np.any(lon.Fx != 0)
    lat = tr.simulate(tyre, t, use_mode=2, **args)  # a steady mode is made transient: 12
    assert lat.use_mode == 12 and np.all(lat.Fx == 0) and np.any(lat.Fy != 0)
    right = tr.simulate(tyre, t, use_mode=14, **args)
    mirrored_args = {**args, "alpha": tr.Step(-0.03, 0.1), "gamma": -0.02}
    left = tr.simulate(tyre, t, use_mode=-14, **mirrored_args)
    np.testing.assert_allclose(left.Fy, -right.Fy, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(left.Fx, right.Fx, rtol=1e-12)


def test_slip_given_as_slip_speeds_equals_slip_given_as_kappa_alpha(tyre):
    t = tr.time_grid(0.5, 1e-3)
    speed = 15.0
    a = tr.simulate(tyre, t, Vx=speed, kappa=0.05, alpha=0.04)
    b = tr.simulate(tyre, t, Vx=speed, Vsx=-0.05 * speed, Vsy=speed * math.tan(0.04))
    for name in ("u", "v", "Fx", "Fy", "Mz"):
        np.testing.assert_allclose(getattr(a, name), getattr(b, name), rtol=1e-12, atol=1e-12)


def test_bad_inputs_are_refused(tyre):
    t = tr.time_grid(0.1, 1e-3)
    with pytest.raises(ValueError, match="kappa or as Vsx"):
        tr.simulate(tyre, t, Vx=10.0, kappa=0.1, Vsx=1.0)
    with pytest.raises(ValueError, match="samples"):
        tr.simulate(tyre, t, Vx=np.ones(7))
    with pytest.raises(ValueError, match="increasing"):
        tr.simulate(tyre, t[::-1], Vx=10.0)
    with pytest.raises(ValueError, match="finite"):
        tr.simulate(tyre, t, Vx=10.0, alpha=math.nan)


def test_csv_has_time_inputs_outputs_and_states(tyre):
    run = tr.step_alpha(tyre, 0.02, speed=10.0, duration=0.05)
    out = io.StringIO()
    run.to_csv(out)
    lines = out.getvalue().splitlines()
    header = lines[0].split(",")
    for name in ("t", "Vx", "kappa", "alpha", "gamma", "Fz", "Fx", "Fy", "Mz", "Mx", "My",
                 "u", "v"):  # fmt: skip
        assert name in header
    assert len(lines) == run.t.size + 1
    row = dict(zip(header, map(float, lines[-1].split(",")), strict=True))
    assert row["Fy"] == pytest.approx(run.Fy[-1], rel=1e-9)


def test_swift_uses_236_237():
    path = TYRES["swift"]
    if not path.exists():
        pytest.skip("SWIFT preset not there")
    tyre = load_tyre(path)
    run = tr.step_alpha(tyre, 0.01, speed=20.0, duration=0.05)
    assert any("(236)–(237)" in note for note in run.notes)
    mf = float(tyre.evaluate(tyre.params["FNOMIN"], 0, 0, 0)["sigma_alpha"])  # (89)
    # a file whose PTY1 disagrees with its stiffnesses shows which one is used
    changed = tr.step_alpha(tyre.with_params(PTY1=3.0), 0.01, speed=20.0, duration=0.05)
    assert changed.sigma_alpha[0] == run.sigma_alpha[0]
    assert mf > 0


# -- the integrator -------------------------------------------------------------------------


def _loop(x0, z, beta):
    x = [x0]
    for zk, bk in zip(z, beta, strict=True):
        x.append(math.exp(-zk) * x[-1] + bk)
    return np.array(x)


def test_recurrence_solver_matches_a_plain_loop_across_many_blocks():
    rng = np.random.default_rng(3)
    z = rng.uniform(0.0, 3.0, 4000)  # Σz ≈ 6000: a dozen blocks
    z[::97] = 0.0  # standstill steps
    z[5] = 80.0  # a stiff step beyond the cap
    beta = rng.normal(size=z.size)
    np.testing.assert_allclose(solve_recurrence(0.7, z, beta), _loop(0.7, z, beta),
                               rtol=1e-10, atol=1e-12)  # fmt: skip
    two = solve_recurrence(np.array([0.7, -1.0]), np.column_stack([z, z[::-1]]),
                           np.column_stack([beta, 2 * beta]))  # fmt: skip
    np.testing.assert_allclose(two[:, 1], _loop(-1.0, z[::-1], 2 * beta), rtol=1e-10, atol=1e-12)


@pytest.mark.parametrize("a", [0.0, 1e-9, 1e-4, 0.3, 40.0, 1e4])
def test_step_is_exact_for_a_ramp_input(a):
    """x(h) = x0·e^(−a·h) + ∫₀ʰ e^(−a·(h−s))·f(s) ds for f linear from f0 to f1."""
    h, x0, f0, f1 = 0.01, 0.2, 1.5, -0.7
    z, beta = step_coefficients(np.array(a), np.array(h), np.array(f0), np.array(f1))
    x1 = math.exp(-float(z)) * x0 + float(beta)
    s = np.linspace(0.0, h, 20001)  # composite Simpson, independent of the code's formula
    y = np.exp(-a * (h - s)) * (f0 + (f1 - f0) * s / h)
    integral = (h / 60000) * (y[0] + y[-1] + 4 * y[1:-1:2].sum() + 2 * y[2:-1:2].sum())
    assert x1 == pytest.approx(x0 * math.exp(-a * h) + integral, rel=1e-10, abs=1e-15)


# -- the command line ---------------------------------------------------------------------


def _cli(*argv: str) -> int:
    from explorer.cli import main

    return main(list(argv))


def test_cli_step_alpha_writes_the_csv(tmp_path, capsys):
    out = tmp_path / "tr.csv"
    tyre = str(TYRES["mfmc"])
    assert _cli("transient", tyre, "--manoeuvre", "step-alpha", "--alpha", "2deg",
                "--speed", "20", "--output", str(out)) == 0  # fmt: skip
    data = np.genfromtxt(out, delimiter=",", names=True)
    assert data["Vx"][0] == 20.0 and data["Fz"][0] == load_tyre(TYRES["mfmc"]).params["FNOMIN"]
    assert data["alpha"][-1] == pytest.approx(math.radians(2.0), rel=1e-9)
    assert data["t"][-1] == pytest.approx(2.0)
    run = tr.step_alpha(load_tyre(TYRES["mfmc"]), math.radians(2.0), speed=20.0)
    np.testing.assert_allclose(data["Fy"], run.Fy, rtol=1e-9, atol=1e-6)
    assert "σ = " in capsys.readouterr().err


@pytest.mark.parametrize(
    ("argv", "column"),
    [
        (("-m", "step-kappa", "--kappa", "5%", "--speed", "72km/h"), "Fx"),
        (("-m", "sine-alpha", "--alpha", "1°", "--frequency", "4", "--gamma", "0.3rad"), "Fy"),
        (("-m", "sweep", "--f-max", "8", "--points", "5", "--speed", "20"), "phase"),
    ],
)
def test_cli_other_manoeuvres(tmp_path, argv, column):
    out = tmp_path / "out.csv"
    assert _cli("transient", str(TYRES["mf52"]), *argv, "-o", str(out)) == 0
    data = np.genfromtxt(out, delimiter=",", names=True)
    assert np.isfinite(data[column]).all() and data.size > 4
    if column == "Fx":
        assert data["Vx"][0] == pytest.approx(20.0) and data["kappa"][-1] == pytest.approx(0.05)
    if column == "phase":
        assert data["frequency"][-1] == pytest.approx(8.0) and data["phase"][-1] < -10.0


def test_cli_refuses_bad_values(capsys):
    with pytest.raises(SystemExit) as err:
        _cli("transient", str(TYRES["mf52"]), "--alpha", "2x")
    assert err.value.code == 2 and "not an angle" in capsys.readouterr().err
    assert _cli("transient", "no_such.tir") == 2
