"""Every way a `.tir` file can be unreadable gives a TyreFileError naming file, line and key."""

from __future__ import annotations

import pytest

from models.errors import TyreFileError
from models.tir import read_tir


def error_of(text: str | bytes, name: str = "bad.tir") -> TyreFileError:
    with pytest.raises(TyreFileError) as info:
        read_tir(text if isinstance(text, bytes) else text.encode(), name=name)
    return info.value


def test_unknown_unit_names_file_line_and_key():
    err = error_of("[MDI_HEADER]\nFILE_TYPE = 'tir'\n[UNITS]\nLENGTH = 'meter'\n"
                   "FORCE = 'furlong'\n")
    assert (err.file, err.line, err.section, err.key) == ("bad.tir", 5, "UNITS", "FORCE")
    assert "unknown force unit 'furlong'" in err.message and "kN" in err.message
    assert str(err).startswith("bad.tir:5: [UNITS] FORCE: unknown force unit")


def test_unknown_unit_in_a_later_units_section_is_found_too():
    err = error_of("[MODEL]\nUSE_MODE = 4\n[UNITS]\nANGLE = 'grad'\n")
    assert (err.line, err.key) == (4, "ANGLE")


def test_key_before_any_section():
    err = error_of("$ comment\nFNOMIN = 4000\n[VERTICAL]\n")
    assert (err.line, err.key) == (2, "FNOMIN")
    assert "before any [SECTION] header" in err.message


def test_table_row_before_any_section():
    err = error_of("1.0 0.0\n[SHAPE]\n")
    assert err.line == 1 and "table row before any [SECTION]" in err.message


def test_unterminated_string():
    err = error_of("[MODEL]\nUSE_MODE = 4\nTYRESIDE = 'LEFT\n")
    assert (err.line, err.key) == (3, "TYRESIDE")
    assert "not closed" in err.message


def test_malformed_section_header():
    err = error_of("[MODEL]\nUSE_MODE = 4\n[VERTICAL\nFNOMIN = 4000\n")
    assert err.line == 3 and "malformed section header" in err.message


def test_malformed_table_header():
    err = error_of("[SHAPE]\n{radial width\n1.0 0.0\n")
    assert err.line == 2 and "malformed table header" in err.message


def test_unrecognised_line():
    err = error_of("[VERTICAL]\nFNOMIN = 4000\nthis is prose\n")
    assert err.line == 3 and "'this is prose'" in err.message


def test_table_row_with_a_word():
    err = error_of("[SHAPE]\n{radial width}\n1.0 wide\n")
    assert err.line == 3


def test_number_out_of_range():
    err = error_of("[VERTICAL]\nFNOMIN = 4000\nVERTICAL_STIFFNESS = 1e999\n")
    assert (err.line, err.section, err.key) == (3, "VERTICAL", "VERTICAL_STIFFNESS")
    assert "out of range" in err.message


def test_number_out_of_range_after_unit_conversion():
    err = error_of("[UNITS]\nFORCE = 'kN'\n[VERTICAL]\nFNOMIN = 1.7e308\n")
    assert (err.line, err.key) == (4, "FNOMIN")


def test_number_out_of_range_in_a_table():
    err = error_of("[SHAPE]\n1.0 1e400\n")
    assert err.line == 2 and err.section == "SHAPE"


def test_empty_or_comment_only_file():
    for text in ("", "$ only a comment\n! and another\n\n"):
        err = error_of(text)
        assert "no [SECTION]" in err.message and err.file == "bad.tir"


def test_missing_file(tmp_path):
    with pytest.raises(TyreFileError) as info:
        read_tir(tmp_path / "absent.tir")
    assert info.value.file == "absent.tir" and "cannot read" in info.value.message


def test_matlab_style_text_is_not_a_tir_file():
    err = error_of("% Magic Formula parameters\nR_0 = 0.344\n")
    assert err.line == 1 and "'%' does not start a comment" in err.message
    err = error_of("R_0 = 0.344;\n")
    assert (err.line, err.key) == (1, "R_0")


def test_edit_errors_name_the_key():
    doc = read_tir(b"[VERTICAL]\nFNOMIN = 4000\n", name="ok.tir")
    with pytest.raises(TyreFileError) as info:
        doc.with_values({"VERTICAL.NO_SUCH_KEY": 1.0})
    assert (info.value.file, info.value.key) == ("ok.tir", "NO_SUCH_KEY")
    with pytest.raises(TyreFileError) as info:
        doc.with_values({"FNOMIN": True})
    assert info.value.key == "FNOMIN"


def test_edit_to_an_unknown_unit_is_caught_on_reload():
    doc = read_tir(b"[UNITS]\nLENGTH = 'meter'\n[DIMENSION]\nWIDTH = 0.2\n", name="u.tir")
    with pytest.raises(TyreFileError) as info:
        doc.with_values({"UNITS.LENGTH": "parsec"})
    assert (info.value.line, info.value.key) == (2, "LENGTH")


def test_undecodable_bytes_still_load():
    doc = read_tir(b"[MODEL]\nTYRESIDE = '\xff\xfe'\n")
    assert doc.value("TYRESIDE") == "\xff\xfe"
    assert doc.to_bytes() == b"[MODEL]\nTYRESIDE = '\xff\xfe'\n"


def test_text_the_files_encoding_cannot_hold_names_line_and_key():
    data = b"[MODEL]\nTYRESIDE = 'L\xe9FT'\nTYPE = 'CAR'\n[VERTICAL]\nFNOMIN = 4000\n"
    doc = read_tir(data, name="latin.tir")  # not UTF-8: read (and written) as Latin-1
    assert doc.with_values({"TYPE": "CAR \xe9"}).to_bytes() == data.replace(
        b"'CAR'", b"'CAR \xe9'")  # é is Latin-1
    edited = doc.with_values({"TYPE": "\u010cAR"})  # Č is not
    with pytest.raises(TyreFileError) as info:
        edited.to_bytes()
    err = info.value
    assert (err.file, err.line, err.section, err.key) == ("latin.tir", 3, "MODEL", "TYPE")
    assert err.message == "text '\u010c' cannot be written in the file's encoding (latin-1)"

