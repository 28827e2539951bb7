"""The SWIFT rig: steady rolling equals the MF steady state, cleat runs, speeds, output."""

from __future__ import annotations

import math

import numpy as np
import pytest

from models import load_tyre, rdf
from models.errors import TyreFileError
from models.swift.integrate import numerical_jacobian
from models.swift.model import INDEX
from models.swift.simulate import FIELD_DOC, FIELDS, make_model, rigid_ring_mode, simulate
from tests.conftest import MANUAL_TYRE, PRESETS

CONTRACT = ("t", "x", "road_z", "w", "beta", "Fz", "Fx", "Fy", "My", "Mz", "omega", "rho_bx",
            "rho_bz", "rho_btheta", "rho_by", "rho_bgamma", "rho_bpsi", "a")


@pytest.fixture(scope="module")
def tyre():
    return load_tyre(MANUAL_TYRE)


@pytest.fixture(scope="module")
def cleat_run(tyre):
    road = rdf.read_rdf(PRESETS / "roads" / "cleat_10x50mm.rdf")  # base from 1.00 to 1.05 m
    return simulate(tyre, road, speed=10.0, duration=0.6, x0=0.5, increment=0.01,
                    use_mode=21)


def test_fields_and_metadata(cleat_run):
    assert cleat_run.fields[:len(CONTRACT)] == CONTRACT
    assert cleat_run.fields == FIELDS
    assert len(cleat_run) == 601
    np.testing.assert_allclose(np.diff(cleat_run["t"]), 1e-3, atol=1e-12)  # 1 kHz
    np.testing.assert_allclose(cleat_run["x"], 0.5 + 10.0 * cleat_run["t"])
    assert cleat_run.speed == 10.0 and cleat_run.use_mode == 21 and cleat_run.mode == "height"
    assert cleat_run.increment == 0.01
    assert cleat_run.road_name.startswith("cleat_10x50mm")


def test_every_field_is_documented_with_its_unit():
    # FIELD_DOC is the reference of the CSV columns: one entry per field, each with a unit
    assert tuple(FIELD_DOC) == FIELDS
    for name, text in FIELD_DOC.items():
        assert text.endswith("]") and "[" in text, name


def check_mf_steady_state(tyre, run, gamma=0.0):
    d = run.data[-1]
    Vx = run.speed * math.cos(run.rig.slip_angle)
    mode = rigid_ring_mode(run.use_mode)[0]  # the steady-state part: 24 → 4, 21 → 1
    mf = tyre.evaluate(d["Fn"], d["kappa"], d["alpha"], gamma, Vx=Vx, use_mode=mode)
    assert d["Fx_contact"] == pytest.approx(float(mf.Fx), rel=1e-9, abs=1e-9)
    assert d["Fy"] == pytest.approx(float(mf.Fy), rel=1e-9, abs=1e-9)
    assert d["Mz"] == pytest.approx(float(mf.Mz), rel=1e-9, abs=1e-9)
    assert d["My"] == pytest.approx(float(mf.My), rel=1e-9, abs=1e-9)


def test_steady_free_rolling_is_the_mf_steady_state(tyre):
    run = simulate(tyre, rdf.flat(), speed=10.0, duration=0.05, slip_angle=0.03, camber=0.02)
    d = run.data
    for name in ("Fz", "Fx", "Fy", "Mz", "My", "omega", "rho_bz"):
        assert np.ptp(d[name]) <= 1e-6 * (1.0 + abs(d[name][0]))  # no start-up transient
    assert d["Fz"][0] == pytest.approx(4000.0, rel=1e-9)  # default height carries FNOMIN
    assert run.stats["start_residual"] < 1e-9
    check_mf_steady_state(tyre, run, gamma=0.02)
    end = d[-1]
    # (9) with (7): κ = −(Vx − Re·Ω)/Vx at the contact in steady state
    Vx = 10.0 * math.cos(0.03)
    assert end["kappa"] == pytest.approx((end["Re"] * end["omega"] - Vx) / Vx, abs=1e-9)
    assert math.tan(end["alpha"]) == pytest.approx(math.tan(0.03), rel=1e-9)
    # free rolling: no torque on the rim, so the slip force balances the rolling resistance
    # about the belt centre, Fx·R_lb = My with R_lb = R_l + ρbz on a flat road
    assert end["Fx_contact"] * (end["Rl"] + end["rho_bz"]) == pytest.approx(end["My"],
                                                                           rel=1e-6)
    assert end["Fx_contact"] < 0.0  # rolling resistance brakes


def test_drive_torque_is_carried_by_the_slip_force(tyre):
    run = simulate(tyre, rdf.flat(), speed=15.0, duration=0.02, drive_torque=300.0,
                   use_mode=21)
    end = run.data[-1]
    check_mf_steady_state(tyre, run)
    lever = end["Rl"] + end["rho_bz"]
    assert end["Fx_contact"] * lever == pytest.approx(300.0 + end["My"], rel=1e-6)
    assert end["My_axle"] == pytest.approx(-300.0, rel=1e-6)  # (213): the belt holds the rim
    assert end["kappa"] > 0.0


