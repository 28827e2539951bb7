"""Issue 10, physics: the rulings of ../shared/notes/swift.md and results that look like SWIFT.

- the speed term of (220) for a SWIFT-Tyre 1.0 file is (Q_V2/Ω0)·|Ω̄| (file value kept;
  MF-Tyre 6.x files as written);
- no guard acts on the example tyre over the preset roads at 1–40 m/s;
- the example tyre on the fixed-height rig at its default height, 0.01 m increment: a
  cleat's peak axle load a few kN above static, Fx both ways, ringing near the in-plane belt
  frequency that decays, no lift-off at 20 m/s, bounded peaks (the code taken before the
  ruling gave 15 kN axle / 38 kN contact over the 10 mm step at 20 m/s,
  /work/helpers/swift-before.txt), a default height nearly independent of speed.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from explorer.cli import main
from models import load_tyre, rdf
from models.swift import SwiftParameters, effective_q_v2, guards
from models.swift.simulate import simulate
from tests.conftest import MANUAL_TYRE, PRESETS, SHARED

ROADS = PRESETS / "roads"
OMEGA0 = 16.667 / 0.3135  # (200) of the example file: LONGVL/UNLOADED_RADIUS [rad/s]


@pytest.fixture(scope="module")
def tyre():
    return load_tyre(MANUAL_TYRE)


# --- the speed term of (220) -------------------------------------------------------------------
def test_speed_term_of_a_swift_10_file_carries_omega0(tyre):
    p = SwiftParameters.from_params(tyre)
    assert tyre.params["Q_V2"] == 2.4892 and p.q_v2_file == 2.4892  # the file as written
    assert p.q_v2 == pytest.approx(2.4892 / OMEGA0, rel=1e-12)  # 0.046821
    assert effective_q_v2(tyre) == pytest.approx(0.046821, abs=1e-6)
    assert effective_q_v2(tyre.document) == effective_q_v2(tyre)
    # 20 m/s free rolling: Ω̄ ≈ 20/(R_e·Ω0) ≈ 1.23, so (220) is ≈ 5.8 % stiffer, not 4×
    from models.swift.vertical import load_factor
    assert load_factor(20.0 / 0.306, 0.0, 0.0, p) == pytest.approx(1.0575, abs=2e-3)


def test_speed_term_of_an_mf6_file_is_used_as_written():
    folder = SHARED / "tyre-files" / "tir6"
    files = sorted(folder.glob("*.tir")) if folder.is_dir() else []
    if not files:
        pytest.skip(f"no MF-Tyre 6.x file to read: {folder} is absent")
    checked = 0
    for file in files:
        mf6 = load_tyre(file)
        if "Q_V2" in mf6.params:
            assert effective_q_v2(mf6) == mf6.params["Q_V2"]  # already normalised
            assert effective_q_v2(mf6.document) == mf6.params["Q_V2"]
            # whatever model it is run as: read as SWIFT-Tyre 1.0, still as written
            as_swift = load_tyre(file, model="SWIFT-Tyre 1.0")
            assert effective_q_v2(as_swift) == mf6.params["Q_V2"]
            checked += 1
    assert checked


def test_check_json_shows_the_effective_coefficient(capsys):
    assert main(["check", "--json", str(MANUAL_TYRE)]) == 0
    payload = json.loads(capsys.readouterr().out)
    q = payload["effective"]["Q_V2"]
    assert q["file"] == 2.4892 and q["effective"] == pytest.approx(2.4892 / OMEGA0)
    assert "Ω0" in q["reading"]
    assert payload["parameters"]["Q_V2"] == 2.4892


def test_default_height_barely_moves_with_speed(tyre):
    """The loaded radius carrying FNOMIN: with Q_V2 as printed it rose by ≈ 10 mm from
    standstill to 10 m/s; with the ruling by at most 3 mm between 1 and 30 m/s."""
    heights = [simulate(tyre, rdf.flat(), speed=v, duration=0.002).rig.height
               for v in (1.0, 5.0, 10.0, 20.0, 30.0)]
    assert max(heights) - min(heights) <= 0.003, heights


# --- no guard acts on the presets ------------------------------------------------------------
@pytest.mark.parametrize("speed", [1.0, 10.0, 20.0, 40.0])
def test_no_guard_acts_on_the_presets(tyre, speed):
    """The example tyre on the fixed-height rig at its default height over the preset
    obstacles. (The manual's polyline road is left out: its 20 mm dips, sampled at 0.01 m,
    throw the tyre off the road from 10 m/s, and near that lift-off the floors of σc and
    m and the root blend of (231) act — reported, see the next test.)"""
    for name in ("cleat_10x50mm.rdf", "cleat_20x50mm.rdf", "step_10mm_up_down.rdf",
                 "plank_100mm.rdf", "flat.rdf"):
        road = rdf.read_rdf(ROADS / name)
        start, end = road.feature_range or (1.0, 1.0)
        travel = min(end - start + 0.8, 1.2) if speed == 1.0 else end - start + 0.8
        run = simulate(tyre, road, speed=speed, duration=travel / speed, x0=start - 0.4)
        assert not np.any(run.guard_masks), (name, run.notes)
        assert not [n for n in run.notes if n.startswith("guard")], (name, run.notes)
        assert run["Fn"].min() > 0.0, (name, "lift-off")


def test_a_guard_that_acts_is_reported_with_its_time_span(tyre):
    """A rim driven far too fast (wheel spin) slides the patch fully: the adhesion level of
    (232) sits on its floor, and the run says when and where."""
    nominal = simulate(tyre, rdf.flat(), speed=10.0, duration=0.002)
    run = simulate(tyre, rdf.read_rdf(ROADS / "cleat_10x50mm.rdf"), speed=10.0,
                   duration=0.05, x0=0.5, spin="driven", omega=nominal["omega"][0] * 1.3)
    bit = 1 << guards.ADHESION_FLOOR
    assert np.all(run.guard_masks[1:] & bit)
    (line,) = [n for n in run.notes if "ADHESION_MIN" in n]
    assert line.startswith("guard acted:") and "t 0.000–0.050 s (x 0.500–1.000 m)" in line


def test_guards_near_a_lift_off_are_reported(tyre):
    road = rdf.read_rdf(ROADS / "manual_polyline.rdf")
    run = simulate(tyre, road, speed=20.0, duration=0.15, x0=0.5)
    lost = [n for n in run.notes if "lost contact" in n]
    acted = [n for n in run.notes if n.startswith("guard acted:")]
    assert lost and acted and run["Fn"].min() == 0.0
    assert all(" s (x " in n for n in lost + acted)  # each with its time and place
    assert np.any(run.guard_masks)


# --- results that look like SWIFT ----------------------------------------------------------
def rig_run(tyre, name, speed, x1=2.0, duration=None):
    road = rdf.read_rdf(ROADS / name)
    return simulate(tyre, road, speed=speed, x0=0.5, increment=0.01,
                    duration=duration or (x1 - 0.5) / speed)


def test_cleat_at_10_m_s_peaks_swings_and_rings_at_the_belt_frequency(tyre):
    run = rig_run(tyre, "cleat_10x50mm.rdf", 10.0, duration=0.25)
    d = run.data
    static = d["Fz_axle"][0]
    assert 1000.0 < d["Fz_axle"].max() - static < 5000.0  # a few kN above static
    assert d["Fx_axle"].min() < -300.0 and d["Fx_axle"].max() > 300.0  # both ways
    # ringing after the cleat (the axle passes its end, 1.05 m, at t = 0.055 s): the
    # frequency from the zero crossings of the axle load about its final value
    after = d["t"] > 0.07
    t, y = d["t"][after], d["Fz_axle"][after] - d["Fz_axle"][-1]
    crossings = t[np.flatnonzero(np.diff(np.sign(y)) != 0)]
    half_periods = np.diff(crossings[:11])
    frequency = 1.0 / (2.0 * half_periods.mean())
    assert 65.0 < frequency < 85.0, frequency  # measured 70 Hz (belt: 74 Hz on a fixed rim)
    p = SwiftParameters.from_params(tyre)
    assert abs(frequency - p.belt_frequencies()["in-plane translation"]) < 10.0
    # it decays: the swing of the second 40 ms after the cleat is below half the first's
    first, second = (y[(t >= a) & (t < a + 0.04)] for a in (0.07, 0.11))
    assert np.ptp(second) < 0.5 * np.ptp(first)


def test_no_lift_off_over_the_10mm_cleat_at_20_m_s(tyre):
    run = rig_run(tyre, "cleat_10x50mm.rdf", 20.0)
    assert run["Fn"].min() > 0.5 * run["Fn"][0]
    assert not any("lost contact" in n for n in run.notes)


def test_peaks_at_20_m_s_stay_bounded(tyre):
    """Before the ruling: 15.0 kN (axle) / 37.9 kN (contact) over the step, 23.6 / 53.2 kN
    over the 20 mm cleat."""
    step = rig_run(tyre, "step_10mm_up_down.rdf", 20.0, x1=2.5)
    assert step["Fz_axle"].max() <= 10000.0 and step["Fz"].max() <= 10000.0
    cleat = rig_run(tyre, "cleat_20x50mm.rdf", 20.0)
    assert cleat["Fz_axle"].max() <= 12000.0 and cleat["Fz"].max() <= 12000.0
    assert cleat["Fn"].min() > 0.0


# --- the swift command: notes and refusals ---------------------------------------------------
def test_swift_cli_prints_the_notes_and_writes_them_in_the_csv(tmp_path, capsys):
    out = tmp_path / "sim.csv"
    assert main(["swift", str(MANUAL_TYRE), "--road", str(ROADS / "cleat_10x50mm.rdf"),
                 "--speed", "10", "--duration", "0.05", "--output", str(out),
                 "--spin", "driven", "--omega", "45"]) == 0
    err = capsys.readouterr().err
    header = [line for line in out.read_text().splitlines() if line.startswith("# note:")]
    assert any("sampled every 0.01 m" in line for line in header)  # the file says 0.1 m
    assert any("guard acted" in line for line in header)
    assert any("default axle height" in line for line in header)
    for line in header:
        assert line.removeprefix("# note: ") in err
    assert "# road_increment: 0.01 m" in out.read_text()


@pytest.mark.parametrize(("option", "value", "message"), [
    ("--load", "-4000", "--load must be a positive force"),
    ("--wheel-inertia", "-1", "--wheel-inertia must be ≥ 0"),
    ("--height", "-0.3", "at or below the road"),
])
def test_swift_cli_refuses_negative_inputs(tmp_path, capsys, option, value, message):
    assert main(["swift", str(MANUAL_TYRE), "--road", str(ROADS / "cleat_10x50mm.rdf"),
                 "--speed", "10", "--duration", "0.05", "--output", str(tmp_path / "x.csv"),
                 option, value]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert not (tmp_path / "x.csv").exists()


def test_swift_over_a_spike_is_refused_not_a_zero_division(tmp_path, capsys):
    spike = SHARED / "malformed" / "rdf" / "poly_spike.rdf"
    if not spike.exists():
        pytest.skip(f"no spike road to read: {spike} is absent")
    for speed in ("1", "5", "20"):
        code = main(["swift", str(MANUAL_TYRE), "--road", str(spike), "--speed", speed,
                     "--duration", "0.2", "--output", str(tmp_path / "x.csv")])
        err = capsys.readouterr().err
        assert code == 2 and "poly_spike.rdf: the road steps by 5000 mm" in err, err


def test_default_height_carries_fnomin_with_a_slip_angle_and_camber(tyre):
    """The default height is solved with the axle pressed by FNOMIN in steady rolling at the
    run's own slip angle and camber, so it carries FNOMIN there too (no note); a rim driven
    at another spin than the free-rolling one does not, and the run says so."""
    import math

    run = simulate(tyre, rdf.flat(), speed=15.0, duration=0.01,
                   slip_angle=math.radians(6.0), camber=math.radians(3.0))
    assert abs(run["Fy"][0]) > 2000.0
    assert run["Fn"][0] == pytest.approx(4000.0, rel=1e-6)
    assert not any("default axle height" in n for n in run.notes)
    driven = simulate(tyre, rdf.flat(), speed=15.0, duration=0.01, spin="driven",
                      omega=run["omega"][0] * 1.1)
    (note,) = [n for n in driven.notes if "default axle height" in n]
    assert f"carries {driven['Fn'][0]:.0f} N" in note
