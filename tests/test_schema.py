"""The parameter schema against the manual's tables, written out here by hand."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from models import units
from models.schema import (
    ALIASES,
    PARAMETERS,
    ModelKind,
    ParamSpec,
    defaults,
    find,
    lookup,
    needed,
    parameters_for,
    scaling_factors,
)
from tests.conftest import MANUAL_TYRE, PRESETS

MF, MC, SWIFT = ModelKind.MF52, ModelKind.MC11, ModelKind.SWIFT10

# Tables 6, 7, 8 (MF-Tyre 5.2), transcribed from the manual.
TABLE_6 = ["LFZO", "LCX", "LMUX", "LEX", "LKX", "LHX", "LVX", "LGAX", "LCY", "LMUY", "LEY",
           "LKY", "LHY", "LVY", "LGAY", "LTR", "LRES", "LGAZ", "LMX", "LVMX", "LMY"]
TABLE_7 = ["LXAL", "LYKA", "LVYKA", "LS"]
TABLE_8 = ["LSGKP", "LSGAL", "LGYR"]
# Tables 28, 29, 30 (MF-MCTyre 1.1).
TABLE_28 = ["LFZO", "LCX", "LMUX", "LEX", "LKX", "LVX", "LGAX", "LCY", "LMUY", "LEY", "LKY",
            "LCC", "LKC", "LEC", "LHY", "LGAY", "LTR", "LRES", "LGAZ", "LMX", "LVMX", "LMY"]
TABLE_29 = ["LXAL", "LYKA", "LKYKA", "LS"]
TABLE_30 = ["LSGKP", "LSGAL", "LGYR"]


def _groups(tables: tuple[list[str], list[str], list[str]]) -> dict[str, str]:
    pure, combined, transient = tables
    return (
        dict.fromkeys(pure, "pure slip")
        | dict.fromkeys(combined, "combined slip")
        | dict.fromkeys(transient, "transient")
    )


@pytest.mark.parametrize(
    ("model", "expected"),
    [
        (MF, _groups((TABLE_6, TABLE_7, TABLE_8))),
        (SWIFT, _groups((TABLE_6, TABLE_7, TABLE_8))),  # Table 53: "MF-Tyre"
        (MC, _groups((TABLE_28, TABLE_29, TABLE_30))),
    ],
)
def test_scaling_factors_are_exactly_the_tables_with_their_groups(model, expected):
    got = {spec.key: spec.group for spec in scaling_factors(model)}
    assert got == expected
    for spec in scaling_factors(model):
        assert spec.section == "SCALING_COEFFICIENTS"
        assert spec.default == 1.0, spec.key  # note: a missing λ is 1
        assert spec.dimension.is_dimensionless


def test_table_counts():
    assert len(TABLE_6) + len(TABLE_7) + len(TABLE_8) == 28
    assert len(TABLE_28) + len(TABLE_29) + len(TABLE_30) == 29


def test_mc_only_and_mf_only_keys():
    mc_only = ["PCY2", "PEY5", "PKY4", "PKY5", "PKY6", "PKY7", "QDZ10", "QDZ11", "RBX3",
               "RBY4", "PTY3", "LCC", "LKC", "LEC", "LKYKA"]
    for key in mc_only:
        spec = find(key)
        assert spec is not None, key
        assert MC in spec.models and MF not in spec.models, key  # MF 6.x reads some too
    # In Tables 9–17 but not in 31–39 / 28–30: S_Hx comes from (125), S_Ht = 0 (153), …
    mf_only = ["PHX1", "PHX2", "PHY2", "PHY3", "PVY1", "PVY2", "PVY3", "PVY4", "QBZ10",
               "LHX", "LVY", "LVYKA"]
    for key in mf_only:
        spec = find(key)
        assert spec is not None, key
        assert MC not in spec.models and MF in spec.models and SWIFT in spec.models, key


def test_mc_reading_of_shared_keys():
    pdy2 = find("PDY2")
    assert "load" in pdy2.explanation  # (34): linear in df_z
    assert "Exponent" in pdy2.for_model(MC).explanation  # (133): exp(p_Dy2·df_z)
    # (135): PKY2 multiplies the arctan, PKY3 divides the load; neither may be 0.
    assert find("PKY2").for_model(MC).default == 2.0
    assert find("PKY3").default == 0.0
    assert find("PKY3").for_model(MC).default != 0.0
    assert find("PTY3").default != 0.0  # (190): denominator
    # The camber range must not clip a motorcycle at 50°.
    assert find("CAMMAX").for_model(MC).default > 0.9
    assert find("CAMMIN").for_model(MC).default < -0.9
    assert find("CAMMAX").default == pytest.approx(0.2619)
    # A model without a variant gets the spec itself back.
    spec = find("LMUY")
    assert spec.for_model(MF) is spec


@pytest.mark.parametrize(
    ("key", "section", "dimension"),
    [
        ("UNLOADED_RADIUS", "DIMENSION", units.LENGTH),
        ("WIDTH", "DIMENSION", units.LENGTH),
        ("RIM_RADIUS", "DIMENSION", units.LENGTH),
        ("RIM_WIDTH", "DIMENSION", units.LENGTH),
        ("ASPECT_RATIO", "DIMENSION", units.DIMENSIONLESS),
        ("ROAD_INCREMENT", "MODEL", units.LENGTH),
        ("LONGVL", "MODEL", units.SPEED),
        ("VXLOW", "MODEL", units.SPEED),
        ("ALPMIN", "SLIP_ANGLE_RANGE", units.ANGLE),
        ("ALPMAX", "SLIP_ANGLE_RANGE", units.ANGLE),
        ("CAMMIN", "INCLINATION_ANGLE_RANGE", units.ANGLE),
        ("CAMMAX", "INCLINATION_ANGLE_RANGE", units.ANGLE),
        ("KPUMIN", "LONG_SLIP_RANGE", units.DIMENSIONLESS),
        ("FNOMIN", "VERTICAL", units.FORCE),
        ("FZMIN", "VERTICAL_FORCE_RANGE", units.FORCE),
        ("FZMAX", "VERTICAL_FORCE_RANGE", units.FORCE),
        ("BOTTOM_TRNSF", "VERTICAL", units.FORCE),
        ("BOTTOM_OFFST", "VERTICAL", units.LENGTH),
        ("VERTICAL_STIFFNESS", "VERTICAL", units.STIFFNESS),
        ("BOTTOM_STIFF", "VERTICAL", units.STIFFNESS),
        ("VERTICAL_DAMPING", "VERTICAL", units.DAMPING),
        ("MASS", "INERTIA", units.MASS),
        ("MBELT", "ALIGNING_COEFFICIENTS", units.MASS),
        ("C_GRV", "INERTIA", units.ACCELERATION),
        ("Q_KC1", "CONTACT_PATCH", units.TIME),  # (235): k/c is a time
        ("Q_KC2", "CONTACT_PATCH", units.Dimension(length=-1, time=1)),  # times |V_x|
        ("Q_LIMP2", "CONTACT_PATCH", units.Dimension(length=-1)),  # (227): times a²
        ("Q_LIMP1", "CONTACT_PATCH", units.DIMENSIONLESS),
        ("Q_A1", "CONTACT_PATCH", units.DIMENSIONLESS),
        ("M_B", "INERTIA", units.DIMENSIONLESS),  # times m_0
        ("I_BY", "INERTIA", units.DIMENSIONLESS),  # times I_0
        ("C_BX0", "STRUCTURAL", units.DIMENSIONLESS),  # times C_t0 (201)
        ("K_BX", "STRUCTURAL", units.DIMENSIONLESS),  # damping ratio (203)
        ("PDY3", "LATERAL_COEFFICIENTS", units.DIMENSIONLESS),  # radians inside the MF
        ("PHY3", "LATERAL_COEFFICIENTS", units.DIMENSIONLESS),
        ("QSY3", "ROLLING_COEFFICIENTS", units.DIMENSIONLESS),
        ("QTZ1", "ALIGNING_COEFFICIENTS", units.DIMENSIONLESS),
        ("Q_RE0", "VERTICAL", units.DIMENSIONLESS),
    ],
)
def test_dimensions(key, section, dimension):
    spec = find(key, section)
    assert spec is not None
    assert spec.dimension == dimension


def test_every_mf_coefficient_is_dimensionless():
    for (section, key), spec in PARAMETERS.items():
        if section.endswith("_COEFFICIENTS") and key != "MBELT":
            assert spec.dimension.is_dimensionless, key


def test_find_is_case_insensitive_and_section_scoped():
    assert find("lmuy") is find("LMUY") is PARAMETERS[("SCALING_COEFFICIENTS", "LMUY")]
    assert find("LMUY", "scaling_coefficients") is find("LMUY")
    assert find("mass", "[ units ]").section == "UNITS"
    assert find("mass", "units").default == "kg"
    assert find("MASS", "INERTIA").dimension == units.MASS
    assert find("mass").section == "INERTIA"  # a bare MASS is the parameter
    assert find("LMUY", "LATERAL_COEFFICIENTS") is None
    assert find("NOT_A_KEY") is None
    assert {spec.section for spec in lookup("mass")} == {"UNITS", "INERTIA"}
    assert find("FITITYP") is None and ALIASES["FITITYP"] == "FITTYP"


def test_typo_keys_of_the_manual_are_fixed():
    for key in ("RBY1", "RBY2", "RBY3", "RBY4"):
        assert find(key, "LATERAL_COEFFICIENTS") is not None
    assert not lookup("RBV1")
    assert find("LYKA").explanation == "Scale factor of kappa influence on Fy"


def test_defaults_that_must_not_be_zero():
    # Shape factors, peaks, stiffnesses and denominators: (20)–(25), (32)–(37), (49), (59),
    # (60), (68), (69), (88), (89).
    for key in ("PCX1", "PDX1", "PKX1", "PCY1", "PDY1", "PKY1", "PKY2", "QCZ1", "RBX1",
                "RCX1", "RBY1", "RCY1", "PTX1", "PTY1", "PTY2", "LONGVL", "FNOMIN",
                "UNLOADED_RADIUS", "VERTICAL_STIFFNESS"):
        spec = find(key)
        assert isinstance(spec.default, float) and spec.default != 0.0, key
        assert spec.default_source, key
    # ISO signs of the example: K_y < 0 and μ_y·sign so that B_y > 0 (note, Conventions).
    assert find("PKY1").default < 0 and find("PDY1").default < 0
    # Table 1: the new 5.2 parameters default to 0 (λ to 1).
    for key in ("PDX3", "REX1", "REX2", "RHY2", "REY1", "REY2", "QSY3", "QSY4"):
        assert find(key).default == 0.0, key
    for key in ("LGAX", "LGAY", "LVMX"):
        assert find(key).default == 1.0, key


def test_needed_and_defaults():
    mf = {spec.key for spec in needed(MF)}
    assert {"LMUY", "PKY1", "FNOMIN", "UNLOADED_RADIUS", "LONGVL", "USE_MODE"} <= mf
    assert "C_BX0" not in mf and "PKY6" not in mf
    assert not {"FILE_TYPE", "LENGTH", "FITTYP", "MFSAFE1", "FZMAX"} & mf
    swift = {spec.key for spec in needed(SWIFT)}
    assert {"C_BX0", "Q_A1", "MASS", "ROAD_INCREMENT"} <= swift
    mc = defaults(MC)
    assert mc["PKY3"] != 0.0 and "PHX1" not in mc and mc["LKYKA"] == 1.0
    assert len(mc) == len(needed(MC))  # keys are unique within a model
    assert set(parameters_for(MC)) >= {(s.section, s.key) for s in needed(MC)}


def test_value_types():
    text = {spec.name for spec in PARAMETERS.values() if spec.value_type == "text"}
    assert text == {
        "MDI_HEADER.FILE_TYPE", "MDI_HEADER.FILE_FORMAT", "UNITS.LENGTH", "UNITS.FORCE",
        "UNITS.ANGLE", "UNITS.MASS", "UNITS.TIME", "MODEL.PROPERTY_FILE_FORMAT",
        "MODEL.TYPE", "MODEL.TYRESIDE",
    }
    # numbers even without a default: the edit CLI must reject FITTYP=abc
    assert find("FITTYP").value_type == find("MFSAFE1").value_type == "number"


def test_specs_are_complete_and_frozen():
    for (section, key), spec in PARAMETERS.items():
        assert (spec.section, spec.key) == (section, key)
        assert key == key.upper() and re.fullmatch(r"[A-Z][A-Z0-9_]*", key)
        assert spec.symbol and spec.explanation and spec.models
        assert spec.group in (None, "pure slip", "combined slip", "transient", "turn slip")
    spec = find("LMUY")
    with pytest.raises(Exception):  # noqa: B017 - pydantic's frozen error type
        spec.default = 2.0  # type: ignore[misc]
    assert isinstance(spec, ParamSpec)


def _entries(path: Path = MANUAL_TYRE) -> list[tuple[str, str, int]]:
    """(section, KEY, line) of every ``KEY = value`` line of a property file."""
    try:
        from models.tir import read_tir  # H1a's reader, once it exists
    except ImportError:
        read_tir = None
    if read_tir is not None:
        doc = read_tir(path)
        return [(e.section, e.key, e.line) for e in doc.entries()]
    entries, section = [], None
    for number, raw in enumerate(path.read_text().splitlines(), start=1):
        line = raw.strip()
        if match := re.fullmatch(r"\[\s*(\w+)\s*\]", line):
            section = match.group(1).upper()
        elif match := re.match(r"([A-Za-z_]\w*)\s*=", line):
            entries.append((section, match.group(1).upper(), number))
    return entries


def test_manual_example_uses_only_known_keys():
    entries = _entries()
    assert len(entries) > 200
    unknown = [
        f"line {line}: [{section}] {key}"
        for section, key, line in entries
        if find(ALIASES.get(key, key), section) is None
    ]
    assert not unknown
    # …and it names every key SWIFT-Tyre needs, except the ones it gives no value for.
    present = {(section, ALIASES.get(key, key)) for section, key, _ in entries}
    missing = {spec.key for spec in needed(SWIFT) if (spec.section, spec.key) not in present}
    assert missing == set()


@pytest.mark.parametrize(
    ("name", "model"),
    [("mf52_205_60R15_car.tir", MF), ("mfmc_120_70R17_front.tir", MC)],
)
def test_tyre_presets_are_complete_for_their_model(name, model):
    path = PRESETS / "tyres" / name
    entries = _entries(path)
    specs = parameters_for(model)
    unknown = [f"line {n}: [{s}] {k}" for s, k, n in entries if (s, k) not in specs]
    assert not unknown  # every key is one this model uses, in its own section
    present = {(s, k) for s, k, _ in entries}
    missing = [spec.name for spec in needed(model) if (spec.section, spec.key) not in present]
    assert not missing  # nothing left to defaults


def test_motorcycle_preset_keeps_the_sine_argument_below_pi():
    values = {}
    for raw in (PRESETS / "tyres" / "mfmc_120_70R17_front.tir").read_text().splitlines():
        if match := re.match(r"(PCY[12])\s*=\s*(\S+)", raw):
            values[match.group(1)] = float(match.group(2))
    assert values["PCY1"] + values["PCY2"] < 2  # (129), with λ_Cy = λ_Cγ = 1
