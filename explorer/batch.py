"""Named blocks of model inputs, evaluated together in one vectorised ``evaluate`` call.

A plot's curve is a block: a sweep of one input with the others at the operating point.
A family curve is the same sweep at another load or camber: ``add(..., like="alpha")``
says so. When every block is at one load and camber (only κ, α and V_x vary inside a
block), the batch is laid out as a grid: one row per distinct (F_z, γ), the columns
the blocks' κ, α and V_x end to end, each family block in its own row under its base
block's columns. The model keeps load- and camber-only work in the shape of F_z and γ
(models.mf52.evaluate), so on the grid that work is done once per row instead of once
per point. Otherwise (a block sweeping F_z or γ, or a grid wasting many points on rows
that do not need every column) the blocks lie end to end in one row.

Either way an input that is the same number everywhere is passed as that number. The
inflation pressure ``p`` (models that take it) is constant within a block, like F_z and
γ: a pressure family is another row.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

INPUTS = ("Fz", "kappa", "alpha", "gamma", "Vx")
ROW_INPUTS = ("Fz", "gamma")  # constant within a block on the grid: one per row
# p (Pa) is a row input too, given to every block or to none (the model takes no pressure)
COLUMN_INPUTS = ("kappa", "alpha", "Vx")
MAX_GRID_WASTE = 1.3  # the grid may hold at most this many times the points asked for


@dataclass(frozen=True, slots=True)
class _Block:
    shape: tuple[int, ...]
    size: int
    values: dict[str, float | np.ndarray]  # numbers as Python floats
    like: str | None
    p: float | None = None  # the block's inflation pressure (None: the model takes none)


@dataclass(frozen=True, slots=True)
class Layout:
    """Where each block lies in the evaluated arrays."""

    inputs: dict[str, np.ndarray]
    places: dict[str, tuple[int | None, slice]]  # block -> (grid row or None, columns)
    columns: int  # the length of a row (grid) or of the flat arrays
    grid: bool

    def flat_index(self, name: str, index: int) -> int:
        """The index into the flattened result of point ``index`` of block ``name``."""
        row, cols = self.places[name]
        return (row or 0) * self.columns + cols.start + index


class Batch:
    """Named blocks of inputs (see the module docstring)."""

    def __init__(self) -> None:
        self._blocks: dict[str, _Block] = {}
        self._n = 0
        self._pressure: float | None = None  # the last block's p

    def add(self, name: str, *, like: str | None = None, p: float | None = None,
            **inputs) -> None:
        """Add a block; the inputs (Fz, kappa, alpha, gamma, Vx) broadcast together.

        ``like``: the block whose κ, α and V_x this one shares (a family curve of it at
        another F_z, γ or pressure); ``p``: the block's inflation pressure (one number),
        given to every block of the batch or to none."""
        if name in self._blocks:
            raise ValueError(f"block {name!r} added twice")
        if like is not None and like not in self._blocks:
            raise ValueError(f"block {name!r} is like {like!r}, which is not in the batch")
        values = {k: float(v) if np.ndim(v) == 0 else v
                  for k, v in ((k, inputs[k]) for k in INPUTS)}
        together = np.broadcast(*values.values())  # the broadcast shape, nothing copied
        if self._blocks and (p is None) != (self._pressure is None):
            raise ValueError(f"block {name!r}: give p to every block or to none")
        self._pressure = None if p is None else float(p)
        self._blocks[name] = _Block(together.shape, together.size, values, like,
                                    self._pressure)
        self._n += together.size

    def __len__(self) -> int:
        """The number of points asked for (the grid may evaluate a few more)."""
        return self._n

    def layout(self) -> Layout:
        """The evaluated inputs and where each block lies in them."""
        return self._grid() or self._flat()

    def evaluate(self, tyre, use_mode: int | None, limits: bool, quantities: Sequence[str],
                 point: tuple[str, int] | None = None,
                 point_names: Sequence[str] = (),
                 inputs: Mapping[str, object] | None = None):
        """One ``tyre.evaluate`` over every block (``inputs``: more keyword inputs of
        the model, e.g. phit=, turn_slip=; the blocks' p is passed as p=).

        Returns ``({block: {quantity: 1-D array}}, {name: float at point}, {flag: bool at
        point})`` for ``quantities`` and, when ``point`` = (block, index) is given, the
        ``point_names`` and the clipping flags there.
        """
        lay = self.layout()
        x = lay.inputs
        # An absurd edit (PKY1 = 1e308) gives inf and NaN, drawn as gaps and said in the
        # readout; numpy's warnings about it would only fill the server's log.
        with np.errstate(all="ignore"):
            extra = dict(inputs or {})
            if "p" in x:
                extra["p"] = x["p"]
            result = tyre.evaluate(x["Fz"], x["kappa"], x["alpha"], x["gamma"], x["Vx"],
                                   use_mode=use_mode, limits=limits, **extra)
        values = {q: result[q] for q in quantities if q in result}
        out = {name: {q: (v[cols] if row is None else v[row, cols])
                      for q, v in values.items()}
               for name, (row, cols) in lay.places.items()}
        if point is None:
            return out, {}, {}
        i = lay.flat_index(*point)
        at = result.values_at(i, point_names)
        flags = result.clipped.at(i)  # with the model's wording of its low-load rule
        return out, at, flags

    # -- layouts -----------------------------------------------------------------------
    def _grid(self) -> Layout | None:
        blocks = self._blocks
        if not blocks or not all(type(b.values[k]) is float
                                 for b in blocks.values() for k in ROW_INPUTS):
            return None
        places: dict[str, tuple[int | None, slice]] = {}
        bases: list[_Block] = []
        width = 0
        rows_p: dict[tuple[float, float, float | None], int] = {}
        for name, b in blocks.items():
            # (every value a float: checked above)
            key = (float(b.values["Fz"]), float(b.values["gamma"]), b.p)
            row = rows_p.setdefault(key, len(rows_p))
            if b.like is None:
                places[name] = (row, slice(width, width + b.size))
                bases.append(b)
                width += b.size
                continue
            base = blocks[b.like]
            if base.like is not None or base.size != b.size or not all(
                    _same(b.values[k], base.values[k]) for k in COLUMN_INPUTS):
                return None  # not a family curve of its base after all
            places[name] = (row, places[b.like][1])
        if len(rows_p) * width > MAX_GRID_WASTE * self._n:
            return None
        inputs = {k: _concatenate([(b.shape, b.size, b.values[k]) for b in bases], width)
                  for k in COLUMN_INPUTS}
        keys = list(rows_p)
        pressure = keys[0][2] is not None
        if len(keys) == 1:
            inputs["Fz"], inputs["gamma"] = np.asarray(keys[0][0]), np.asarray(keys[0][1])
            if pressure:
                inputs["p"] = np.asarray(keys[0][2])
            places = {name: (None, cols) for name, (_, cols) in places.items()}
        else:
            inputs["Fz"] = np.array([[fz] for fz, _, _ in keys])
            inputs["gamma"] = np.array([[g] for _, g, _ in keys])
            if pressure:
                inputs["p"] = np.array([[p] for _, _, p in keys])
        if all(v.ndim == 0 for v in inputs.values()):  # the result must have the columns
            inputs["alpha"] = np.full(width, inputs["alpha"])
        return Layout(inputs, places, width, grid=len(keys) > 1)

    def _flat(self) -> Layout:
        parts = list(self._blocks.items())
        places: dict[str, tuple[int | None, slice]] = {}
        start = 0
        for name, b in parts:
            places[name] = (None, slice(start, start + b.size))
            start += b.size
        inputs = {k: _concatenate([(b.shape, b.size, b.values[k]) for _, b in parts], start)
                  for k in INPUTS}
        if parts and parts[0][1].p is not None:
            inputs["p"] = _concatenate([(b.shape, b.size, b.p) for _, b in parts], start)
        if all(v.ndim == 0 for v in inputs.values()):
            inputs["Fz"] = np.full(start, inputs["Fz"])
        return Layout(inputs, places, start, grid=False)


def _same(a, b) -> bool:
    """The same input: the same number, or the very same array (as the sweeps are)."""
    if type(a) is float or type(b) is float:
        return type(a) is type(b) and a == b
    return a is b


def _concatenate(parts: list[tuple[tuple[int, ...], int, float | np.ndarray | None]],
                 n: int) -> np.ndarray:
    """The parts end to end (each broadcast to its block's shape), or one number when
    every part is that same number (0-d: the model then does its work once)."""
    first = parts[0][2] if parts else None
    if type(first) is float and all(type(v) is float and v == first for _, _, v in parts):
        return np.asarray(first)
    column = np.empty(n)
    start = 0
    for shape, size, v in parts:
        if type(v) is float:
            column[start:start + size] = v
        else:
            column[start:start + size].reshape(shape)[...] = v
        start += size
    return column
