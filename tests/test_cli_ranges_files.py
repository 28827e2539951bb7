"""CLI options with a sane range, a memory budget, and files that are never lost.

Every numeric option is checked before any work: each case below used to grow to ~24 GB,
hang, or end in a traceback. Writes are atomic, an output that is an input is refused
unless --force, and nothing is said to be done before the write succeeded."""

from __future__ import annotations

import errno
import os
import time
from pathlib import Path

import pytest

from explorer.cli import main
from models.tir import read_tir
from tests.conftest import MANUAL_TYRE, PRESETS

T = str(MANUAL_TYRE)
CAR = str(PRESETS / "tyres" / "mf52_205_60R15_car.tir")
ROAD = str(PRESETS / "roads" / "cleat_10x50mm.rdf")


@pytest.mark.parametrize(("argv", "option"), [
    (["transient", T, "--duration", "1e6"], "--duration"),
    (["transient", T, "--dt", "1e-9"], "--dt"),
    (["transient", T, "-m", "sine-alpha", "--frequency", "1e6"], "--frequency"),
    (["transient", T, "--speed", "1e400"], "--speed"),
    (["transient", T, "--speed", "inf"], "--speed"),
    (["transient", T, "-m", "sweep", "--points", "10000000"], "--points"),
    (["transient", T, "--fz", "-5"], "--fz"),
    (["transient", T, "--alpha", "nan"], "--alpha"),
    (["envelope", T, "--road", ROAD, "--dx", "1e-9"], "--dx"),
    (["envelope", T, "--road", ROAD, "--to", "inf"], "--to"),
    (["envelope", T, "--road", ROAD, "--increment", "0"], "--increment"),
    (["swift", T, "--road", ROAD, "--speed", "10", "-o", "x.csv", "--rate", "1e7"], "--rate"),
    (["swift", T, "--road", ROAD, "--speed", "10", "-o", "x.csv", "--rate", "0"], "--rate"),
    (["swift", T, "--road", ROAD, "--speed", "10", "-o", "x.csv", "--rate", "-1"], "--rate"),
    (["swift", T, "--road", ROAD, "--speed", "10", "-o", "x.csv", "--rate", "inf"], "--rate"),
    (["swift", T, "--road", ROAD, "--speed", "10", "-o", "x.csv", "--duration", "inf"],
     "--duration"),
    (["swift", T, "--road", ROAD, "--speed", "10", "-o", "x.csv", "--duration", "1e5"],
     "--duration"),
    (["swift", T, "--road", ROAD, "--speed", "-10", "-o", "x.csv"], "--speed"),
])
def test_out_of_range_options_are_refused_before_any_work(argv, option, capsys) -> None:
    start = time.perf_counter()
    with pytest.raises(SystemExit) as exit_:
        main(argv)
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert f"argument {option}" in err and "Traceback" not in err
    assert "outside" in err or "is not a" in err
    assert time.perf_counter() - start < 5.0


@pytest.mark.parametrize(("option", "value"), [
    ("--height", "inf"), ("--height", "1e9"), ("--load", "1e300"), ("--load", "nan"),
    ("--wheel-inertia", "1e9")])
def test_swift_axle_options_are_refused_before_the_run(option, value, tmp_path,
                                                       capsys) -> None:
    start = time.process_time()
    assert main(["swift", T, "--road", ROAD, "--speed", "10", "--duration", "30",
                 "-o", str(tmp_path / "x.csv"), option, value]) == 2
    assert time.process_time() - start < 1.0
    err = capsys.readouterr().err
    assert f"{option} must be" in err and "Traceback" not in err


