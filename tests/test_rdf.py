"""Road property files: the manual's polyline road, units, parametric obstacles, errors."""

from __future__ import annotations

import math
import re
from decimal import Decimal

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from models.errors import TyreFileError
from models.rdf import ROAD_TYPES, Road, cleat, flat, plank, read_rdf, step
from tests.conftest import PRESETS

ROADS = PRESETS / "roads"
MANUAL_ROAD = ROADS / "manual_polyline.rdf"


@pytest.fixture(scope="module")
def manual() -> Road:
    return read_rdf(MANUAL_ROAD)


def test_every_preset_road_reads_without_warnings():
    files = sorted(ROADS.glob("*.rdf"))
    assert {f.name for f in files} >= {
        "manual_polyline.rdf", "flat.rdf", "cleat_10x50mm.rdf", "cleat_20x50mm.rdf",
        "step_10mm_up_down.rdf", "plank_100mm.rdf",
    }
    for f in files:
        road = read_rdf(f)
        assert road.warnings == (), f.name
        assert road.text == f.read_text()  # kept for display
        assert road.name == f.name


def test_manual_polyline_as_printed(manual):
    assert manual.road_type == "poly_line"
    assert manual.x.size == 43  # -10000, 0 … 4.0 in steps of 0.1, 10000
    assert (manual.x[0], manual.x[-1]) == (-10000.0, 10000.0)
    assert manual.mu == 1.0 and manual.offset == 0.0 and manual.rotation == 0.0
    assert manual.units["ANGLE"] == "degree"
    assert manual.comments == ("polyline style road description",)
    assert manual.feature_range == (0.4, 3.7)


@pytest.mark.parametrize(
    ("s", "z"),
    [
        # at the printed points
        (0.5, 0.01), (1.2, 0.02), (1.9, -0.02), (2.2, -0.01), (3.0, 0.015), (3.6, 0.001),
        # halfway between printed points: the mean of the two neighbours
        (0.45, 0.005),  # 0.4: 0, 0.5: 0.01
        (1.05, 0.015),  # 1.0: 0.01, 1.1: 0.02
        (2.15, -0.015),  # 2.1: -0.02, 2.2: -0.01
        (3.05, 0.0125),  # 3.0: 0.015, 3.1: 0.01
        (1.85, -0.01),  # 1.8: 0, 1.9: -0.02
        # a quarter of the way: 0.25·(0.02 − 0) after 2.6
        (2.625, 0.005),
        # on the long sentinel segments and beyond them: level at 0
        (-5000.0, 0.0), (5000.0, 0.0), (-1e6, 0.0), (1e6, 0.0),
    ],
)
def test_manual_polyline_heights(manual, s, z):
    assert manual.height(s) == pytest.approx(z, abs=1e-15)
    assert manual.height(s, "right") == pytest.approx(z, abs=1e-15)  # both tracks equal


def test_height_is_vectorised_and_keeps_shape(manual):
    s = np.array([[0.45, 1.05], [2.15, 3.05]])
    z = manual.height(s)
    assert z.shape == (2, 2)
    np.testing.assert_allclose(z, [[0.005, 0.015], [-0.015, 0.0125]], atol=1e-15)
    assert isinstance(flat().height(3.0), np.ndarray)
    with pytest.raises(ValueError, match="track"):
        manual.height(0.0, track="middle")


def _mm_twin(text: str) -> str:
    """The manual's road with every length written in millimetres (decimal arithmetic)."""
    def mm(token: str) -> str:
        return str(Decimal(token) * 1000)

    out = []
    in_data = False
    for line in text.splitlines():
        if line.startswith("LENGTH"):
            line = "LENGTH = 'mm'"
        elif line.strip() == "(XZ_DATA)":
            in_data = True
        elif in_data and line.strip() and not line.startswith("$"):
            line = "\t".join(mm(t) for t in line.split())
        out.append(line)
    return "\n".join(out) + "\n"


