"""`tyre-explorer check` and `tyre-explorer edit`, run through a parser holding just these two
subcommands (the other subcommands belong to other modules and are tested there)."""

from __future__ import annotations

import argparse
import json

import pytest

from explorer.commands import check, edit
from models.errors import TyreFileError
from models.tir import read_tir
from tests.conftest import MANUAL_TYRE

NEGATIVE = "jcmadsen_NOT_TNO_matlab_style_235_60R16.tir"


def cli(*argv: str) -> int:
    """What explorer.cli.main does, with only check and edit registered."""
    parser = argparse.ArgumentParser(prog="tyre-explorer")
    sub = parser.add_subparsers(dest="command", required=True)
    check.register(sub)
    edit.register(sub)
    args = parser.parse_args(list(map(str, argv)))
    try:
        return args.func(args)
    except TyreFileError as err:
        import sys

        print(err, file=sys.stderr)
        return 2


MM_FILE = (
    "[UNITS]\nLENGTH = 'mm'\nFORCE = 'kN'\nANGLE = 'degree'\n"
    "[MODEL]\nFITTYP = 21       $ MF-Tyre 5.2\n"
    "[DIMENSION]\nUNLOADED_RADIUS = 313.5   $ free radius\n"
    "[VERTICAL]\nFNOMIN = 4\n"
    "[SCALING_COEFFICIENTS]\nLMUY = 1\n"
)


# --- check -----------------------------------------------------------------------------

def test_check_one_line_per_file(capsys, shared_tir_dir):
    files = [MANUAL_TYRE, shared_tir_dir / "teasit_mf61_fsae_obfuscated_empty_values.tir"]
    assert cli("check", *files) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 2
    assert lines[0].startswith("swift_205_60R15_manual.tir: SWIFT-Tyre 1.0 | 199 parameters")
    warnings = len(read_tir(MANUAL_TYRE).warnings)
    assert "units SI" in lines[0]
    assert f"{warnings} warning{'s' if warnings > 1 else ''}: line 54: [MODEL] FITITYP" in lines[0]
    assert lines[1].startswith("teasit_mf61_fsae_obfuscated_empty_values.tir: MF-Tyre 6.1 |")


def test_check_line_shortens_long_notes_and_shows_two(capsys, tmp_path):
    path = tmp_path / "odd.tir"
    # FITTYP 5 against a 5.2 format (a long note), TYPE against the format (a short one)
    path.write_text("[MODEL]\nPROPERTY_FILE_FORMAT = 'PAC2002'\nFITTYP = 5\n"
                    "TYPE = 'MOTORCYCLE'\n")
    assert cli("check", path) == 0
    notes = capsys.readouterr().out.strip().split(" | ")[3]
    long_note, short_note = notes.removeprefix("2 notes: ").split("; ")
    assert long_note.startswith("FITTYP = 5 is MF-Tyre 5.0/5.1 while PROPERTY_FILE_FORMAT "
                                "'PAC2002' is a 5.2-level format (they disagree)")
    assert len(long_note) == 150 and long_note.endswith("...")
    assert short_note == ("TYPE 'MOTORCYCLE' suggests MF-MCTyre 1.1, but "
                          "PROPERTY_FILE_FORMAT 'PAC2002' says MF-Tyre 5.2: read as MF-Tyre 5.2")


def test_check_reports_unit_conversions(capsys, tmp_path):
    path = tmp_path / "mm.tir"
    path.write_text(MM_FILE)
    assert cli("check", path) == 0
    out = capsys.readouterr().out
    assert "units mm -> m, degree -> rad, kN -> N (converted to SI)" in out
    assert "MF-Tyre 5.2" in out


def test_check_malformed_file_exits_2_without_traceback(capsys, shared_tir_dir):
    code = cli("check", MANUAL_TYRE, shared_tir_dir / NEGATIVE)
    captured = capsys.readouterr()
    assert code == 2
    assert captured.out.startswith("swift_205_60R15_manual.tir: ")  # the good file is still checked
    assert captured.err.startswith(f"{NEGATIVE}:1: not a line of a TNO tyre property file")
    assert "Traceback" not in captured.err


def test_check_json(capsys, tmp_path):
    path = tmp_path / "mm.tir"
    path.write_text(MM_FILE)
    assert cli("check", "--json", path) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["file"] == "mm.tir" and data["model"] == "MF-Tyre 5.2"
    assert data["units"] == {"LENGTH": "mm", "FORCE": "kN", "ANGLE": "degree"}
    assert data["parameters"]["UNLOADED_RADIUS"] == 0.3135
    assert data["parameters"]["FNOMIN"] == 4000.0
    dimension = next(s for s in data["sections"] if s["name"] == "DIMENSION")
    (radius,) = dimension["parameters"]
    assert radius == {"key": "UNLOADED_RADIUS", "line": 8, "text": "313.5", "value": 0.3135,
                      "known": True, "unit": "m", "file_unit": "mm", "factor": 0.001}
    assert data["defaults"]["LMUX"] == 1.0
    assert any("LMUX" in w for w in data["warnings"])


