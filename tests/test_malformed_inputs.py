"""Regression suite over ../shared/malformed/ (its README is the contract): every `.tir`,
`.rdf` and CSV there is read correctly or refused as ``FILE:LINE: message`` (exit 2 in
the CLI) — never a traceback, never a hang, never a default silently put in for a value
the model uses, never NaN or inf in an output without a message naming rows and cause.

The commands run in-process through ``explorer.cli.main``: an exception other than the
refusal would fail the test with its traceback.
"""

from __future__ import annotations

import math
import re
import time
from pathlib import Path

import numpy as np
import pytest

from explorer.cli import main
from explorer.session import Session
from models import load_tyre
from models.errors import TyreFileError
from models.rdf import read_rdf
from tests.conftest import MANUAL_TYRE, PRESETS, SHARED

MALFORMED = SHARED / "malformed"
CAR = PRESETS / "tyres" / "mf52_205_60R15_car.tir"
CLEAT = PRESETS / "roads" / "cleat_10x50mm.rdf"
POINTS_CSV = "Fz,kappa,alpha,gamma\n4000,0.05,0.05,0\n2000,-0.1,-0.1,0.02\n"


def _files(kind: str) -> list[Path]:
    folder = MALFORMED / kind
    return sorted(p for p in folder.iterdir() if p.is_file()) if folder.is_dir() else []


def _ids(paths: list[Path]) -> list[str]:
    return [p.name for p in paths]


@pytest.fixture(autouse=True)
def _need_shared() -> None:
    if not MALFORMED.is_dir():
        pytest.skip(f"malformed inputs not available: {MALFORMED} is absent")


def _refusal_ok(text: str, name: str) -> None:
    """One ``FILE:LINE: message`` (or ``FILE: message`` where no line applies) line."""
    lines = [line for line in text.strip().splitlines() if line.startswith(name)]
    assert lines, f"no FILE:LINE: message for {name} in {text!r}"
    assert re.match(rf"{re.escape(name)}(:\d+)?: \S", lines[0]), lines[0]
    assert "Traceback" not in text


# Files read correctly today that must stay so, and what they hold.
READ_AS = {
    "bom_utf8.tir": ("FNOMIN", 4000.0),
    "cr_only.tir": ("FNOMIN", 4000.0),
    "crlf_mixed.tir": ("FNOMIN", 4000.0),
    "quoted_num.tir": None,
    "fortran_d.tir": None,
}
# Refused: a value the model uses is not a number, or the set cannot be right.
REFUSED = {
    "comma_decimal_PDY1.tir": "PDY1", "double_dot_PDY1.tir": "PDY1", "nan_PDY1.tir": "PDY1",
    "inf_PDY1.tir": "PDY1", "hex_value.tir": "PDY1", "typo_letter_PDY1.tir": "PDY1",
    "fullwidth_minus.tir": "PDY1", "underscore_num.tir": "FNOMIN",
    "unicode_digits.tir": "FNOMIN", "garbage_value_LMUY.tir": "LMUY",
    "use_mode_text.tir": "USE_MODE", "use_mode_float.tir": "USE_MODE",
    "use_mode_garbage.tir": "USE_MODE", "huge_FNOMIN.tir": "FNOMIN",
    "fzmin_gt_fzmax.tir": "FZMIN", "range_inverted.tir": "KPUMIN",
    "neg_FNOMIN.tir": "FNOMIN", "zero_FNOMIN.tir": "FNOMIN", "neg_inf_FNOMIN.tir": "FNOMIN",
    "zero_R0.tir": "UNLOADED_RADIUS", "trailing_garbage_after_value.tir": "PDY1",
}


@pytest.mark.parametrize("path", _files("tir"), ids=_ids(_files("tir")))
def test_tir_through_the_api(path: Path) -> None:
    start = time.process_time()
    try:
        tyre = load_tyre(path)
    except TyreFileError as err:
        assert time.process_time() - start < 0.5
        assert path.name not in READ_AS, f"{path.name} is read correctly today: {err}"
        _refusal_ok(str(err), path.name)
        if path.name in REFUSED:
            assert err.key == REFUSED[path.name] and err.line is not None, str(err)
        return
    assert time.process_time() - start < 0.5
    assert path.name not in REFUSED, f"{path.name} should be refused"
    if READ_AS.get(path.name):
        key, value = READ_AS[path.name]
        assert tyre.params[key] == value
    # Nothing the model uses was silently replaced: every unread value is of a key the
    # model does not use (a warning says so), and the outputs are finite.
    for entry in tyre.document.entries():
        if entry.unread:
            assert any(entry.key in w for w in tyre.warnings)
    r = tyre.evaluate(np.array([1000.0, 4000.0]), 0.05, 0.05, 0.0)
    assert all(np.all(np.isfinite(r[name])) for name in ("Fx", "Fy", "Mz"))


