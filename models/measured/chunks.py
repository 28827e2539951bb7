"""numpy's C text parser over a data block in chunks, reporting progress between them.

Reading a million rows takes seconds; a GUI wants to show how far it is. Without a progress
callback (the CLI, the API) the block is parsed in one call as before; with one, in
``CHUNKS`` pieces cut at line ends (found with ``str.find``, no pass over the lines), and
``progress(fraction)`` is called after each with the fraction of the text parsed.
"""

from __future__ import annotations

import io
from collections.abc import Callable

import numpy as np

Progress = Callable[[float], object]

CHUNKS = 20            # pieces of a block read with a progress callback
CHUNKED_ROWS = 50_000  # smaller blocks are read in one piece (and report 1.0 at once)


def load_block(text: str, rows: int, width: int, delimiter: str | None,
               progress: Progress | None = None) -> np.ndarray | None:
    """The block as an (rows, width) float array, or None when numpy refuses a piece or
    the shape differs (the caller's line-by-line pass then names the row at fault)."""

    def parse(part: str) -> np.ndarray:
        return np.loadtxt(io.StringIO(part), dtype=float, ndmin=2, comments=None,
                          delimiter=delimiter)

    if progress is None or rows < CHUNKED_ROWS:
        try:
            table = parse(text)
        except ValueError:
            return None
        if progress is not None:
            progress(1.0)
        return table if table.shape == (rows, width) else None
    parts: list[np.ndarray] = []
    size, start = len(text), 0
    for piece in range(1, CHUNKS + 1):
        end = size if piece == CHUNKS else text.find("\n", piece * size // CHUNKS)
        if end < 0:
            end = size
        if end > start:
            try:
                parts.append(parse(text[start:end]))
            except ValueError:
                return None
            start = end + 1
            progress(min(1.0, start / size))
        if start >= size:
            break
    if not parts:
        return None
    table = np.concatenate(parts) if len(parts) > 1 else parts[0]
    return table if table.shape == (rows, width) else None
