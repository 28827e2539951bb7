"""[UNITS]: a file in mm/deg/kN/gram/ms loads to the same SI values as its SI twin, and
edits are written back in the file's own units. Expected values are worked out by hand."""

from __future__ import annotations

import math
from fractions import Fraction

import pytest

from models.tir import read_tir
from models.tir.numbers import number_text, to_si
from models.tir.unit_names import UNIT_FACTORS, unit_factor

SI_TWIN = """\
[UNITS]
LENGTH = 'meter'
FORCE = 'newton'
ANGLE = 'radians'
MASS = 'kg'
TIME = 'second'
[MODEL]
LONGVL = 16.7
[DIMENSION]
UNLOADED_RADIUS = 0.3135
WIDTH = 0.205
[VERTICAL]
VERTICAL_STIFFNESS = 200000
VERTICAL_DAMPING = 50
FNOMIN = 4000
[INERTIA]
MASS = 9.3
[SLIP_ANGLE_RANGE]
ALPMIN = -1.5
[LATERAL_COEFFICIENTS]
PKY1 = -22.1
PDY3 = 4.5
[DEFLECTION_LOAD_CURVE]
{pen fz}
0.0 0.0
0.01 2500
"""

# The same tyre in other units, every number converted by hand:
# 0.3135 m = 313.5 mm; 200000 N/m = 0.2 kN/mm; 50 N·s/m = 0.05 kN·ms/mm (kN·ms/mm =
# 1000 N · 0.001 s / 0.001 m = 1000 N·s/m); 16.7 m/s = 16.7 mm/ms; 9.3 kg = 9300 gram;
# -1.5 rad stays: the angle is written in degrees as -85.94366926962348 (see below).
MM_TWIN = """\
[UNITS]
LENGTH = 'mm'
FORCE = 'kN'
ANGLE = 'degree'
MASS = 'gram'
TIME = 'ms'
[MODEL]
LONGVL = 16.7
[DIMENSION]
UNLOADED_RADIUS = 313.5
WIDTH = 205
[VERTICAL]
VERTICAL_STIFFNESS = 0.2
VERTICAL_DAMPING = 0.05
FNOMIN = 4
[INERTIA]
MASS = 9300
[SLIP_ANGLE_RANGE]
ALPMIN = -85.94366926962348
[LATERAL_COEFFICIENTS]
PKY1 = -22.1
PDY3 = 4.5
[DEFLECTION_LOAD_CURVE]
{pen fz}
0.0 0.0
10 2.5
"""


def test_twins_load_to_the_same_si_values():
    si, mm = read_tir(SI_TWIN), read_tir(MM_TWIN)
    assert mm.numeric_params() == si.numeric_params()
    assert mm.tables() == si.tables() == {"DEFLECTION_LOAD_CURVE": [[0.0, 0.0], [0.01, 2500.0]]}


def test_degrees_to_radians_by_hand():
    # 85.94366926962348° · π/180 = 1.5 rad (85.94366926962348 = 1.5·180/π to 16 digits)
    doc = read_tir(MM_TWIN)
    assert doc.value("ALPMIN") == -1.5
    assert read_tir("[UNITS]\nANGLE='deg'\n[SLIP_ANGLE_RANGE]\nALPMAX = 180\n").value(
        "ALPMAX") == math.pi


def test_conversions_are_reported():
    doc = read_tir(MM_TWIN)
    assert doc.entry("UNLOADED_RADIUS").conversion.file_unit == "mm"
    assert doc.entry("UNLOADED_RADIUS").conversion.si_unit == "m"
    assert doc.entry("UNLOADED_RADIUS").factor == 0.001
    assert doc.entry("VERTICAL_STIFFNESS").conversion.file_unit == "kN/mm"
    assert doc.entry("VERTICAL_STIFFNESS").conversion.si_unit == "N/m"
    assert doc.entry("VERTICAL_STIFFNESS").factor == 1e6
    assert doc.entry("VERTICAL_DAMPING").factor == 1000.0
    assert doc.entry("LONGVL").factor == 1.0  # mm/ms = m/s
    assert str(doc.entry("UNLOADED_RADIUS").conversion) == "mm -> m (x 0.001)"


def test_dimensionless_coefficients_are_untouched():
    doc = read_tir(MM_TWIN)
    assert doc.value("PKY1") == -22.1
    assert doc.value("PDY3") == 4.5  # an angle coefficient inside the formulas: 1/rad, as is
    assert doc.entry("PKY1").conversion.is_identity