@pytest.mark.parametrize("path", _files("tir"), ids=_ids(_files("tir")))
def test_tir_through_check_and_eval(path: Path, tmp_path: Path, capsys) -> None:
    status = main(["check", str(path)])
    err = capsys.readouterr().err
    assert status in (0, 2)
    if status == 2:
        _refusal_ok(err, path.name)
    points = tmp_path / "in.csv"
    points.write_text(POINTS_CSV)
    out = tmp_path / "out.csv"
    eval_status = main(["eval", str(path), "-i", str(points), "-o", str(out)])
    eval_err = capsys.readouterr().err
    assert eval_status == status, eval_err  # the same verdict as check
    if eval_status == 2:
        _refusal_ok(eval_err, path.name)
        assert not out.exists()
    else:
        assert "nan" not in out.read_text().lower() and "inf" not in out.read_text().lower()


def test_the_gui_upload_refuses_and_keeps_the_tyre() -> None:
    session = Session.from_file(CAR)
    session.edit("LMUY", 0.9)
    before = session.tyre
    for name, _ in REFUSED.items():
        with pytest.raises(TyreFileError):
            session.load((MALFORMED / "tir" / name).read_bytes(), name)
        assert session.tyre is before and session.value("LMUY") == 0.9


@pytest.mark.parametrize("path", _files("rdf"), ids=_ids(_files("rdf")))
def test_rdf_through_the_api_envelope_and_swift(path: Path, tmp_path: Path, capsys) -> None:
    start = time.process_time()
    try:
        road = read_rdf(path)
    except TyreFileError as err:
        assert time.process_time() - start < 0.5
        _refusal_ok(str(err), path.name)
        road = None
    else:
        assert np.all(np.isfinite(road.x)) and np.all(np.isfinite(road.z_left))
    out = tmp_path / "env.csv"
    status = main(["envelope", str(MANUAL_TYRE), "--road", str(path), "-o", str(out),
                   "--dx", "0.01"])
    err = capsys.readouterr().err
    assert status in (0, 2), err
    if road is None:
        assert status == 2
    if status == 2:
        assert path.name in err and "Traceback" not in err
    else:
        assert "nan" not in out.read_text().lower()
    out = tmp_path / "swift.csv"
    status = main(["swift", str(MANUAL_TYRE), "--road", str(path), "--speed", "10",
                   "--duration", "0.05", "-o", str(out)])
    err = capsys.readouterr().err
    assert status in (0, 2), err
    if road is None:
        assert status == 2
    if status == 2:
        assert path.name in err or MANUAL_TYRE.name in err
        assert "Traceback" not in err
    else:
        text = out.read_text().lower()
        assert ("nan" not in text and "inf" not in text) or "row" in err


def test_rdf_duplicate_key_names_both_lines() -> None:
    road = read_rdf(MALFORMED / "rdf" / "dup_key.rdf")
    dup = [w for w in road.warnings if "repeated" in w]
    assert dup and re.search(r"dup_key\.rdf:\d+: .*first on line \d+", dup[0])


@pytest.mark.parametrize("path", _files("csv"), ids=_ids(_files("csv")))
def test_csv_through_eval(path: Path, tmp_path: Path, capsys) -> None:
    out = tmp_path / "out.csv"
    status = main(["eval", str(CAR), "-i", str(path), "-o", str(out)])
    err = capsys.readouterr().err
    assert status in (0, 2), err
    if status == 2:
        _refusal_ok(err, str(path))
        assert not out.exists()
        return
    text = out.read_text()
    assert "nan" not in text.lower() and "inf" not in text.lower()
    header = text.splitlines()[0].split(",")
    assert len(set(header)) == len(header), f"repeated column in {header}"


@pytest.mark.parametrize("name", ["underscore.csv", "arabic_digits.csv", "nan_cell.csv",
                                  "inf_cell.csv", "overflow.csv", "quoted_comma.csv",
                                  "text_cell.csv"])
def test_csv_numbers_are_strict(name: str, tmp_path: Path, capsys) -> None:
    assert main(["eval", str(CAR), "-i", str(MALFORMED / "csv" / name),
                 "-o", str(tmp_path / "o.csv")]) == 2
    assert re.search(rf"{re.escape(name)}:2: (alpha|Fz): ", capsys.readouterr().err)


def test_eval_output_has_each_column_once(tmp_path: Path) -> None:
    out = tmp_path / "out.csv"
    assert main(["eval", str(CAR), "-i", str(MALFORMED / "csv" / "bom.csv"),
                 "-o", str(out)]) == 0
    header = out.read_text().splitlines()[0].split(",")
    assert header[:4] == ["Fz", "kappa", "alpha", "gamma"] and "Fz_out" in header
    assert not math.isnan(float(out.read_text().splitlines()[1].split(",")[-1]))


@pytest.mark.parametrize(("name", "key"), [("height_huge.rdf", "HEIGHT"),
                                           ("start_huge.rdf", "START")])
def test_rdf_values_beyond_a_road_are_refused(name: str, key: str) -> None:
    with pytest.raises(TyreFileError, match="at most") as err:
        read_rdf(MALFORMED / "rdf" / name)
    assert err.value.key == key and err.value.line is not None
