"""The readers' optional progress callback: called as the rows are parsed, ending at 1.0,
with the data read exactly as without it (the chunks are cut at line ends)."""

from __future__ import annotations

import numpy as np
import pytest

from models.errors import TyreFileError
from models.measured import read_data, write_tydex
from models.measured.chunks import CHUNKED_ROWS, CHUNKS
from models.measured.data import finalise


def _big(rows: int):
    rng = np.random.default_rng(7)
    channels = {"alpha": rng.uniform(-0.2, 0.2, rows), "kappa": np.zeros(rows),
                "gamma": np.zeros(rows), "Fz": rng.uniform(2000.0, 6000.0, rows),
                "Fy": rng.uniform(-5000.0, 5000.0, rows)}
    return finalise("<big>", channels)


def _csv(data) -> bytes:
    columns = ["alpha", "kappa", "gamma", "Fz", "Fy"]
    body = np.column_stack([data[c] for c in columns])
    lines = [",".join(columns)] + [",".join(f"{v:.9g}" for v in row) for row in body]
    return "\n".join(lines).encode()


@pytest.mark.parametrize("kind", ["csv", "tdx"])
def test_progress_rises_to_one_and_the_data_is_unchanged(kind):
    data = _big(3 * CHUNKED_ROWS // 2)
    raw = _csv(data) if kind == "csv" else write_tydex(data).encode()
    name = f"big.{kind}"
    seen: list[float] = []
    with_progress = read_data(raw, name=name, progress=seen.append)
    without = read_data(raw, name=name)
    assert 5 <= len(seen) <= CHUNKS and seen[-1] == 1.0
    assert all(0.0 < f <= 1.0 for f in seen) and seen == sorted(seen)
    assert len(with_progress) == len(without) == len(data)
    for key in without.channels:
        np.testing.assert_array_equal(with_progress[key], without[key])
    np.testing.assert_allclose(with_progress["Fy"], data["Fy"], rtol=1e-8)


def test_small_files_report_once_and_bad_rows_are_still_named():
    seen: list[float] = []
    read_data(b"SA,FZ,FY\n1,4000,10\n2,4000,20\n", name="small.csv", progress=seen.append)
    assert seen == [1.0]
    data = _big(CHUNKED_ROWS + 10)
    text = _csv(data).decode().split("\n")
    text[CHUNKED_ROWS] = "0.1,0,0,x,5"  # a bad cell in a late chunk
    with pytest.raises(TyreFileError) as err:
        read_data("\n".join(text).encode(), name="bad.csv", progress=lambda f: None)
    assert err.value.line == CHUNKED_ROWS + 1 and "'x' is not a number" in str(err.value)