def test_imperial_units_by_hand():
    text = ("[UNITS]\nLENGTH = 'inch'\nFORCE = 'lbf'\nMASS = 'lbm'\n"
            "[DIMENSION]\nUNLOADED_RADIUS = 12\n"
            "[VERTICAL]\nFNOMIN = 1000\nVERTICAL_STIFFNESS = 1000\n[INERTIA]\nMASS = 20\n")
    doc = read_tir(text)
    assert doc.value("UNLOADED_RADIUS") == 0.3048  # 12 in = 1 ft = 0.3048 m exactly
    assert doc.value("FNOMIN") == 4448.2216152605  # 1000 · 0.45359237 kg · 9.80665 m/s²
    # 1000 lbf/in = 4448.2216152605 N / 0.0254 m = 175126.835246476... N/m
    assert doc.value("VERTICAL_STIFFNESS") == pytest.approx(175126.83524647638, rel=1e-15)
    assert doc.value("MASS") == 9.0718474  # 20 · 0.45359237 kg


def test_feet_km_hour_cm():
    doc = read_tir("[UNITS]\nLENGTH = 'foot'\n[DIMENSION]\nWIDTH = 1\n")
    assert doc.value("WIDTH") == 0.3048
    doc = read_tir("[UNITS]\nLENGTH = 'km'\nTIME = 'hour'\n[MODEL]\nLONGVL = 36\n")
    assert doc.value("LONGVL") == 10.0  # 36 km/h = 10 m/s
    doc = read_tir("[UNITS]\nLENGTH = 'cm'\n[DIMENSION]\nUNLOADED_RADIUS = 31.35\n")
    assert doc.value("UNLOADED_RADIUS") == 0.3135


@pytest.mark.parametrize(("quantity", "name", "factor"), [
    ("length", "Meter", 1), ("length", "MM", Fraction(1, 1000)), ("length", "inches",
     Fraction(254, 10000)), ("angle", "Radians", 1), ("angle", "degrees", None),
    ("force", "N", 1), ("force", "kN", 1000), ("mass", "gram", Fraction(1, 1000)),
    ("mass", "pound_mass", Fraction(45359237, 10**8)), ("time", "sec", 1),
    ("time", "ms", Fraction(1, 1000)), ("time", "hour", 3600),
])
def test_unit_names_case_insensitive(quantity, name, factor):
    got = unit_factor(quantity, name)
    if factor is None:
        assert float(got) == math.pi / 180
    else:
        assert got == factor


def test_saving_an_edit_writes_file_units():
    doc = read_tir(MM_TWIN)
    out = doc.with_values({"UNLOADED_RADIUS": 0.32, "VERTICAL_STIFFNESS": 250000.0,
                           "FNOMIN": 4500.0, "MASS": 9.5, "ALPMIN": -math.pi / 2,
                           "VERTICAL_DAMPING": 75.0})
    text = out.text()
    assert "UNLOADED_RADIUS = 320.0\n" in text  # the old text 313.5 had a point: kept
    assert "VERTICAL_STIFFNESS = 0.25\n" in text
    assert "FNOMIN = 4.5\n" in text
    assert "MASS = 9500\n" in text
    assert "ALPMIN = -90.0\n" in text  # π/2 rad: the shortest text re-reading to it is 90°
    assert "VERTICAL_DAMPING = 0.075\n" in text
    assert out.value("ALPMIN") == -math.pi / 2


def test_shortest_text_reloads_exactly():
    # 0.1 + 0.2 = 0.3000000000000000444… m: in mm 300.0000000000000444…, and the doubles
    # next to it are 5.55e-17 m away, so 17 digits (…04) are needed and enough.
    mm = UNIT_FACTORS["length"]["mm"]
    deg = UNIT_FACTORS["angle"]["degree"]
    for value, factor, text in [(0.3135, mm, "313.5"), (0.1 + 0.2, mm, "300.00000000000004"),
                                (math.pi, deg, "180"), (1e-7, 1, "1e-07"), (0.0, mm, "0")]:
        assert number_text(value, Fraction(factor)) == text
        assert to_si(text, Fraction(factor)) == value


def test_non_si_units_appear_in_the_units_mapping():
    assert read_tir(MM_TWIN).units["FORCE"] == "kN"
    assert read_tir(MM_TWIN).unit_names == {"length": "mm", "force": "kN", "angle": "degree",
                                            "mass": "gram", "time": "ms"}