def test_work_beyond_the_memory_budget_is_refused_with_what_it_needs(tmp_path, capsys) -> None:
    out = tmp_path / "x.csv"
    assert main(["swift", T, "--road", ROAD, "--speed", "10", "--rate", "1e5",
                 "--duration", "600", "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert "6e+07 rows would need about" in err and "GiB" in err and "--memory-budget" in err
    assert main(["transient", T, "--dt", "1e-6", "--duration", "3000"]) == 2
    assert "memory budget of 2 GiB" in capsys.readouterr().err
    assert main(["transient", T, "--memory-budget", "1e-6", "-o", str(out)]) == 2
    assert "memory budget of 1e-06 GiB" in capsys.readouterr().err
    assert not out.exists()
    assert main(["envelope", T, "--road", ROAD, "--dx", "1e-6", "--from=-1e5",
                 "--to", "1e5", "-o", str(out)]) == 2
    assert "rows would need" in capsys.readouterr().err


def test_an_unwritable_output_is_refused_before_the_run(tmp_path, capsys) -> None:
    start = time.process_time()
    assert main(["swift", T, "--road", ROAD, "--speed", "10", "--duration", "30",
                 "-o", str(tmp_path / "missing" / "x.csv")]) == 2
    assert time.process_time() - start < 1.0  # 30 s of SWIFT would take seconds
    assert "does not exist" in capsys.readouterr().err
    assert main(["transient", T, "-o", str(tmp_path)]) == 2
    assert "is a folder" in capsys.readouterr().err


def test_an_output_that_is_an_input_needs_force(tmp_path, capsys) -> None:
    tyre = tmp_path / "T.tir"
    tyre.write_bytes(Path(CAR).read_bytes())
    points = tmp_path / "in.csv"
    points.write_text("Fz,kappa,alpha,gamma\n4000,0,0.1,0\n")
    before = tyre.read_bytes()
    assert main(["eval", str(tyre), "-i", str(points), "-o", str(tyre)]) == 2
    assert "is also the input" in capsys.readouterr().err
    assert tyre.read_bytes() == before
    assert main(["edit", str(tyre), "LMUY=0.9", "-o", str(tyre)]) == 2
    assert tyre.read_bytes() == before
    assert main(["edit", str(tyre), "LMUY=0.9", "-o", str(tyre), "--force"]) == 0
    assert read_tir(tyre).entry("LMUY").value == 0.9
    # the input CSV replaced by its evaluation, with --force: read whole before replaced
    assert main(["eval", str(tyre), "-i", str(points), "-o", str(points), "--force"]) == 0
    assert points.read_text().splitlines()[0].endswith("Fz_out,Mx,My,Mz")


def test_a_failed_write_leaves_the_file_as_it_was(tmp_path, monkeypatch, capsys) -> None:
    """`edit F -o F` on a full disk: F stays whole, no temporary file is left, and the
    change is not reported as done."""
    tyre = tmp_path / "T.tir"
    tyre.write_bytes(Path(CAR).read_bytes())
    before = tyre.read_bytes()

    def full_disk(fd: int) -> None:
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(os, "fsync", full_disk)
    assert main(["edit", str(tyre), "LMUY=0.9", "-o", str(tyre), "--force"]) == 2
    captured = capsys.readouterr()
    assert "No space left on device" in captured.err and "LMUY" not in captured.out
    assert tyre.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["T.tir"]
    points = tmp_path / "in.csv"
    points.write_text("Fz,kappa,alpha,gamma\n4000,0,0.1,0\n")
    out = tmp_path / "out.csv"
    out.write_text("an older result\n")
    assert main(["eval", str(tyre), "-i", str(points), "-o", str(out)]) == 2
    assert out.read_text() == "an older result\n"


def test_a_bad_row_late_in_the_input_leaves_no_output(tmp_path) -> None:
    points = tmp_path / "in.csv"
    points.write_text("Fz,kappa,alpha,gamma\n" + "4000,0,0.1,0\n" * 12_000 + "4000,x,0,0\n")
    out = tmp_path / "out.csv"
    assert main(["eval", CAR, "-i", str(points), "-o", str(out)]) == 2
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["in.csv"]


def test_atomic_write_keeps_permissions(tmp_path) -> None:
    from models.files import atomic_write

    target = tmp_path / "f.txt"
    target.write_text("old")
    target.chmod(0o640)
    atomic_write(target, "new")
    assert target.read_text() == "new" and (target.stat().st_mode & 0o777) == 0o640
    link = tmp_path / "link.txt"
    link.symlink_to(target)
    atomic_write(link, b"via link")
    assert link.is_symlink() and target.read_bytes() == b"via link"