def test_load_mode_and_driven_spin(tyre):
    run = simulate(tyre, rdf.flat(), speed=10.0, duration=0.02, load=3000.0)
    assert run.mode == "load"
    assert run["Fz"][0] == pytest.approx(3000.0, rel=1e-9)
    assert np.ptp(run["z_axle"]) < 1e-12
    free = simulate(tyre, rdf.flat(), speed=10.0, duration=0.02)
    driven = simulate(tyre, rdf.flat(), speed=10.0, duration=0.02, spin="driven",
                      omega=free["omega"][0] * 1.02)  # 2 % faster: driving slip
    assert np.ptp(driven["omega"]) == 0.0
    assert driven["Fx_contact"][-1] > 500.0


def test_use_modes_switch_the_slip_forces(tyre):
    kw = {"speed": 10.0, "duration": 0.01, "slip_angle": 0.03}
    lateral = simulate(tyre, rdf.flat(), use_mode=22, **kw)
    assert np.all(lateral["Fx_contact"] == 0.0) and abs(lateral["Fy"][-1]) > 500.0
    longitudinal = simulate(tyre, rdf.flat(), use_mode=21, **kw)
    assert np.all(longitudinal["Fy"] == 0.0) and np.all(longitudinal["rho_by"] == 0.0)
    mirrored = simulate(tyre, rdf.flat(), use_mode=-24, **kw)
    plain = simulate(tyre, rdf.flat(), use_mode=24, speed=10.0, duration=0.01,
                     slip_angle=-0.03)
    assert mirrored["Fy"][-1] == pytest.approx(-plain["Fy"][-1], rel=1e-6)
    with pytest.raises(TyreFileError, match="USE_MODE"):
        simulate(tyre, rdf.flat(), speed=10.0, duration=0.01, use_mode=14)


def test_cleat_run_rises_swings_and_rings_down(tyre, cleat_run):
    d = cleat_run.data
    Fz0 = d["Fz"][0]
    assert Fz0 == pytest.approx(4000.0, rel=1e-9)
    assert d["Fz"].max() > 1.3 * Fz0 and d["Fz"].min() < 0.97 * Fz0  # rises and falls
    assert d["Fx"].min() < -200.0 and d["Fx"].max() > 200.0  # swings both ways
    assert np.argmin(d["Fx"]) < np.argmax(d["Fx"])  # pushed back climbing first
    assert d["w"].max() < 0.01 and d["beta"].max() > 0.0 > d["beta"].min()
    # back to the steady state long after the cleat
    assert d["Fz"][-1] == pytest.approx(Fz0, abs=1e-2)
    assert d["Fx"][-1] == pytest.approx(d["Fx"][0], abs=1e-2)


def test_construction_redraws_the_simulated_effective_road(tyre, cleat_run):
    """construction_at with the run's contact length gives the w and β the run used
    (at the belt centre, x + ρbx; the run interpolates a 0.5 mm table)."""
    from models.swift.road import EffectiveRoad

    road = rdf.read_rdf(PRESETS / "roads" / "cleat_10x50mm.rdf")
    env = EffectiveRoad(road, tyre, cleat_run.increment)
    d = cleat_run.data
    for i in (30, 45, 50, 55, 70):
        c = env.construction_at(d["x"][i] + d["rho_bx"][i], d["Fz"][i], a=d["a"][i])
        assert c.w == pytest.approx(d["w"][i], abs=5e-6)
        assert c.beta == pytest.approx(d["beta"][i], abs=2e-4)
        assert c.a == d["a"][i]


def in_plane_modes(tyre, run):
    """Natural frequencies [Hz] and damping ratios of the linearised rig at the start."""
    model = make_model(tyre, rdf.flat(), run.rig, use_mode=run.use_mode)
    y = run.initial_state
    model.rhs(0.0, y.tolist())
    model.slip.refresh(*model.probe[:3])
    A = numerical_jacobian(model.rhs, 0.0, y, frozen=model.frozen(), central=True)
    ev, vectors = np.linalg.eig(A)
    keep = ev.imag > 1.0
    ev, vectors = ev[keep], vectors[:, keep]
    # which belt displacement moves most in each mode (positions only, same units)
    belt = [INDEX[n] for n in ("rho_bx", "rho_bz")]
    vertical = np.abs(vectors[belt[1]]) > np.abs(vectors[belt[0]])
    return np.abs(ev) / (2 * math.pi), -ev.real / np.abs(ev), vertical


def dominant_frequency(signal, dt):
    t = np.arange(signal.size)
    x = (signal - np.polyval(np.polyfit(t, signal, 1), t)) * np.hanning(signal.size)
    n = 8 * signal.size  # zero padding: a finer frequency grid for the peak
    spectrum = np.abs(np.fft.rfft(x, n))
    return np.fft.rfftfreq(n, dt)[np.argmax(spectrum[1:]) + 1]