def test_mm_file_equals_meter_file(manual):
    twin = read_rdf(_mm_twin(MANUAL_ROAD.read_text()), name="mm.rdf")
    assert twin.units["LENGTH"] == "mm"
    assert "\n1100.0\t20.00\t20.00\n" in twin.text  # really written in mm
    # exact conversion (text × 1/1000, rounded once) gives the very same doubles
    np.testing.assert_array_equal(twin.x, manual.x)
    np.testing.assert_array_equal(twin.z_left, manual.z_left)
    np.testing.assert_array_equal(twin.z_right, manual.z_right)


def test_cleat_preset_in_mm_equals_constructor():
    road = read_rdf(ROADS / "cleat_10x50mm.rdf")
    made = cleat(0.010, 0.050, start=1.0)
    np.testing.assert_array_equal(road.x, made.x)
    np.testing.assert_array_equal(road.z_left, made.z_left)
    assert road.parameters["HEIGHT"] == 0.01 and road.parameters["START"] == 1.0


def test_units_offset_and_rotation():
    text = """[UNITS]
LENGTH = 'mm'
ANGLE = 'degree'
[MODEL]
METHOD = '2D'
ROAD_TYPE = 'cleat'
[PARAMETERS]
OFFSET = 5
ROTATION_ANGLE_XY_PLANE = 90
MU = 0.8
HEIGHT = 20
LENGTH = 50
START = 500
"""
    road = read_rdf(text)
    assert road.rotation == pytest.approx(math.pi / 2, rel=1e-15)
    assert road.mu == 0.8
    assert road.offset == 0.005
    # OFFSET lifts the whole road: 5 mm before, 25 mm on the cleat
    assert road.height(0.0) == pytest.approx(0.005)
    assert road.height(0.52) == pytest.approx(0.025)


@pytest.mark.parametrize("make", [cleat, plank])
def test_rectangular_edges_are_exact(make):
    road = make(0.02, 0.05, start=1.0)
    before = np.nextafter(1.0, 0.0)
    end = 1.05
    just_before_end = np.nextafter(end, 0.0)
    z = road.height([before, 1.0, 1.025, just_before_end, end, 2.0])
    # high on [START, START + LENGTH): right-continuous at both edges
    np.testing.assert_array_equal(z, [0.0, 0.02, 0.02, 0.02, 0.0, 0.0])


def test_bevelled_cleat():
    road = cleat(0.01, 0.05, start=1.0, bevel=0.01)
    # ramps of 10 mm: halfway up the first (1.005 m), top from 1.01 to 1.04, halfway down
    z = road.height([1.0, 1.005, 1.01, 1.025, 1.04, 1.045, 1.05])
    np.testing.assert_allclose(z, [0.0, 0.005, 0.01, 0.01, 0.01, 0.005, 0.0], atol=1e-15)


def test_steps():
    up_down = read_rdf(ROADS / "step_10mm_up_down.rdf")
    z = up_down.height([0.99, 1.0, 2.0, 2.999, 3.0, 10.0])
    np.testing.assert_array_equal(z, [0.0, 0.01, 0.01, 0.01, 0.0, 0.0])
    up = step(0.01, start=2.0)
    np.testing.assert_array_equal(up.height([1.0, 2.0, 1e3]), [0.0, 0.01, 0.01])
    down = step(-0.02, start=0.5, length=1.0)
    np.testing.assert_array_equal(down.height([0.0, 0.5, 1.49, 1.5]), [0, -0.02, -0.02, 0])


def test_plank_preset_and_flat():
    road = read_rdf(ROADS / "plank_100mm.rdf")
    assert road.road_type == "plank"
    assert road.feature_range == (1.0, 1.1)
    assert road.height(1.05) == 0.01
    level = read_rdf(ROADS / "flat.rdf")
    assert level.feature_range is None
    np.testing.assert_array_equal(level.height(np.linspace(-100, 100, 7)), np.zeros(7))
    assert flat(mu=0.5).mu == 0.5


def test_constructor_text_is_a_road_file():
    road = cleat(0.02, 0.05, start=2.0, bevel=0.005)
    again = read_rdf(road.text)
    np.testing.assert_array_equal(again.x, road.x)
    assert "ROAD_TYPE = 'cleat'" in road.text
    assert set(ROAD_TYPES) == {"poly_line", "flat", "cleat", "plank", "step"}


