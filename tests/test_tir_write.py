"""Writing `.tir` files: byte identity, edits that touch only their values, exact reload."""

from __future__ import annotations

import difflib
import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from models.errors import TyreFileError
from models.tir import read_tir
from tests.conftest import MANUAL_TYRE, PRESETS, SHARED, shared_tir_files

NEGATIVE = "jcmadsen_NOT_TNO_matlab_style_235_60R16.tir"
REAL = [p for p in shared_tir_files() if p.name != NEGATIVE]
PRESET_TYRES = sorted((PRESETS / "tyres").glob("*.tir"))


def changed_lines(before: bytes, after: bytes) -> list[tuple[str, str]]:
    """(removed, added) line pairs of a line diff (keeping endings)."""
    a = before.decode("latin-1").splitlines(keepends=True)
    b = after.decode("latin-1").splitlines(keepends=True)
    removed, added = [], []
    for op in difflib.ndiff(a, b):
        if op.startswith("- "):
            removed.append(op[2:])
        elif op.startswith("+ "):
            added.append(op[2:])
    return list(zip(removed, added, strict=False)) + [("", x) for x in added[len(removed):]]


# --- byte identity ---------------------------------------------------------------------

@pytest.mark.parametrize("path", REAL or [None], ids=lambda p: p.name if p else "absent")
def test_real_files_round_trip_byte_identical(shared_tir_dir, path):
    data = path.read_bytes()
    doc = read_tir(path)
    assert doc.to_bytes() == data
    assert doc.with_values({}).to_bytes() == data
    # also when the text is rebuilt from the parsed lines, not returned as read
    assert doc.text().encode(doc._encoding) == data


TIR6 = SHARED / "tyre-files" / "tir6"
TIR6_FILES = sorted(TIR6.glob("*.tir")) if TIR6.is_dir() else []


@pytest.mark.parametrize("path", TIR6_FILES or [None], ids=lambda p: p.name if p else "absent")
def test_mf6x_files_round_trip_byte_identical(path):
    if path is None:
        pytest.skip(f"MF 6.x example files not available: {TIR6} is absent")
    data = path.read_bytes()
    doc = read_tir(path)
    assert doc.to_bytes() == data
    assert doc.with_values({}).to_bytes() == data
    assert doc.text().encode(doc._encoding) == data  # rebuilt from the parsed lines
    assert b"\r\n" in data  # these two are CRLF files: the endings survive too


@pytest.mark.parametrize("path", PRESET_TYRES, ids=lambda p: p.name)
def test_presets_round_trip_byte_identical(path):
    data = path.read_bytes()
    doc = read_tir(path)
    assert doc.to_bytes() == data
    assert doc.text().encode(doc._encoding) == data


def test_preset_directory_is_not_empty():
    assert MANUAL_TYRE in PRESET_TYRES


def test_no_final_newline_and_latin1_bytes_kept():
    data = b"[MODEL]\r\nTYRESIDE = 'L\xe9FT'\r\n[VERTICAL]\r\nFNOMIN = 4000"
    doc = read_tir(data)
    assert doc.to_bytes() == data
    edited = doc.with_values({"FNOMIN": 4500.0}).to_bytes()
    assert edited == data.replace(b"4000", b"4500")


# --- edits -----------------------------------------------------------------------------

def test_edit_changes_only_the_value_and_keeps_the_comment_column(shared_tir_dir):
    path = shared_tir_dir / "chrono_pac2002_vw_microbus_185_80R14_crlf_shape.tir"
    data = path.read_bytes()
    doc = read_tir(path)
    edited = doc.with_values({"LMUY": 0.85, "FNOMIN": 4100.5, "PDX3": 0.1})
    out = edited.to_bytes()
    changes = changed_lines(data, out)
    assert [(a.split("=")[0], b.split("=")[0]) for a, b in changes] == [
        ("FNOMIN                   ", "FNOMIN                   "),
        ("LMUY                     ", "LMUY                     "),
        ("PDX3                     ", "PDX3                     "),
    ]
    for old, new in changes:
        assert old.index("$") == new.index("$")  # the comment stays in its column
        assert old.endswith("\r\n") and new.endswith("\r\n")
        assert len(old) == len(new)
    assert "FNOMIN                   = 4100.5               $Nominal wheel load\r\n" in \
        out.decode()
    # the style of an e-notation value is kept: 9.9376e-006 -> 1.0e-001
    assert "PDX3                     = 1.0e-001 " in out.decode()
    again = read_tir(out, name=path.name)
    assert (again.value("LMUY"), again.value("FNOMIN"), again.value("PDX3")) == \
        (0.85, 4100.5, 0.1)