def test_the_belt_rings_at_its_in_plane_frequencies_after_the_cleat(tyre, cleat_run):
    d = cleat_run.data
    # the follower has left the cleat by x ≈ 1.2 m (t ≈ 0.07 s); the ringing lasts ~0.1 s,
    # after which a slow recovery of the belt stiffness (BELT_STIFFNESS_LAG) remains
    tail = (d["t"] > 0.1) & (d["t"] < 0.25)
    natural, zeta, vertical = in_plane_modes(tyre, cleat_run)
    light = (zeta < 0.3) & (natural > 10.0) & (natural < 150.0)
    for name in ("Fz", "Fx"):
        f = dominant_frequency(d[name][tail], 1e-3)
        assert np.min(np.abs(natural[light] - f)) < 2.0, (name, f, natural[light])
    # Fz rings at the lightly damped mode in which the belt moves vertically
    f_z = dominant_frequency(d["Fz"][tail], 1e-3)
    (f_vertical,) = natural[light & vertical]
    assert f_z == pytest.approx(f_vertical, abs=2.0)
    # and it decays
    early = d["Fz"][tail][:50] - d["Fz"][-1]
    late = d["Fz"][-100:] - d["Fz"][-1]
    assert np.sqrt(np.mean(late**2)) < 1e-3 * np.sqrt(np.mean(early**2))


@pytest.mark.parametrize("speed", [1.0, 10.0, 20.0, 40.0])
def test_presets_stay_finite_from_1_to_40_m_s(tyre, speed):
    for name in ("cleat_10x50mm.rdf", "cleat_20x50mm.rdf", "manual_polyline.rdf"):
        road = rdf.read_rdf(PRESETS / "roads" / name)
        start, end = road.feature_range
        # over the whole obstacle (at most 1.5 m of it at 1 m/s, to keep the test short)
        travel = min(end - start + 0.6, 1.5) if speed == 1.0 else end - start + 0.6
        run = simulate(tyre, road, speed=speed, duration=travel / speed, x0=start - 0.3,
                       increment=0.01)
        for field in run.fields:
            assert np.all(np.isfinite(run[field])), (name, speed, field)
        assert run["Fz"].max() > run["Fz"][0]  # it did meet the obstacle
        assert run["Fz"].max() < 30 * run["Fz"][0]  # no numerical spikes


def test_step_halving_keeps_a_lift_off_run_converged(tyre, monkeypatch):
    """30 m/s over the 20 mm cleat at a light load (the axle 16 mm above the FNOMIN
    height, ≈ 780 N) lifts the wheel off: the default steps (with halving) agree with
    steps four times shorter."""
    import models.swift.integrate as integrate

    road = rdf.read_rdf(PRESETS / "roads" / "cleat_20x50mm.rdf")
    nominal = simulate(tyre, rdf.flat(), speed=30.0, duration=0.001, use_mode=21)
    kw = {"speed": 30.0, "duration": 0.04, "x0": 0.7, "increment": 0.01, "use_mode": 21,
          "height": nominal.rig.height + 0.016}
    run = simulate(tyre, road, **kw)
    assert run["Fz"].min() == 0.0 and "lost contact" in " ".join(run.notes)
    assert run.stats["rejected_steps"] > 0
    monkeypatch.setattr(integrate, "ROAD_PER_STEP", integrate.ROAD_PER_STEP / 4)
    fine = simulate(tyre, road, **kw)
    for name in ("Fz", "Fx"):
        assert np.max(np.abs(run[name] - fine[name])) < 0.03 * np.ptp(fine[name]), name


def test_csv_round_trip(cleat_run, artifacts_dir):
    path = artifacts_dir / "swift_cleat.csv"
    cleat_run.to_csv(path)
    lines = path.read_text().splitlines()
    meta = [line for line in lines if line.startswith("#")]
    assert any("speed: 10 m/s" in line for line in meta)
    header = lines[len(meta)].split(",")
    assert tuple(header) == cleat_run.fields
    table = np.loadtxt(path, delimiter=",", skiprows=len(meta) + 1)
    assert table.shape == (len(cleat_run), len(header))
    np.testing.assert_allclose(table[:, header.index("Fz")], cleat_run["Fz"], rtol=1e-8)


def test_bad_rig_input_is_reported(tyre):
    with pytest.raises(ValueError, match="either"):
        simulate(tyre, rdf.flat(), speed=10.0, height=0.3, load=4000.0)
    with pytest.raises(ValueError, match="speed"):
        simulate(tyre, rdf.flat(), speed=-1.0)
    with pytest.raises(ValueError, match="driven"):
        simulate(tyre, rdf.flat(), speed=10.0, omega=30.0)
    assert INDEX["omega"] == 1