def test_check_json_gives_keys_unknown_to_the_schema_as_written(capsys, tmp_path):
    path = tmp_path / "mm.tir"
    path.write_text(MM_FILE + "[DIMENSION]\nBOTTOMING_RADIUS = 150   $ mm, but who knows\n")
    assert cli("check", "--json", path) == 0
    data = json.loads(capsys.readouterr().out)
    dimension = next(s for s in data["sections"] if s["name"] == "DIMENSION")
    bottoming = dimension["parameters"][-1]
    # 150, not 0.15 m: with no dimension in the schema, [UNITS] LENGTH is not applied
    assert bottoming == {"key": "BOTTOMING_RADIUS", "line": 14, "text": "150",
                         "value": 150.0, "known": False, "unit": None,
                         "note": "unit unknown, value as written"}
    assert data["unknown_parameters"] == {"BOTTOMING_RADIUS": 150.0}
    assert "BOTTOMING_RADIUS" not in data["parameters"]
    assert data["parameters"]["UNLOADED_RADIUS"] == 0.3135


def test_check_json_of_the_citybus_inflation_pressure(capsys, shared_tir_dir):
    path = shared_tir_dir / "chrono_pac2002_citybus_tire_conditions.tir"
    assert cli("check", "--json", path) == 0
    data = json.loads(capsys.readouterr().out)
    conditions = next(s for s in data["sections"] if s["name"] == "TIRE_CONDITIONS")
    pressure = next(p for p in conditions["parameters"] if p["key"] == "IP")
    assert (pressure["value"], pressure["unit"]) == (800000.0, None)  # pascal, not "1"
    assert {"IP", "IP_NOM", "BOTTOMING_RADIUS"} <= set(data["unknown_parameters"])
    assert not {"IP", "IP_NOM", "BOTTOMING_RADIUS"} & set(data["parameters"])


def test_check_json_of_the_manual_tyre_has_its_table(capsys):
    assert cli("check", "--json", MANUAL_TYRE) == 0
    data = json.loads(capsys.readouterr().out)
    shape = next(s for s in data["sections"] if s["name"] == "SHAPE")
    assert shape["table"]["columns"] == ["radial", "width"]
    assert shape["table"]["rows"][0] == [1.0, 0.0]


def test_check_model_override(capsys):
    assert cli("check", "--model", "mc11", MANUAL_TYRE) == 0
    assert "MF-MCTyre 1.1" in capsys.readouterr().out


# --- edit ------------------------------------------------------------------------------

def test_edit_in_file_units(capsys, tmp_path):
    path, out = tmp_path / "mm.tir", tmp_path / "out.tir"
    path.write_text(MM_FILE)
    assert cli("edit", path, "unloaded_radius=320", "VERTICAL.FNOMIN=4.5", "LMUX=0.95",
               "--output", out) == 0
    text = out.read_text()
    assert "UNLOADED_RADIUS = 320.0   $ free radius\n" in text  # mm, comment column kept
    assert "FNOMIN = 4.5\n" in text  # kN
    assert "LMUY = 1\nLMUX = 0.95\n" in text  # a known key added to its section
    doc = read_tir(out)
    assert (doc.value("UNLOADED_RADIUS"), doc.value("FNOMIN")) == (0.32, 4500.0)
    report = capsys.readouterr().out
    assert "[DIMENSION] UNLOADED_RADIUS: 313.5 -> 320.0" in report
    assert "[SCALING_COEFFICIENTS] LMUX: (absent) -> 0.95" in report


def test_edit_adds_a_key_and_a_section_each_where_it_belongs(capsys, tmp_path):
    path, out = tmp_path / "t.tir", tmp_path / "out.tir"
    path.write_text("[MODEL]\nFITTYP = 6\n[DIMENSION]\nUNLOADED_RADIUS = 0.3135\n")
    assert cli("edit", path, "WIDTH=0.205", "LMUY=0.9", "-o", out) == 0
    assert out.read_text() == ("[MODEL]\nFITTYP = 6\n[DIMENSION]\nUNLOADED_RADIUS = 0.3135\n"
                               "WIDTH           = 0.205\n"
                               "[SCALING_COEFFICIENTS]\nLMUY            = 0.9\n")
    report = capsys.readouterr().out.splitlines()
    assert report == ["[DIMENSION] WIDTH: (absent) -> 0.205",
                      "[SCALING_COEFFICIENTS] LMUY: (absent) -> 0.9"]