def test_two_column_rows_are_both_tracks_and_tracks_can_differ():
    text = "[MODEL]\nMETHOD='2D'\nROAD_TYPE='poly_line'\n(XZ_DATA)\n0 0\n1 0.1\n"
    road = read_rdf(text)
    assert road.height(0.5, "right") == road.height(0.5, "left") == pytest.approx(0.05)
    text = "[MODEL]\nMETHOD='2D'\nROAD_TYPE='poly_line'\n(XZ_DATA)\n0 0 0\n1 0.1 -0.1\n"
    road = read_rdf(text)
    assert road.height(0.5, "right") == pytest.approx(-0.05)


_GOOD = """[MDI_HEADER]
FILE_TYPE = 'rdf'
[UNITS]
LENGTH = 'meter'
[MODEL]
METHOD = '2D'
ROAD_TYPE = 'poly_line'
[PARAMETERS]
MU = 1
(XZ_DATA)
0 0 0
1 0.01 0.01
2 0 0
"""


def _lines(text: str) -> list[str]:
    return text.splitlines()


def _replace(line_no: int, new: str) -> str:
    lines = _lines(_GOOD)
    lines[line_no - 1] = new
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize(
    ("text", "line", "key", "message"),
    [
        (_replace(7, "ROAD_TYPE = 'crg'"), 7, "ROAD_TYPE", "unknown road type"),
        (_replace(6, "METHOD = '3D'"), 6, "METHOD", "only '2D'"),
        (_replace(4, "LENGTH = 'furlong'"), 4, "LENGTH", "unknown length unit"),
        (_replace(2, "FILE_TYPE = 'tir'"), 2, "FILE_TYPE", "not 'rdf'"),
        (_replace(9, "MU = high"), 9, "MU", "needs a number"),
        (_replace(9, "MU = -1"), 9, "MU", "must not be negative"),
        (_replace(12, "1 0.01"  + " 0.01 7"), 12, "XZ_DATA", "not 'x z_left z_right'"),
        (_replace(12, "1 abc 0.01"), 12, "XZ_DATA", "not 'x z_left z_right'"),
        (_replace(13, "0.5 0 0"), 13, "XZ_DATA", "sorted"),
        (_replace(13, "2 1e+999 0"), 13, "XZ_DATA", "out of range"),
        (_replace(10, "% matlab comment"), 10, None, "not a line of a road property file"),
        (_replace(9, "MU = 'open"), 9, "MU", "not closed"),
        (_replace(9, "MU ="), 9, "MU", "has no value"),
    ],
)
def test_errors_name_line_and_key(text, line, key, message):
    with pytest.raises(TyreFileError) as info:
        read_rdf(text, name="bad.rdf")
    err = info.value
    assert err.file == "bad.rdf"
    assert err.line == line
    assert err.key == key
    assert message in err.message
    assert str(err).startswith(f"bad.rdf:{line}: ")


@pytest.mark.parametrize(
    ("text", "line", "key", "message"),
    [
        ("[MODEL]\nMETHOD='2D'\nROAD_TYPE='cleat'\n[PARAMETERS]\nLENGTH=0.05\nSTART=1\n",
         4, "HEIGHT", "missing"),
        ("[MODEL]\nMETHOD='2D'\nROAD_TYPE='cleat'\n[PARAMETERS]\nHEIGHT=0.01\n"
         "LENGTH=0.05\nSTART=1\nBEVEL=0.03\n", 8, "BEVEL", "LENGTH/2"),
        ("[MODEL]\nMETHOD='2D'\nROAD_TYPE='plank'\n[PARAMETERS]\nHEIGHT=0.01\n"
         "LENGTH=-0.1\nSTART=1\n", 6, "LENGTH", "positive"),
        ("[MODEL]\nMETHOD='2D'\n", 1, "ROAD_TYPE", "missing"),
        ("[MODEL]\nMETHOD='2D'\nROAD_TYPE='poly_line'\n", 1, "XZ_DATA", "needs an (XZ_DATA)"),
        ("ROAD_TYPE='flat'\n", 1, "ROAD_TYPE", "before any [SECTION]"),
        ("$ only a comment\n\n", None, None, "no [SECTION]"),
    ],
)
def test_parametric_and_structural_errors(text, line, key, message):
    with pytest.raises(TyreFileError) as info:
        read_rdf(text, name="bad.rdf")
    err = info.value
    assert (err.line, err.key) == (line, key)
    assert message in err.message


