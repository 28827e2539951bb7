"""Reading `.tir` files: the quirks of real files and of the manual, and model detection."""

from __future__ import annotations

import pytest

from models import registry
from models.errors import TyreFileError
from models.schema import ModelKind
from models.tir import TirWarning, detect_model, read_tir
from tests.conftest import MANUAL_TYRE, shared_tir_files

NEGATIVE = "jcmadsen_NOT_TNO_matlab_style_235_60R16.tir"

# Expected model per real file (SOURCES.md: FITTYP / PROPERTY_FILE_FORMAT columns).
MF61, MF62 = registry.MF61.kind, registry.MF62.kind

EXPECTED_MODEL = {
    "chrono_mf05_truck_goodyear_335_65R22_5_40psi.tir": ModelKind.MF52,
    "chrono_mf05_truck_goodyear_335_65R22_5_60psi_dup_section.tir": ModelKind.MF52,
    "chrono_pac2002_citybus_tire_conditions.tir": ModelKind.MF52,
    "chrono_pac2002_hmmwv_adams_235_60R16_lf.tir": ModelKind.MF52,
    "chrono_pac2002_sedan_noheader_missing_sections.tir": ModelKind.MF52,
    "chrono_pac2002_vw_microbus_185_80R14_crlf_shape.tir": ModelKind.MF52,
    "dannyhsu_mf61_template_ws_after_sections.tir": MF61,
    "jcmadsen_pac2002_235_60R16_double_spaced.tir": ModelKind.MF52,
    "teasit_mf52_fittyp6_fsae_obfuscated.tir": ModelKind.MF52,
    "teasit_mf61_fsae_obfuscated_empty_values.tir": MF61,
}


def shared(dirpath, name):
    path = dirpath / name
    if not path.exists():
        pytest.skip(f"{path} is absent")
    return read_tir(path)


# --- every real file ------------------------------------------------------------------

@pytest.mark.parametrize("name", sorted(EXPECTED_MODEL))
def test_real_file_reads_and_detects(shared_tir_dir, name):
    doc = shared(shared_tir_dir, name)
    kind, _ = detect_model(doc)
    assert kind == EXPECTED_MODEL[name]
    assert len(doc.numeric_params()) > 100
    assert doc.value("FNOMIN") > 500.0  # FSAE tyres: 800 N
    assert 0.2 < doc.value("UNLOADED_RADIUS") < 0.6


def test_every_shared_file_is_covered(shared_tir_dir):
    names = {p.name for p in shared_tir_files()}
    assert names == set(EXPECTED_MODEL) | {NEGATIVE}, "a new real file needs an expectation"


# --- quirks named in SOURCES.md --------------------------------------------------------

def test_crlf_shape_table_and_three_digit_exponents(shared_tir_dir):
    doc = shared(shared_tir_dir, "chrono_pac2002_vw_microbus_185_80R14_crlf_shape.tir")
    assert doc.line_ending == "\r\n"
    assert doc.value("VERTICAL_STIFFNESS") == 175000.0  # written 1.75e+005
    assert doc.value("PDX3") == 9.9376e-06  # 9.9376e-006
    assert doc.value("PROPERTY_FILE_FORMAT") == "PAC2002"
    shape = doc.table("SHAPE")
    assert shape.columns == ("radial", "width")
    assert shape.rows == ((1.0, 0.0), (1.0, 0.4), (1.0, 0.9), (0.9, 1.0))
    assert doc.units == {"LENGTH": "meter", "FORCE": "newton", "ANGLE": "radian",
                         "MASS": "kg", "TIME": "second"}
    assert doc.warnings == []


def test_commented_out_header_leaves_key_in_previous_section(shared_tir_dir):
    # `![CONTACT_COEFFICIENTS]` is a comment, so the live CONTACT_MODEL after it belongs
    # to [ALIGNING_COEFFICIENTS].
    doc = shared(shared_tir_dir, "chrono_pac2002_hmmwv_adams_235_60R16_lf.tir")
    entry = doc.entry("CONTACT_MODEL")
    assert entry.section == "ALIGNING_COEFFICIENTS"
    assert entry.value == "3D_ENVELOPING"
    assert entry.line == 226
    assert "CONTACT_COEFFICIENTS" not in doc.sections()


