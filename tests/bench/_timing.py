"""What the benchmark scripts share (``make bench`` skips this ``_``-prefixed module).

Importing it puts the project root on ``sys.path``, so each script runs as
``python tests/bench/NAME.py`` from the repository root. Times are best-of-N: on a shared
machine the least disturbed run is the one closest to what the code costs. The wall time
includes waiting for a core; the CPU time is what this process spent.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import NamedTuple

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

TYRES = ROOT / "presets" / "tyres"
ROADS = ROOT / "presets" / "roads"


class Timing(NamedTuple):
    wall: float  # least wall time over the repeats [s]
    cpu: float  # least CPU time of this process over the repeats [s]
    result: object  # what the last call returned


def best_of(fn: Callable[[], object], repeats: int, *, warm_up: bool = False) -> Timing:
    """Call ``fn`` ``repeats`` times (after one untimed call with ``warm_up``)."""
    if warm_up:
        fn()  # imports, caches
    wall = cpu = float("inf")
    result = None
    for _ in range(repeats):
        w0, c0 = time.perf_counter(), time.process_time()
        result = fn()
        wall = min(wall, time.perf_counter() - w0)
        cpu = min(cpu, time.process_time() - c0)
    return Timing(wall, cpu, result)