def test_missing_file_is_a_tyre_file_error(tmp_path):
    with pytest.raises(TyreFileError, match="cannot read road file"):
        read_rdf(tmp_path / "nope.rdf")


def test_warnings_for_repeats_and_unknown_parameters():
    text = _GOOD.replace("MU = 1\n", "MU = 1\nMU = 0.9\nSPEED_BUMP = 3\n")
    road = read_rdf(text, name="w.rdf")
    assert road.mu == 0.9
    assert any(re.match(r"w\.rdf:10: \[PARAMETERS\] MU repeated", w) for w in road.warnings)
    assert any("SPEED_BUMP" in w and "w.rdf:11:" in w for w in road.warnings)
    assert road.parameters["SPEED_BUMP"] == 3.0


def test_crlf_and_trailing_comments():
    text = _GOOD.replace("MU = 1", "MU = 0.7   $ wet").replace("\n", "\r\n")
    road = read_rdf(text.encode())
    assert road.mu == 0.7 and road.x.size == 3


@settings(max_examples=60, deadline=None)
@given(
    st.lists(
        st.tuples(st.floats(-10, 10), st.floats(-0.1, 0.1)), min_size=1, max_size=12
    ),
    st.lists(st.floats(-20, 20), min_size=1, max_size=20),
)
def test_height_stays_within_the_polyline_and_hits_its_points(points, s):
    points.sort(key=lambda p: p[0])
    x = np.array([p[0] for p in points])
    z = np.array([p[1] for p in points])
    road = Road(name="r", road_type="poly_line", x=x, z_left=z, z_right=z)
    h = road.height(np.array(s))
    assert np.all(h >= z.min() - 1e-15) and np.all(h <= z.max() + 1e-15)
    # at a point the height is that point's (the last one of equal x: right-continuous)
    last_of_equal = np.searchsorted(x, x, side="right") - 1
    np.testing.assert_allclose(road.height(x), z[last_of_equal], atol=1e-15)


_MUTATION = st.tuples(
    st.sampled_from(["replace", "delete", "insert", "duplicate_line", "drop_line"]),
    st.integers(min_value=0, max_value=10_000),
    st.sampled_from(list("0123456789.-+eE=[](){}'\"$! \tXZ_\n")),
)


@settings(max_examples=150, deadline=None)
@given(st.lists(_MUTATION, min_size=1, max_size=6))
def test_fuzzed_road_files_raise_only_tyre_file_errors(mutations):
    text = MANUAL_ROAD.read_text()
    for op, pos, char in mutations:
        i = pos % max(len(text), 1)
        lines = text.splitlines(keepends=True)
        j = pos % len(lines)
        if op == "replace":
            text = text[:i] + char + text[i + 1 :]
        elif op == "delete":
            text = text[:i] + text[i + 1 :]
        elif op == "insert":
            text = text[:i] + char + text[i:]
        elif op == "duplicate_line":
            text = "".join(lines[: j + 1] + lines[j:])
        elif len(lines) > 1:
            text = "".join(lines[:j] + lines[j + 1 :])
    try:
        road = read_rdf(text + "\n", name="fuzz.rdf")
    except TyreFileError as err:
        assert err.file == "fuzz.rdf"
        return
    assert road.x.ndim == 1 and np.all(np.diff(road.x) >= 0)
    assert np.all(np.isfinite(road.height(np.linspace(-1, 5, 11))))


def test_a_cleat_of_1e300_mm_is_refused() -> None:
    text = (PRESETS / "roads" / "cleat_10x50mm.rdf").read_text()
    huge = re.sub(r"(?m)^HEIGHT( *)= *\S+", r"HEIGHT\1= 1e300", text)
    assert huge != text
    with pytest.raises(TyreFileError, match="a road height is at most 10 m") as err:
        read_rdf(huge, name="huge.rdf")
    assert err.value.key == "HEIGHT" and err.value.line is not None
    with pytest.raises(TyreFileError, match="distance is at most"):
        read_rdf(re.sub(r"(?m)^START( *)= *\S+", r"START\1= 1e300", text), name="far.rdf")