def test_duplicate_section_warns_and_last_table_wins(shared_tir_dir):
    doc = shared(shared_tir_dir, "chrono_mf05_truck_goodyear_335_65R22_5_60psi_dup_section.tir")
    repeated = [w for w in doc.warnings if w.section == "DEFLECTION_LOAD_CURVE"]
    assert len(repeated) == 1
    assert repeated[0].line == 261 and "first at line 90" in repeated[0].message
    table = doc.table("DEFLECTION_LOAD_CURVE")
    assert table.line == 262
    # the second, tab-separated table: 0.0\t0.0, 0.032998745\t17963.35219, ...
    assert table.rows[:3] == ((0.0, 0.0), (0.032998745, 17963.35219),
                              (0.051331381, 30150.51178))
    assert doc.sections().count("DEFLECTION_LOAD_CURVE") == 1
    kind, notes = detect_model(doc)
    assert kind is ModelKind.MF52
    assert any("FITTYP = 5" in n and "'PAC2002'" in n and "disagree" in n for n in notes)


def test_vendor_section_first_and_empty_strings(shared_tir_dir):
    doc = shared(shared_tir_dir, "chrono_mf05_truck_goodyear_335_65R22_5_40psi.tir")
    assert doc.sections()[0] == "GOODYEAR"
    assert doc.value("TEST_NUMBER", "GOODYEAR") == ""
    assert doc.value("CONSTRUCTION") == "0L5001"
    assert doc.value("TYRESIDE") == "UNKNOWN"
    assert doc.table("BOTTOMING_CURVE").rows[2] == (0.30546, 563080.0)
    assert doc.table("SHAPE").columns == ()  # [SHAPE] without a header row
    assert len(doc.table("SHAPE").rows) == 10


def test_53_empty_values_load(shared_tir_dir):
    doc = shared(shared_tir_dir, "teasit_mf61_fsae_obfuscated_empty_values.tir")
    empty = [e for e in doc.entries() if e.raw == ""]
    assert len(empty) == 53
    assert all(e.value is None for e in empty)
    assert doc.value("WIDTH") is None
    assert "WIDTH" not in doc.numeric_params()
    assert "WIDTH" in {s.key for s in doc.missing_keys(ModelKind.MF52)}
    # a known key with an empty value is warned about, with the default it takes
    width = [w for w in doc.warnings if w.key == "WIDTH"]
    assert width and width[0].line == 23 and "0.205" in width[0].message


def test_word_where_a_number_belongs_warns_and_loads(shared_tir_dir):
    doc = shared(shared_tir_dir, "teasit_mf52_fittyp6_fsae_obfuscated.tir")
    (warning,) = [w for w in doc.warnings if w.key == "MASS"]
    assert (warning.line, warning.section) == (31, "INERTIA")
    assert "'kg' is not a number" in warning.message and "9.3" in warning.message
    assert doc.value("MASS") is None  # the Tyre layer fills the schema default
    assert doc.value("MASS", "UNITS") == "kg"
    assert doc.value("ASPECT_RATIO") == 470.0
    kind, _ = detect_model(doc)
    assert kind is ModelKind.MF52  # FITTYP = 6, despite MF 6.x sections


def test_no_header_missing_sections(shared_tir_dir):
    doc = shared(shared_tir_dir, "chrono_pac2002_sedan_noheader_missing_sections.tir")
    assert "MDI_HEADER" not in doc.sections()
    assert "ROLLING_COEFFICIENTS" not in doc.sections()
    missing = {s.key for s in doc.missing_keys(ModelKind.MF52)}
    assert {"QSY1", "QSX1"} <= missing
    texts = [str(w) for w in doc.default_warnings(ModelKind.MF52)]
    assert any("[ROLLING_COEFFICIENTS]" in t and "section absent" in t for t in texts)
    assert doc.value("MESSAGES") == "YES"


def test_blanks_after_section_headers_and_tabs_before_comments(shared_tir_dir):
    doc = shared(shared_tir_dir, "dannyhsu_mf61_template_ws_after_sections.tir")
    assert "LONG_SLIP_RANGE" in doc.sections()
    assert doc.entries("STRUCTURAL") == []
    assert doc.value("FITTYP") == 61.0


def test_double_spaced_file_equals_its_single_spaced_copy(shared_tir_dir):
    double = shared(shared_tir_dir, "jcmadsen_pac2002_235_60R16_double_spaced.tir")
    single = shared(shared_tir_dir, "chrono_pac2002_hmmwv_adams_235_60R16_lf.tir")
    assert double.numeric_params().keys() == single.numeric_params().keys()
    assert double.value("PKY1") == single.value("PKY1")


# --- quirks on small written samples ---------------------------------------------------

