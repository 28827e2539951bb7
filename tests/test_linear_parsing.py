"""Parsing is linear in the input: no file under the 5 MiB upload cap holds a reader, the
writer or another session for more than half a second (issue 11, first defect).

The times are CPU times of this process (``time.process_time``), so a busy machine does not
make them fail; the adversarial inputs took seconds to hours before the fix.
"""

from __future__ import annotations

import contextlib
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from explorer.session import MAX_UPLOAD_BYTES, Session
from models import load_tyre
from models.errors import TyreFileError
from models.rdf import read_rdf
from models.tir import read_tir
from models.tir.lexer import MAX_LINE_LENGTH, MAX_LINES, MAX_SECTIONS, MAX_TABLE_NUMBERS
from tests.conftest import PRESETS, ROOT, SHARED

LIMIT_S = 0.5
CAR = PRESETS / "tyres" / "mf52_205_60R15_car.tir"
BASE = CAR.read_text()
CLEAT = (PRESETS / "roads" / "cleat_10x50mm.rdf").read_text()
MAKE_LARGE = SHARED / "malformed" / "make_large.py"


def _fill(head: str, unit: str, tail: str = "\n") -> str:
    """``head`` + ``unit`` repeated up to just under the upload cap + ``tail``."""
    n = (MAX_UPLOAD_BYTES - len(head) - len(tail) - 1) // len(unit)
    return head + unit * n + tail


def _tir_inputs() -> dict[str, str]:
    return {
        "header_spaces": _fill(BASE + "[A", " ", "x\n"),
        "header_dashes": _fill(BASE + "[A", "-", "x\n"),
        "header_open": _fill(BASE + "[", "A "),
        "key_name": _fill(BASE + "[X]\n", "K"),
        "key_spaces": _fill(BASE + "[X]\nK", " ", "x\n"),
        "digits": _fill(BASE + "[X]\nK = ", "1", "x\n"),
        "row": _fill(BASE, "1.0 ", "x\n"),
        "many_keys": _fill(BASE + "[X]\n", "K = 1\n", ""),
        "many_sections": _fill(BASE, "[S]\n", ""),
        "many_rows": _fill(BASE + "[SHAPE]\n", "1 2\n", ""),
        "banner_comment": _fill(BASE + "$---", " ", "x\n"),
        "long_comment": _fill(BASE + "$", "x"),
    }


def _cpu(fn) -> tuple[float, object]:
    start = time.process_time()
    try:
        result: object = fn()
    except TyreFileError as err:
        result = err
    return time.process_time() - start, result


@pytest.mark.parametrize("name", sorted(_tir_inputs()))
def test_adversarial_tir_read_or_refused_in_half_a_second(name: str) -> None:
    text = _tir_inputs()[name]
    assert len(text.encode()) <= MAX_UPLOAD_BYTES
    seconds, result = _cpu(lambda: load_tyre(text.encode(), name=f"{name}.tir"))
    assert seconds <= LIMIT_S, f"{name}: {seconds:.2f} s"
    if isinstance(result, TyreFileError):
        assert f"{name}.tir:" in str(result)  # FILE:LINE: message


def test_limits_are_said_with_the_line() -> None:
    with pytest.raises(TyreFileError, match=rf"{MAX_LINE_LENGTH}") as err:
        read_tir(BASE + "[A" + " " * 10_000 + "x\n")
    assert err.value.line == BASE.count("\n") + 1
    with pytest.raises(TyreFileError, match=f"more than {MAX_SECTIONS} sections"):
        read_tir(BASE + "[S]\nK = 1\n" * (MAX_SECTIONS + 1))
    with pytest.raises(TyreFileError, match=f"more than {MAX_LINES} lines"):
        read_tir(BASE + "[X]\n" + "K = 1\n" * MAX_LINES)
    with pytest.raises(TyreFileError, match=f"more than {MAX_TABLE_NUMBERS} numbers"):
        read_tir(BASE + "[SHAPE]\n" + "1 2\n" * MAX_TABLE_NUMBERS)


def test_section_headers_still_read_as_before() -> None:
    text = BASE + "  [ Extra  Section-Two ]   $ comment\nK = 1\n[ok]!c\nJ = 2\n"
    doc = read_tir(text)
    assert doc.entry("EXTRA_SECTION_TWO.K").value == 1.0
    assert doc.entry("OK.J").value == 2.0
    for bad in ("[A x] y", "[A", "[]", "[A]]", "[-A]"):
        with pytest.raises(TyreFileError, match="malformed section header"):
            read_tir(BASE + bad + "\n")


def test_table_rows_still_read_as_before() -> None:
    doc = read_tir(BASE.replace("{radial width}\n", "{radial width}\n 0.5, 1.5; 2e-1  $ c\n"))
    assert doc.table("SHAPE").rows[0] == (0.5, 1.5, 0.2)
    for bad in (", 1 2", "1 2 x", "1 2 nan"):
        with pytest.raises(TyreFileError, match="not a line"):
            read_tir(BASE.replace("{radial width}\n", f"{{radial width}}\n{bad}\n"))


