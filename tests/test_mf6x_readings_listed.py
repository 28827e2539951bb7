"""The MF 6.x readings listed in ARCHITECTURE.md are those of models.mf6x.readings, each
at a place that exists, and the module's own numbered list has the same readings."""

from __future__ import annotations

import importlib
import re

from models.mf6x import readings
from tests.conftest import ROOT

ITEM = re.compile(r"^  (\d+)\. (.+) — `models/mf6x/(\w+)\.py:(\w+)`$")


def _architecture_items() -> list[tuple[int, str, str, str]]:
    text = (ROOT / "ARCHITECTURE.md").read_text(encoding="utf-8")
    start = text.index("- MF-Tyre 6.1/6.2: where TNO's implementation")
    block = text[start:].split("\n- ", 1)[0]  # up to the next item of the outer list
    items = []
    for line in block.splitlines()[1:]:
        m = ITEM.match(line)
        if m:
            items.append((int(m[1]), m[2], m[3], m[4]))
    return items


def test_architecture_lists_every_reading_as_the_module_does() -> None:
    assert _architecture_items() == list(readings.READINGS)
    assert [n for n, *_ in readings.READINGS] == list(range(1, 20))


def test_each_listed_place_exists() -> None:
    for number, _, module, name in readings.READINGS:
        mod = importlib.import_module(f"models.mf6x.{module}")
        assert hasattr(mod, name), f"reading {number}: models.mf6x.{module}.{name} is gone"


def test_the_module_docstring_numbers_the_same_readings() -> None:
    doc = readings.__doc__ or ""
    numbers = [int(n) for n in re.findall(r"^(\d+)\. ", doc, flags=re.MULTILINE)]
    assert numbers == [n for n, *_ in readings.READINGS]