SAMPLE = (
    "$ a sample with the quirks\r\n"
    "[ MDI_HEADER ]   \r\n"
    "FILE_TYPE = 'tir'\r\n"
    "[UNITS]\r\n"
    "LENGTH = meter\r\n"  # unquoted unit name
    "\r\n\r\n"
    "[model]\r\n"
    "fittyp\t=\t21\t\t$ lowercase key, tabs\r\n"
    "TYRESIDE = LEFT ! unquoted word, ! comment\r\n"
    "[VERTICAL]\r\n"
    "FNOMIN = 4000$no blank before the comment\r\n"
    "VERTICAL_STIFFNESS = 2.0E+005\r\n"
    "fnomin = 4100\r\n"  # repeated key, lower case: the last wins
    "[SCALING_COEFFICIENTS]\r\n"
    "LMUY = 1.0D0\r\n"  # Fortran exponent
    "LFZO = '0.9'\r\n"  # a number in quotes
    "[INERTIA]\r\n"
    "MASS = 9.5"  # no final newline
)


def test_sample_quirks():
    doc = read_tir(SAMPLE)
    assert doc.sections() == ["MDI_HEADER", "UNITS", "MODEL", "VERTICAL",
                              "SCALING_COEFFICIENTS", "INERTIA"]
    assert doc.value("FITTYP") == 21.0
    assert doc.entry("FITTYP").line == 9
    assert doc.value("TYRESIDE") == "LEFT"
    assert doc.value("FNOMIN") == 4100.0
    assert doc.value("VERTICAL_STIFFNESS") == 200000.0
    assert doc.value("LMUY") == 1.0
    assert doc.value("LFZO") == 0.9
    assert doc.value("MASS") == 9.5  # [INERTIA] MASS is the mass
    assert doc.value("MASS", "UNITS") is None  # no MASS unit given
    assert doc.value("LENGTH", "UNITS") == "meter"
    repeated = [w for w in doc.warnings if w.key == "FNOMIN"]
    assert repeated[0].line == 14 and "first at line 12" in repeated[0].message
    quoted = [w for w in doc.warnings if w.key == "LFZO"]
    assert quoted and quoted[0].line == 17
    assert doc.to_bytes() == SAMPLE.encode()


def test_section_scoped_mass():
    doc = read_tir("[UNITS]\nMASS = 'gram'\n[INERTIA]\nMASS = 9300\n")
    assert doc.value("MASS") == 9.3  # the mass, converted from gram
    assert doc.value("UNITS.MASS") == "gram"
    assert doc.units == {"MASS": "gram"}


def test_fitityp_accepted_with_a_warning():
    doc = read_tir(MANUAL_TYRE)
    assert doc.value("FITTYP") == 21.0  # read through the misspelling
    (warning,) = [w for w in doc.warnings if w.key == "FITITYP"]
    assert "misspelling of FITTYP" in warning.message
    assert isinstance(warning, TirWarning)
    assert str(warning).startswith(f"{MANUAL_TYRE.name}:{warning.line}: [MODEL] FITITYP:")
    kind, notes = detect_model(doc)
    assert kind is ModelKind.SWIFT10
    assert notes == []  # FITITYP 21 (MF-Tyre 5.2) agrees with SWIFT


def test_manual_example_values():
    doc = read_tir(MANUAL_TYRE)
    assert doc.value("UNLOADED_RADIUS") == 0.3135
    assert doc.value("USE_MODE") == 24.0
    assert doc.value("C_BX0") == 121.3872
    assert doc.table("SHAPE").rows[-1] == (0.9, 1.0)


# --- model detection -------------------------------------------------------------------

