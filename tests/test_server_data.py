"""`serve --data PATH` read in the background (explorer.server_data): progress to every
listener and the terminal, the data or the FILE:LINE error at the end, late listeners."""

from __future__ import annotations

import threading
from pathlib import Path

from explorer.server_data import ServerData
from models.measured.chunks import CHUNKED_ROWS
from tests.conftest import PRESETS

DATA = PRESETS / "data" / "synthetic_205_60R15.csv"


def big_csv(folder: Path) -> tuple[Path, int]:
    """The synthetic CSV repeated past CHUNKED_ROWS rows (so it is read in chunks)."""
    lines = DATA.read_text().splitlines()
    start = next(i for i, t in enumerate(lines) if t.startswith("ET,")) + 2
    copies = CHUNKED_ROWS // (len(lines) - start) + 2
    path = folder / "big.csv"
    path.write_text("\n".join(lines[:start] + lines[start:] * copies) + "\n")
    return path, (len(lines) - start) * copies


class Listener:
    def __init__(self) -> None:
        self.fractions: list[float] = []
        self.ended = threading.Event()
        self.source: ServerData | None = None

    def data_progress(self, fraction: float) -> None:
        self.fractions.append(fraction)

    def data_read(self, source: ServerData) -> None:
        self.source = source
        self.ended.set()


def test_progress_reaches_every_listener_and_the_terminal(tmp_path) -> None:
    path, rows = big_csv(tmp_path)
    said: list[str] = []
    source = ServerData(path, echo=said.append)
    first, second, gone = Listener(), Listener(), Listener()
    assert source.subscribe(first) and source.subscribe(second) and source.subscribe(gone)
    source.unsubscribe(gone)
    source.start()
    assert first.ended.wait(60) and second.ended.wait(60)
    assert source.done.is_set() and source.error is None and len(source.data) == rows
    for listener in (first, second):
        assert listener.source is source
        assert any(0.0 < f < 1.0 for f in listener.fractions), listener.fractions
        assert listener.fractions == sorted(listener.fractions)
    assert gone.fractions == [] and gone.source is None
    assert said[0].startswith(f"reading {path} in the background")
    steps = [line for line in said if line.startswith(f"reading {path}: ")]
    assert 1 <= len(steps) <= 10 and all(line.endswith("%") for line in steps)
    assert said[-1] == f"read {path}: {rows} rows"
    # a listener coming after the end hears nothing and reads the state
    assert not source.subscribe(Listener())


def test_a_bad_file_ends_in_its_file_line_error_and_nothing_else(tmp_path) -> None:
    lines = DATA.read_text().splitlines()
    start = next(i for i, t in enumerate(lines) if t.startswith("ET,")) + 2
    lines[start + 3] = lines[start + 3].replace(",", ",x", 1)
    bad = tmp_path / "bad.csv"
    bad.write_text("\n".join(lines) + "\n")
    said: list[str] = []
    listener = Listener()
    source = ServerData(bad, echo=said.append)
    source.subscribe(listener)
    source.start()
    assert listener.ended.wait(60)
    assert source.data is None
    assert source.error is not None and f"bad.csv:{start + 4}:" in source.error
    assert said[-1].startswith("error: ") and "keeps running" in said[-1]


def test_start_twice_reads_once(tmp_path) -> None:
    said: list[str] = []
    source = ServerData(DATA, echo=said.append)
    assert source.start() is source.start()
    assert source.done.wait(60)
    assert sum(line.startswith("read ") for line in said) == 1


def test_without_echo_nothing_is_printed(capsys) -> None:
    source = ServerData(DATA, echo=None).start()
    assert source.done.wait(60)
    assert capsys.readouterr().err == ""