def test_right_aligned_values_keep_their_last_column(shared_tir_dir):
    path = shared_tir_dir / "chrono_mf05_truck_goodyear_335_65R22_5_40psi.tir"
    data = path.read_bytes()
    out = read_tir(path).with_values({"LMUY": 0.912345, "FNOMIN": 4321.5}).to_bytes()
    text = out.decode()
    assert "FNOMIN                =         4321.5        $Nominal wheel load\r\n" in text
    assert "LMUY                  =       0.912345        $Scale factor" in text
    assert len(changed_lines(data, out)) == 2
    # the vendor section's values end in another column, right-aligned there too
    vendor = read_tir(path).with_values({"GOODYEAR.TEST_NUMBER": "X12"}).text()
    assert "TEST_NUMBER           =             'X12'\r\n" in vendor


def test_new_key_is_appended_to_its_section(shared_tir_dir):
    path = shared_tir_dir / "chrono_mf05_truck_goodyear_335_65R22_5_40psi.tir"
    doc = read_tir(path)
    assert not doc.has("PDX3")
    out = doc.with_values({"PDX3": 0.01})
    lines = out.text().split("\r\n")
    at = lines.index("PDX3                  =           0.01")  # right-aligned like the rest
    assert lines[at - 1].startswith("PTX3 ")  # the last key of [LONGITUDINAL_COEFFICIENTS]
    assert lines[at + 1].startswith("$---")  # before the next section's banner
    entry = out.entry("PDX3")
    assert (entry.section, entry.value) == ("LONGITUDINAL_COEFFICIENTS", 0.01)
    assert len(changed_lines(path.read_bytes(), out.to_bytes())) == 1


def test_missing_section_is_created_in_the_manuals_order(shared_tir_dir):
    path = shared_tir_dir / "chrono_pac2002_sedan_noheader_missing_sections.tir"
    doc = read_tir(path)
    out = doc.with_values({"QSY1": 0.01, "QSY3": 0.002})
    assert out.sections().index("ROLLING_COEFFICIENTS") == \
        out.sections().index("LATERAL_COEFFICIENTS") + 1
    text = out.text()
    assert "[ROLLING_COEFFICIENTS]\r\nQSY1" in text
    assert (out.value("QSY1"), out.value("QSY3")) == (0.01, 0.002)
    assert out.entry("QSY1").section == "ROLLING_COEFFICIENTS"
    # the banner of [ALIGNING_COEFFICIENTS] stays with it
    assert text.index("[ROLLING_COEFFICIENTS]") < text.index("$-----", text.index("QSY3"))


def test_new_key_at_end_of_file_without_final_newline():
    data = "[MODEL]\nUSE_MODE = 4\n[SCALING_COEFFICIENTS]\nLMUY = 1"
    out = read_tir(data).with_values({"LMUX": 0.9, "FNOMIN": 4000.0}).text()
    assert out.endswith("LMUY = 1\nLMUX = 0.9")  # still no final newline
    # the new section's key is laid out like the key line above it (USE_MODE's "=")
    assert "[MODEL]\nUSE_MODE = 4\n[VERTICAL]\nFNOMIN   = 4000\n[SCALING_COEFFICIENTS]" in out


def test_empty_value_is_filled_in_place(shared_tir_dir):
    path = shared_tir_dir / "teasit_mf61_fsae_obfuscated_empty_values.tir"
    out = read_tir(path).with_values({"WIDTH": 0.2})
    line = out.text().splitlines()[22]
    assert line == "WIDTH                        = 0.2               "
    assert out.value("WIDTH") == 0.2
    assert not [w for w in out.warnings if w.key == "WIDTH"]


def test_word_value_replaced_by_number(shared_tir_dir):
    path = shared_tir_dir / "teasit_mf52_fittyp6_fsae_obfuscated.tir"
    out = read_tir(path).with_values({"INERTIA.MASS": 8.25})
    assert out.value("MASS") == 8.25
    assert out.value("UNITS.MASS") == "kg"