@pytest.mark.parametrize(("body", "kind", "note"), [
    ("[MODEL]\nFITTYP = 6\n", ModelKind.MF52, None),
    ("[MODEL]\nFITTYP = 21\n", ModelKind.MF52, None),
    ("[MODEL]\nPROPERTY_FILE_FORMAT = 'MF_05'\n", ModelKind.MF52, None),
    ("[MODEL]\nFITTYP = 62\n", MF62, None),
    ("[MODEL]\nFITTYP = 61\n", MF61, None),
    ("[MODEL]\nPROPERTY_FILE_FORMAT = 'PAC_MF6'\nFITTYP = 62\n", MF62, None),
    ("[MODEL]\nPROPERTY_FILE_FORMAT = 'MF_61'\n", MF61, None),
    ("[MODEL]\nPROPERTY_FILE_FORMAT = 'MF_61'\nFITTYP = 62\n", MF61, "suggests MF-Tyre 6.2"),
    ("[MODEL]\nFITTYP = 61\nUSE_MODE = 124\n", MF61, None),
    ("[MODEL]\nPROPERTY_FILE_FORMAT = 'MCTYRE'\n", ModelKind.MC11, None),
    ("[MODEL]\nTYPE = 'MOTORCYCLE'\n", ModelKind.MC11, None),
    ("[LATERAL_COEFFICIENTS]\nPCY2 = 0.5\n", ModelKind.MC11, None),
    ("[SCALING_COEFFICIENTS]\nLKYKA = 1\n", ModelKind.MC11, None),
    ("[MDI_HEADER]\nFILE_VERSION = 'MF-MCTyre 1.1'\n", ModelKind.MC11, None),
    ("$ header\n! : TIRE_VERSION :   SWIFT-Tyre 1.0\n[MODEL]\nUSE_MODE = 4\n",
     ModelKind.SWIFT10, None),
    ("[MODEL]\nPROPERTY_FILE_FORMAT = 'MF-MCTYRE'\nTYPE = 'MOTORCYCLE'\n", ModelKind.MC11,
     None),
    ("[MODEL]\nUSE_MODE = 24\n", ModelKind.SWIFT10, None),
    ("[MODEL]\nFITTYP = 21\n[STRUCTURAL]\nC_BX0 = 121.4\n", ModelKind.SWIFT10, None),
    ("[MODEL]\nPROPERTY_FILE_FORMAT = 'SWIFT-TYRE'\n", ModelKind.SWIFT10, None),
    ("[VERTICAL]\nFNOMIN = 4000\n", ModelKind.MF52, "names no model"),
    ("[MODEL]\nPROPERTY_FILE_FORMAT = 'PAC2002'\nTYPE = 'MOTORCYCLE'\n", ModelKind.MF52,
     "suggests MF-MCTyre 1.1"),
    ("[MODEL]\nFITTYP = 61\n[STRUCTURAL]\nC_BX0 = 1\n", MF61, "suggests SWIFT"),
])
def test_detection(body, kind, note):
    detected, notes = detect_model(read_tir(body))
    assert detected == kind
    if note is None:
        assert notes == []
    else:
        assert any(note in n for n in notes), notes


def test_mf6x_shared_keys_alone_do_not_make_mc():
    # PKY4, PEY5, QDZ10 exist in MF 6.x too: with FITTYP 61 they are no MC evidence.
    body = "[MODEL]\nFITTYP = 61\n[LATERAL_COEFFICIENTS]\nPKY4 = 2\nPEY5 = 0\nQDZ10 = 0\n"
    assert detect_model(read_tir(body))[0] == MF61
    bare = "[LATERAL_COEFFICIENTS]\nPKY4 = 2\nPEY5 = 0\n[ALIGNING_COEFFICIENTS]\nQDZ10 = 0\n"
    assert detect_model(read_tir(bare))[0] is ModelKind.MC11


def test_negative_sample_is_rejected(shared_tir_dir):
    with pytest.raises(TyreFileError) as info:
        read_tir(shared_tir_dir / NEGATIVE)
    err = info.value
    assert (err.file, err.line) == (NEGATIVE, 1)
    assert "not a line of a TNO tyre property file" in err.message
    assert "'%' does not start a comment" in err.message
    assert str(err).startswith(f"{NEGATIVE}:1: ")


def test_escaped_comment_of_the_extracted_manual_text():
    # The manual's extracted text prints "\$-----structural": read as a comment, warned.
    doc = read_tir("[MODEL]\nUSE_MODE = 24\n\\$-----structural\n[STRUCTURAL]\nC_BX0 = 121.3872\n")
    assert doc.value("C_BX0") == 121.3872
    (warning,) = [w for w in doc.warnings if w.line is not None]
    assert warning.line == 3 and "backslash" in warning.message
    assert any("no [UNITS] section" in w.message for w in doc.warnings)


def test_the_manual_preset_says_how_it_differs_from_the_manuals_text():
    # The preset writes the banner unescaped, and its header says so (presets/README.md
    # lists every change): no warning when it is read.
    text = MANUAL_TYRE.read_text()
    assert "\n$-----structural\n[STRUCTURAL]\n" in text and "\n\\$" not in text
    header = " ".join(line[1:].strip() for line in text.splitlines()[:6])
    assert "'\\$-----structural' written as '$-----structural'" in header
    assert not [w for w in read_tir(MANUAL_TYRE).warnings if "backslash" in w.message]