def test_writer_creating_a_section_next_to_a_crafted_banner_is_linear() -> None:
    text = _tir_inputs()["banner_comment"]
    doc = read_tir(text)
    assert "INERTIA" not in doc.sections()
    seconds, edited = _cpu(lambda: doc.with_values({"INERTIA.MASS": 9.3}))
    assert seconds <= LIMIT_S, f"{seconds:.2f} s"
    assert read_tir(edited.to_bytes()).entry("INERTIA.MASS").value == 9.3


def test_banners_of_a_new_section_follow_the_file() -> None:
    """ADAMS-style banners (dashes filled up to one width) are copied for a new section."""
    text = ("$-----------units\n[UNITS]\nLENGTH = 'meter'\n"
            "$-----------model\n[MODEL]\nFITTYP = 6\n"
            "$-------dimension\n[DIMENSION]\nUNLOADED_RADIUS = 0.3\n"
            "$--------vertical\n[VERTICAL]\nFNOMIN = 4000\n")
    out = read_tir(text).with_values({"INERTIA.MASS": 9.3}).to_bytes().decode()
    above = out[: out.index("[INERTIA]")].rstrip().splitlines()[-1]
    assert above == "$---------inertia"  # the width of the others (17)


def _rdf_inputs() -> dict[str, str]:
    return {
        "header_spaces": _fill(CLEAT + "[A", " ", "x\n"),
        "digits": _fill(CLEAT + "[X]\nK = ", "1", "x\n"),
        "digits_point": _fill(CLEAT + "[X]\nK = 1", "1", ".x\n"),
        "many_lines": _fill(CLEAT + "[X]\n", "K = 1\n", ""),
        "many_rows": _fill(CLEAT + "(XZ_DATA)\n", "1 2\n", ""),
    }


@pytest.mark.parametrize("name", sorted(_rdf_inputs()))
def test_adversarial_rdf_read_or_refused_in_half_a_second(name: str) -> None:
    text = _rdf_inputs()[name]
    seconds, result = _cpu(lambda: read_rdf(text.encode(), name=f"{name}.rdf"))
    assert seconds <= LIMIT_S, f"{name}: {seconds:.2f} s"
    if isinstance(result, TyreFileError):
        assert f"{name}.rdf:" in str(result)


def test_rdf_numbers_are_the_tir_numbers() -> None:
    road = read_rdf(CLEAT.replace("HEIGHT", "HEIGHT = 1.0d1\n$", 1), name="d.rdf")
    assert road.parameters["HEIGHT"] == pytest.approx(0.01)  # mm, Fortran exponent
    for bad in ("\u0661\u0660", "1_0", "0x10"):
        with pytest.raises(TyreFileError, match="HEIGHT"):
            read_rdf(CLEAT.replace("HEIGHT", f"HEIGHT = {bad}\n$", 1), name="x.rdf")


@pytest.fixture(scope="module")
def large_files(tmp_path_factory: pytest.TempPathFactory) -> list[Path]:
    if not MAKE_LARGE.is_file():
        pytest.skip(f"malformed inputs not available: {MAKE_LARGE} is absent")
    out = tmp_path_factory.mktemp("large")
    subprocess.run([sys.executable, str(MAKE_LARGE), str(out)], cwd=ROOT, check=True,
                   capture_output=True)
    files = sorted(out.glob("*.tir"))
    assert len(files) >= 5
    return files


def test_make_large_files_read_or_refused_in_half_a_second(large_files: list[Path]) -> None:
    for path in large_files:
        seconds, result = _cpu(lambda p=path: load_tyre(p))
        assert seconds <= LIMIT_S, f"{path.name}: {seconds:.2f} s"
        if isinstance(result, TyreFileError):
            assert str(result).startswith(f"{path.name}:")


def test_another_session_redraws_while_one_parses() -> None:
    """While one tab's upload is parsed (in a worker thread, as the server does), another
    tab's redraw is not held up by more than half a second: the parse never holds the
    interpreter lock for long (a regex call would, for all of its run)."""
    uploads = [text.encode() for text in _tir_inputs().values()]
    parsing, other = Session.from_file(CAR), Session.from_file(CAR)

    def redraw(i: int) -> float:
        start = time.perf_counter()
        other.set_point(Fz=3000.0 + i % 7 * 100.0)
        other.curves()
        return time.perf_counter() - start

    alone = max(redraw(i) for i in range(10))
    done = threading.Event()

    def upload_all() -> None:
        for data in uploads:
            with contextlib.suppress(TyreFileError):
                parsing.load(data, "upload.tir")
        done.set()

    worker = threading.Thread(target=upload_all)
    worst = 0.0
    redraws = 0
    worker.start()
    try:
        while not done.is_set():
            worst = max(worst, redraw(redraws))
            redraws += 1
    finally:
        worker.join()
    assert redraws >= 2
    assert worst - alone <= LIMIT_S, (
        f"a redraw took {worst:.2f} s during the uploads ({alone:.3f} s alone)")