def test_strings_keep_their_quotes_and_words_stay_words():
    doc = read_tir("[MODEL]\nTYRESIDE = LEFT\nPROPERTY_FILE_FORMAT = \"PAC2002\"\n")
    out = doc.with_values({"TYRESIDE": "RIGHT", "PROPERTY_FILE_FORMAT": "MF_05",
                           "TYPE": "CAR"})
    assert out.text() == ("[MODEL]\nTYRESIDE = RIGHT\nPROPERTY_FILE_FORMAT = \"MF_05\"\n"
                          "TYPE                 = 'CAR'\n")  # aligned like the line above


def test_text_parameters_stay_text():
    # PROPERTY_FILE_FORMAT, TYPE and TYRESIDE have no default: their value_type says text.
    doc = read_tir("[MODEL]\nPROPERTY_FILE_FORMAT = \"PAC2002\"\nTYRESIDE = LEFT\nTYPE = 2\n")
    assert doc.value("TYPE") == "2"  # an unquoted number in a text key is read as text
    assert "TYPE" not in doc.numeric_params()
    out = doc.with_values({"PROPERTY_FILE_FORMAT": "61", "TYRESIDE": "2", "TYPE": "CAR"})
    # quoted as the file quotes it; a word-valued key gets quotes for a number-like text
    assert out.text() == "[MODEL]\nPROPERTY_FILE_FORMAT = \"61\"\nTYRESIDE = '2'\nTYPE = CAR\n"
    assert (out.value("PROPERTY_FILE_FORMAT"), out.value("TYRESIDE")) == ("61", "2")


@pytest.mark.parametrize(("key", "line", "message"), [
    ("PROPERTY_FILE_FORMAT", 2, "expects text, got the number 61.0 (to write it as text, "
                                "give the string '61')"),
    ("MODEL.TYRESIDE", None, "expects text, got the number 1.0"),  # a key the file lacks
    ("UNITS.LENGTH", 4, "expects a unit name, got the number 1.0"),
])
def test_a_number_for_a_text_key_is_refused_naming_file_line_and_key(key, line, message):
    doc = read_tir("[MODEL]\nPROPERTY_FILE_FORMAT = 'MF_05'\n[UNITS]\nLENGTH = 'meter'\n",
                   name="car.tir")
    with pytest.raises(TyreFileError) as info:
        doc.with_values({key: 61.0 if line == 2 else 1.0})
    err = info.value
    assert (err.file, err.line, err.key) == ("car.tir", line, key.rpartition(".")[2])
    assert err.message.startswith(message)
    where = f"car.tir:{line}" if line else "car.tir"
    assert str(err).startswith(f"{where}: [{err.section}] {err.key}: expects")


def test_lowercase_and_repeated_keys_edit_the_effective_line():
    doc = read_tir("[VERTICAL]\nfnomin = 4000 $ first\nFNOMIN = 4100 $ second\n")
    out = doc.with_values({"vertical.FnoMin": 4200.0})
    assert out.text() == "[VERTICAL]\nfnomin = 4000 $ first\nFNOMIN = 4200 $ second\n"


def test_integers_and_points_follow_the_old_text():
    doc = read_tir("[MODEL]\nUSE_MODE = 4\nFILE_VERSION = 3.0\nLONGVL = 16.7\n")
    out = doc.with_values({"USE_MODE": 14.0, "FILE_VERSION": 5.0, "LONGVL": 20.0})
    assert out.text() == "[MODEL]\nUSE_MODE = 14\nFILE_VERSION = 5.0\nLONGVL = 20.0\n"


