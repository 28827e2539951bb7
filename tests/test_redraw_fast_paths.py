"""The GUI redraw's fast paths give exactly what the plain paths give.

- ``MFResult.values_at`` against ``float(result[name][i])`` for every quantity, with
  full-shape, load-only and parameter-only intermediates;
- ``parse_use_mode``'s table of valid integers against the parser itself (values and
  errors), and non-int inputs still parsed the long way;
- ``Plot.y_extent``'s one-reduction path against the per-series rule it replaces, on
  random series with NaN and ±inf.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from explorer.compute import Plot, Series
from models import load_tyre
from models.use_mode import _parse, parse_use_mode

PRESET = Path(__file__).resolve().parents[1] / "presets" / "tyres" / "swift_205_60R15_manual.tir"


@pytest.fixture(scope="module")
def tyre():
    return load_tyre(PRESET)


@pytest.mark.parametrize("use_mode", [4, 3, 2, -4, 0])
def test_values_at_matches_indexing(tyre, use_mode):
    alpha = np.linspace(-0.3, 0.3, 7)
    # One load for the whole curve: load-only quantities keep a 0-d shape in the result.
    result = tyre.evaluate(4000.0, 0.05, alpha, 0.02, use_mode=use_mode)
    names = [*result, "not_a_quantity"]
    for i in range(alpha.size):
        at = result.values_at(i, names)
        assert "not_a_quantity" not in at
        expected = {n: float(result[n][i]) for n in result}
        assert at.keys() == expected.keys()
        for n, v in expected.items():
            assert at[n] == v or (math.isnan(v) and math.isnan(at[n])), n


def test_values_at_on_a_grid_uses_the_flat_index(tyre):
    Fz = np.array([[2000.0], [6000.0]])
    alpha = np.linspace(-0.2, 0.2, 5)
    result = tyre.evaluate(Fz, 0.0, alpha, 0.0)
    at = result.values_at(7, ["Fy", "Dy", "Cy"])  # row 1, column 2
    assert at == {"Fy": float(result.Fy[1, 2]), "Dy": float(result["Dy"][1, 2]),
                  "Cy": float(result["Cy"][1, 2])}


def test_values_at_computes_lazy_intermediates():
    big = load_tyre(PRESET)
    n = 70_000  # above models.blocks.BLOCK: intermediates are computed on first access
    alpha = np.linspace(-0.3, 0.3, n)
    result = big.evaluate(4000.0, 0.0, alpha, 0.0)
    assert result.values_at(n - 1, ["Ky", "Fy"]) == {"Ky": float(result["Ky"][n - 1]),
                                                     "Fy": float(result.Fy[n - 1])}


def test_parse_use_mode_table_matches_the_parser():
    for value in range(-40, 41):
        try:
            expected = _parse(value)
        except ValueError as err:
            with pytest.raises(ValueError) as raised:
                parse_use_mode(value)
            assert str(raised.value) == str(err)
        else:
            assert parse_use_mode(value) == expected
    # Not ints: the long way, as before.
    assert parse_use_mode(24.0) == _parse(4)
    assert parse_use_mode("-12") == _parse(-2)
    assert parse_use_mode(np.int64(3)) == _parse(3)
    with pytest.raises(ValueError):
        parse_use_mode(5)
    with pytest.raises(ValueError):
        parse_use_mode(2.5)


def _extent_per_series(series: list[np.ndarray]) -> tuple[float, float]:
    """The rule written out: each series' NaN-skipping bounds, non-finite ones dropped."""
    lows = [np.fmin.reduce(y) for y in series]
    highs = [np.fmax.reduce(y) for y in series]
    lows = [v for v in lows if math.isfinite(v)]
    highs = [v for v in highs if math.isfinite(v)]
    lo = min(lows) if lows else math.inf
    hi = max(highs) if highs else -math.inf
    return (float(lo), float(hi)) if lo <= hi else (0.0, 0.0)


def test_y_extent_matches_the_per_series_rule():
    rng = np.random.default_rng(4)
    x = np.arange(12.0)
    specials = np.array([np.nan, np.inf, -np.inf])
    for _ in range(400):
        ys = []
        for _ in range(rng.integers(1, 5)):
            y = rng.normal(0.0, 1000.0, x.size)
            spots = rng.random(x.size) < rng.choice([0.0, 0.1, 0.5, 1.0])
            y[spots] = rng.choice(specials, int(spots.sum()))
            ys.append(y)
        plot = Plot("k", "t", "x", "y", x,
                    tuple(Series(f"s{i}", "current", y) for i, y in enumerate(ys)))
        assert plot.y_extent() == _extent_per_series(ys)
