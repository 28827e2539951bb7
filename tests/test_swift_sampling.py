"""Road sampling for SWIFT (issue 10): vertical edges are steps, not features; roads with
features shorter than twice ROAD_INCREMENT are sampled at 0.01 m, said in one line, unless
an increment is given; the run records the increment used."""

from __future__ import annotations

import numpy as np
import pytest

from explorer.cli import main
from models import load_tyre, rdf
from models.errors import TyreFileError
from models.swift.road import EffectiveRoad, choose_increment, shortest_feature
from models.swift.simulate import simulate
from tests.conftest import MANUAL_TYRE, PRESETS

CLEAT = PRESETS / "roads" / "cleat_10x50mm.rdf"


@pytest.fixture(scope="module")
def tyre():
    return load_tyre(MANUAL_TYRE)  # ROAD_INCREMENT = 0.1 m


def polyline(rows: list[tuple[float, float]]) -> str:
    data = "\n".join(f"{x!r} {z!r} {z!r}" for x, z in rows)
    return ("[MDI_HEADER]\nFILE_TYPE = 'rdf'\nFILE_VERSION = 5.00\nFILE_FORMAT = 'ASCII'\n"
            "[UNITS]\nLENGTH = 'meter'\n[MODEL]\nMETHOD = '2D'\nROAD_TYPE = 'poly_line'\n"
            f"[PARAMETERS]\nMU = 1\n(XZ_DATA)\n{data}\n")


def test_vertical_edges_are_steps_not_features(tyre):
    """A 0.3 m plateau with vertical edges (x repeated, and one written x, x + 1 µm as some
    tools do to keep x increasing): its only feature is 300 mm long; nothing to say at the
    file's 0.1 m."""
    for gap in (0.0, 1e-6):
        road = rdf.read_rdf(polyline([(0.0, 0.0), (1.0, 0.0), (1.0 + gap, 0.01),
                                      (1.3, 0.01), (1.3 + gap, 0.0), (5.0, 0.0)]).encode())
        assert shortest_feature(road) == pytest.approx(0.3, abs=2e-6)
        sampling = choose_increment(road, tyre)
        assert sampling.increment == pytest.approx(0.1) and sampling.note is None
    # a ramp is a feature of its run, a bevelled cleat's shortest one its bevel
    ramp = rdf.read_rdf(polyline([(0.0, 0.0), (1.0, 0.0), (1.12, 0.01), (5.0, 0.01)]).encode())
    assert shortest_feature(ramp) == pytest.approx(0.12)
    assert shortest_feature(rdf.cleat(0.01, 0.1, bevel=0.02)) == pytest.approx(0.02)
    assert shortest_feature(rdf.flat()) is None


def test_short_features_are_sampled_at_a_centimetre_and_said_once(tyre):
    road = rdf.read_rdf(CLEAT)
    sampling = choose_increment(road, tyre)
    assert sampling.increment == 0.01 and not sampling.requested
    assert sampling.note.count("\n") == 0
    assert "50 mm" in sampling.note and "0.01 m" in sampling.note
    # given: used as given (the coarse hold is said), or nothing to say
    given = choose_increment(road, tyre, 0.1)
    assert given.increment == 0.1 and "misses or stretches" in given.note
    assert choose_increment(road, tyre, 0.01).note is None
    raised = choose_increment(road, tyre, 0.001)
    assert raised.increment == 0.01 and "raised" in raised.note
    # a 150 mm plank at 0.1 m: shorter than twice the increment, sampled finer too
    plank = rdf.plank(0.01, 0.15, start=1.02)
    assert choose_increment(plank, tyre).increment == 0.01
    assert choose_increment(rdf.plank(0.01, 0.25), tyre).increment == pytest.approx(0.1)
    # road data on the increment's grid (the manual's polyline, 0.1 m data at 0.1 m, or a
    # 100 mm plank from 1.0 to 1.1 m): the hold reproduces it, the file's value stays
    manual = rdf.read_rdf(PRESETS / "roads" / "manual_polyline.rdf")
    for road in (manual, rdf.plank(0.01, 0.1, start=1.0)):
        on_grid = choose_increment(road, tyre)
        assert on_grid.increment == pytest.approx(0.1) and on_grid.note is None


def test_the_run_records_the_increment_and_says_why(tyre):
    road = rdf.read_rdf(CLEAT)
    run = simulate(tyre, road, speed=10.0, duration=0.02, x0=0.5)
    assert run.increment == 0.01
    assert run.notes[0] == choose_increment(road, tyre).note
    given = simulate(tyre, road, speed=10.0, duration=0.02, x0=0.5, increment=0.01)
    assert given.increment == 0.01 and not given.notes


def test_envelope_cli_samples_short_features_finely_and_says_so(tmp_path, capsys):
    out = tmp_path / "env.csv"
    assert main(["envelope", str(MANUAL_TYRE), "--road", str(CLEAT), "-o", str(out)]) == 0
    err = capsys.readouterr().err
    notes = [line for line in err.splitlines() if ": note: " in line]
    assert len(notes) == 1 and "sampled every 0.01 m" in notes[0]
    assert "increment 0.01 m" in err
    w = np.loadtxt(out, delimiter=",", skiprows=1)[:, 3]
    assert w.max() == pytest.approx(0.0064, abs=0.0003)  # the 10 × 50 mm cleat at 0.01 m
    assert main(["envelope", str(MANUAL_TYRE), "--road", str(CLEAT), "-o", str(out),
                 "--increment", "0.1"]) == 0
    err = capsys.readouterr().err
    assert "increment 0.1 m" in err and "sampled every 0.01 m" not in err


def test_a_step_as_high_as_the_radius_is_refused(tyre):
    with pytest.raises(TyreFileError, match="not less than the tyre's radius"):
        EffectiveRoad(rdf.step(0.35, start=1.0), tyre, 0.01)
    env = EffectiveRoad(rdf.step(0.04, start=1.0), tyre, 0.01)  # 40 mm > 10 % of R0
    assert any("validated" in n for n in env.notes)
    assert not EffectiveRoad(rdf.step(0.02, start=1.0), tyre, 0.01).notes


def test_no_contact_length_filter_is_said(tyre):
    no_filter = tyre.with_params(FLT_A=0.0)
    run = simulate(no_filter, rdf.flat(), speed=10.0, duration=0.005)
    assert any("FLT_A" in n for n in run.notes)
    assert not any("FLT_A" in n for n in simulate(tyre, rdf.flat(), speed=10.0,
                                                  duration=0.005).notes)