def test_unknown_key_and_wrong_kind_are_errors():
    doc = read_tir("[VERTICAL]\nFNOMIN = 4000\n[MODEL]\nTYRESIDE = 'LEFT'\n")
    with pytest.raises(TyreFileError) as info:
        doc.with_values({"NOT_A_KEY": 1.0})
    assert info.value.key == "NOT_A_KEY" and "neither in the file nor" in info.value.message
    with pytest.raises(TyreFileError) as info:
        doc.with_values({"VERTICAL.LMUY": 0.9})  # would be ignored: LMUY lives elsewhere
    assert (info.value.section, info.value.key) == ("VERTICAL", "LMUY")
    assert "[SCALING_COEFFICIENTS]" in info.value.message
    with pytest.raises(TyreFileError) as info:
        doc.with_values({"FNOMIN": "heavy"})
    assert info.value.key == "FNOMIN" and "expects a number" in info.value.message
    with pytest.raises(TyreFileError) as info:
        doc.with_values({"FNOMIN": math.nan})
    assert info.value.key == "FNOMIN" and "finite" in info.value.message
    with pytest.raises(TyreFileError) as info:
        doc.with_values({"TYRESIDE": "it's"})
    assert info.value.key == "TYRESIDE"


# --- exact reload ----------------------------------------------------------------------

MM_DEG_FILE = (
    "[UNITS]\nLENGTH = 'mm'\nFORCE = 'kN'\nANGLE = 'degree'\nMASS = 'gram'\nTIME = 'ms'\n"
    "[DIMENSION]\nUNLOADED_RADIUS = 313.5      $ mm\n"
    "[VERTICAL]\nVERTICAL_STIFFNESS = 0.2   $ kN/mm = 200000 N/m\nFNOMIN = 4\n"
    "VERTICAL_DAMPING = 0.05\n"
    "[SLIP_ANGLE_RANGE]\nALPMIN = -12\nALPMAX = 12\n"
    "[INERTIA]\nMASS = 9300\n"
)

EDITABLE = ["UNLOADED_RADIUS", "VERTICAL_STIFFNESS", "FNOMIN", "VERTICAL_DAMPING", "ALPMIN",
            "MASS", "LMUY"]


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(key=st.sampled_from(EDITABLE),
       value=st.floats(allow_nan=False, allow_infinity=False, min_value=-1e12,
                       max_value=1e12))
def test_edit_save_load_gives_exactly_the_edited_value(key, value):
    doc = read_tir(MM_DEG_FILE)
    reloaded = read_tir(doc.with_values({key: value}).to_bytes())
    assert reloaded.value(key) == value


@pytest.mark.parametrize("path", REAL[:4] or [None], ids=lambda p: p.name if p else "absent")
def test_edit_reload_in_real_files(shared_tir_dir, path):
    doc = read_tir(path)
    edits = {"LMUY": 0.1 + 0.2, "FNOMIN": 1 / 3, "PKY1": -math.pi}
    reloaded = read_tir(doc.with_values(edits).to_bytes())
    for key, value in edits.items():
        assert reloaded.value(key) == value


EDIT_SOURCES = [MANUAL_TYRE.read_bytes(), MM_DEG_FILE.encode()] + [p.read_bytes() for p in REAL]


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(source=st.sampled_from(EDIT_SOURCES), data=st.data())
def test_random_edits_touch_only_their_lines(source, data):
    doc = read_tir(source)
    keys = sorted(doc.numeric_params())
    chosen = data.draw(st.lists(st.sampled_from(keys), min_size=1, max_size=5, unique=True))
    values = data.draw(st.lists(
        st.floats(allow_nan=False, allow_infinity=False, min_value=-1e9, max_value=1e9),
        min_size=len(chosen), max_size=len(chosen)))
    edits = dict(zip(chosen, values, strict=True))
    try:
        out = doc.with_values(edits)
    except TyreFileError as err:  # text-typed keys (a number in TYRESIDE) refuse numbers
        assert err.key in chosen
        return
    before, after = doc.lines, out.lines
    assert len(before) == len(after)
    edited_lines = {doc.entry(k).line for k in chosen}
    for old, new in zip(before, after, strict=True):
        if old.number not in edited_lines:
            assert (old.text, old.ending) == (new.text, new.ending)
        else:
            assert old.ending == new.ending
            assert old.text[:old.value_start].rstrip() == new.text[:new.value_start].rstrip()
    again = read_tir(out.to_bytes())
    for key, value in edits.items():
        assert again.value(key) == value