def test_edit_without_assignments_rewrites_unchanged(tmp_path, shared_tir_dir):
    source = shared_tir_dir / "chrono_mf05_truck_goodyear_335_65R22_5_60psi_dup_section.tir"
    out = tmp_path / "same.tir"
    assert cli("edit", source, "-o", out) == 0
    assert out.read_bytes() == source.read_bytes()


def test_edit_text_value(tmp_path):
    out = tmp_path / "out.tir"
    assert cli("edit", MANUAL_TYRE, "TYRESIDE='RIGHT'", "TYPE=MOTORCYCLE", "-o", out) == 0
    doc = read_tir(out)
    assert doc.value("TYPE") == "MOTORCYCLE"
    assert doc.value("TYRESIDE") == "RIGHT"
    assert "TYPE                      = 'MOTORCYCLE'" in out.read_text()


def test_edit_text_keys_take_numbers_as_text(capsys, tmp_path):
    car = MANUAL_TYRE.parent / "mf52_205_60R15_car.tir"
    out = tmp_path / "out.tir"
    assert cli("edit", car, "PROPERTY_FILE_FORMAT=61", "-o", out) == 0
    assert "PROPERTY_FILE_FORMAT      = '61'\n" in out.read_text()
    assert read_tir(out).value("PROPERTY_FILE_FORMAT") == "61"
    assert "[MODEL] PROPERTY_FILE_FORMAT: 'MF_05' -> '61'" in capsys.readouterr().out
    # a key the schema does not know keeps the kind its value has in the file
    vendor = tmp_path / "vendor.tir"
    vendor.write_text("[VENDOR]\nTEST_NUMBER = 'X12'\nRUNS = 3\n")
    assert cli("edit", vendor, "TEST_NUMBER=123", "RUNS=4", "-o", out) == 0
    assert out.read_text() == "[VENDOR]\nTEST_NUMBER = '123'\nRUNS = 4\n"


def test_edit_to_stdout(capsysbinary, tmp_path):
    path = tmp_path / "mm.tir"
    path.write_text(MM_FILE)
    assert cli("edit", path, "LMUY=0.9", "-o", "-") == 0
    captured = capsysbinary.readouterr()
    assert captured.out == MM_FILE.replace("LMUY = 1", "LMUY = 0.9").encode()
    assert b"LMUY: 1 -> 0.9" in captured.err


@pytest.mark.parametrize(("assignment", "message"), [
    ("NO_SUCH_KEY=1", "mm.tir: NO_SUCH_KEY: unknown parameter: neither in the file nor"),
    ("MODEL.NO_SUCH_KEY=1", "mm.tir: [MODEL] NO_SUCH_KEY: unknown parameter in [MODEL]"),
    ("LMUY=abc", "mm.tir: [SCALING_COEFFICIENTS] LMUY: not a number: 'abc'"),
    ("FNOMIN=heavy", "mm.tir: [VERTICAL] FNOMIN: not a number: 'heavy'"),
    ("PDX3=1e999", "mm.tir: PDX3: number '1e999' is out of range"),
    ("LMUY", "mm.tir: expected KEY=VALUE, got 'LMUY'"),
    ("UNITS.LENGTH=furlong", "mm.tir:2: [UNITS] LENGTH: unknown length unit 'furlong'"),
])
def test_edit_errors_exit_2_naming_the_key(capsys, tmp_path, assignment, message):
    path, out = tmp_path / "mm.tir", tmp_path / "out.tir"
    path.write_text(MM_FILE)
    assert cli("edit", path, assignment, "-o", out) == 2
    err = capsys.readouterr().err
    assert err.startswith(message), err
    assert not out.exists()


def test_edit_cli_reports_an_unwritable_character(capsys, tmp_path):
    path, out = tmp_path / "latin.tir", tmp_path / "out.tir"
    path.write_bytes(b"[MODEL]\nTYRESIDE = 'L\xe9FT'\nTYPE = 'CAR'\n")
    assert cli("edit", path, "TYPE=\u010cAR", "-o", out) == 2
    assert capsys.readouterr().err.startswith(
        "latin.tir:3: [MODEL] TYPE: text '\u010c' cannot be written in the file's encoding")
    assert not out.exists()


def test_edit_of_a_malformed_file(capsys, tmp_path, shared_tir_dir):
    assert cli("edit", shared_tir_dir / NEGATIVE, "LMUY=1", "-o", tmp_path / "x.tir") == 2
    assert capsys.readouterr().err.startswith(f"{NEGATIVE}:1: ")