@pytest.mark.parametrize(("value", "style", "text"), [
    (175000.0, "1.75e+005", "1.75e+005"),  # MF-Tool's 3-digit exponents stay 3-digit
    (0.1, "9.9376e-006", "1.0e-001"),
    (2.5e-3, "1.0D-02", "2.5D-03"),  # Fortran exponent letter kept
    (2.5e-3, "1E-2", "2.5E-3"),  # exponent width as written
    (4.0, "3", "4"),
    (4.0, "3.0", "4.0"),
    (-0.0625, "", "-0.0625"),
    (1.5e-7, "", "1.5e-07"),  # plain would be too long: like repr
    (1e16, "", "1e+16"),
    (0.0, "0.000", "0.0"),
])
def test_number_styles(value, style, text):
    from fractions import Fraction

    from models.tir.numbers import number_text

    assert number_text(value, Fraction(1), style=style) == text


# --- the in-place edit path equals a whole re-read ----------------------------------------

def whole_reread(doc, edits):
    """What ``with_values`` gave before it had an in-place path: the edited text, re-read
    (from a fresh read of ``doc``'s text, so nothing cached on ``doc`` is used)."""
    from models.tir.reader import parse_text
    from models.tir.writer import apply_edits

    fresh = parse_text(doc.text(), name=doc.name, encoding=doc._encoding)
    return parse_text(apply_edits(fresh, edits), name=doc.name, encoding=doc._encoding)


def assert_same_document(a, b):
    assert a.text() == b.text()
    assert a.lines == b.lines  # kinds, keys and value spans of every line
    assert a._entries == b._entries and a._flat == b._flat
    assert list(a._flat) == list(b._flat)  # and the order numeric_params() gives
    assert a.warnings == b.warnings and a.units == b.units and a.unit_names == b.unit_names
    assert a.sections() == b.sections() and a.tables() == b.tables()
    assert a.numeric_params() == b.numeric_params()
    assert a.to_bytes() == b.to_bytes()


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(source=st.sampled_from(EDIT_SOURCES), data=st.data())
def test_in_place_edits_equal_a_whole_reread(source, data):
    from models.tir.writer import edit_in_place

    doc = read_tir(source)
    keys = sorted(doc.numeric_params())
    for _ in range(3):  # a chain of edits, as a dragged slider makes
        chosen = data.draw(st.lists(st.sampled_from(keys), min_size=1, max_size=4,
                                    unique=True))
        values = data.draw(st.lists(
            st.floats(allow_nan=False, allow_infinity=False, min_value=-1e9, max_value=1e9)
            | st.integers(-10**6, 10**6).map(float), min_size=len(chosen),
            max_size=len(chosen)))
        edits = dict(zip(chosen, values, strict=True))
        try:
            full = whole_reread(doc, edits)
        except TyreFileError as err:
            with pytest.raises(TyreFileError) as raised:
                doc.with_values(edits)
            assert str(raised.value) == str(err)
            return
        fast = edit_in_place(doc, edits)
        if fast is not None:
            assert_same_document(fast, full)
        edited = doc.with_values(edits)
        assert_same_document(edited, full)
        doc = edited


def test_in_place_path_is_taken_for_values_and_not_for_new_keys_or_units():
    from models.tir.writer import edit_in_place

    doc = read_tir(MANUAL_TYRE)
    assert edit_in_place(doc, {"LMUY": 0.9, "FNOMIN": 4100.0}) is not None
    assert edit_in_place(doc, {"FITTYP": 6.0}) is None  # FITITYP, a warned line
    doc = read_tir(MM_DEG_FILE)
    assert edit_in_place(doc, {"ALPMIN": -0.2}) is not None
    assert edit_in_place(doc, {"PKY1": -10.0}) is None  # not in the file: a new line
    assert edit_in_place(doc, {"UNITS.LENGTH": "meter"}) is None
    # A right-aligned file keeps the last column of its values either way.
    aligned = "[MODEL]\n" + "".join(f"K{i} = {' ' * (6 - len(v))}{v}  $ c\n" for i, v in
                                    enumerate(["1", "22", "333", "1", "22", "4444"]))
    doc = read_tir(aligned)
    edits = {"K1": 123456.0, "K4": 7.0}
    assert_same_document(edit_in_place(doc, edits), whole_reread(doc, edits))
    # A chain whose first edit moves a value's start: the next edit sees the new layout.
    for edits in ({"K2": 1.0}, {"K5": 987654321.0}, {"K0": 55.0, "K3": 0.5}):
        edited = doc.with_values(edits)
        assert_same_document(edited, whole_reread(doc, edits))
        doc = edited
