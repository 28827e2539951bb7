"""The Data tab's live residuals: the measured rows of one group, prepared once.

A redraw (a λ slider moving) must add little to the curves' own cost, so everything
that depends only on the data, the group and the chart is worked out once per group
and chart (:class:`GroupOverlay`): the rows evaluated (the group's rows, evenly thinned),
split by kind of slip (pure lateral rows carry F_y, M_z, M_x; pure longitudinal rows
F_x), the measured values and peaks, and the chart's points sorted by x. Per redraw
:meth:`GroupOverlay.score` is one ``Tyre.evaluate`` per kind of rows, asked only for
the outputs compared there (``outputs=``), with the USE_MODE a fit of those rows uses
(``models.fit.problem.compared_use_mode``: the pure-slip mode where the other slip is
exactly zero on every row, else combined slip), then numpy on arrays.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from models.fit.problem import compared_use_mode, evaluate
from models.measured.data import MeasuredData
from models.measured.sweeps import Group, pure_lateral, pure_longitudinal

# Which rows of a group each channel is compared on (its kind of slip sweep).
KIND = {"Fy": "lateral", "Mz": "lateral", "Mx": "lateral", "Fx": "longitudinal"}
PURE_MODE = {"lateral": 2, "longitudinal": 1}  # Table 18: α sweeps, κ sweeps
TABLE = ("Fx", "Fy", "Mz", "Mx")  # the channels of the readout, in its order


def thinned(rows: np.ndarray, most: int) -> np.ndarray:
    """At most ``most`` of ``rows``, evenly taken (first and last kept)."""
    if rows.size <= most:
        return rows
    return rows[np.unique(np.linspace(0, rows.size - 1, most).astype(np.int64))]


def measured_inputs(data: MeasuredData, rows: np.ndarray) -> dict[str, np.ndarray | None]:
    """The model's inputs at ``rows`` (contiguous copies: taken once, read every redraw)."""
    inputs: dict[str, np.ndarray | None] = {
        k: np.ascontiguousarray(data[k][rows]) for k in ("Fz", "kappa", "alpha", "gamma")}
    inputs["Vx"] = np.ascontiguousarray(data["Vx"][rows]) if "Vx" in data else None
    inputs["pressure"] = (np.ascontiguousarray(data["pressure"][rows])
                          if "pressure" in data else None)
    return inputs


@dataclass(frozen=True)
class _Batch:
    """Rows of one kind of slip, evaluated together for the channels compared there."""

    inputs: dict[str, np.ndarray | None]
    use_mode: int
    channels: tuple[str, ...]
    measured: dict[str, np.ndarray]
    peak: dict[str, float]


@dataclass(frozen=True)
class Scores:
    """One redraw's numbers: the chart's series and the RMS per channel."""

    x: np.ndarray
    measured: np.ndarray
    model: np.ndarray
    residual: np.ndarray
    rms: dict[str, tuple[int, float, float]]  # channel → (points, RMS, RMS / peak)


class GroupOverlay:
    """One group's measured rows against the model, for the chart of ``channel`` over
    ``x_key`` (``x_scale`` to the axis unit): prepared once, scored per redraw."""

    def __init__(self, data: MeasuredData, group: Group, channel: str, x_key: str,
                 x_scale: float, *, evaluated_rows: int, shown_points: int) -> None:
        self.channel = channel
        rows = thinned(group.rows, evaluated_rows)
        masks = {"lateral": pure_lateral(data.subset(rows)),
                 "longitudinal": pure_longitudinal(data.subset(rows))}
        self.batches: dict[str, _Batch] = {}
        for kind, mask in masks.items():
            kind_rows = rows[mask]
            channels = tuple(c for c in TABLE if KIND[c] == kind and c in data)
            if kind_rows.size == 0 or not channels:
                continue
            measured = {c: np.ascontiguousarray(data[c][kind_rows]) for c in channels}
            inputs = measured_inputs(data, kind_rows)
            self.batches[kind] = _Batch(
                inputs, compared_use_mode(PURE_MODE[kind], inputs), channels, measured,
                {c: float(np.max(np.abs(v))) or math.nan for c, v in measured.items()})
        batch = self.batches.get(KIND[channel])
        self.shows = batch is not None and channel in batch.channels
        if self.shows:
            assert batch is not None
            x_all = batch.inputs[x_key]
            assert x_all is not None  # κ and α are always inputs
            shown = thinned(np.arange(x_all.size), shown_points)
            self.index = shown[np.argsort(x_all[shown], kind="stable")]
            self.x = x_all[self.index] * x_scale
            self.measured = batch.measured[channel][self.index]

    def score(self, tyre) -> Scores:
        """The model at the prepared rows (one evaluation per kind of rows) against the
        measured values: the chart's series and the RMS per channel."""
        rms: dict[str, tuple[int, float, float]] = {}
        model_chart = np.zeros(0)
        for kind, batch in self.batches.items():
            result = evaluate(tyre, batch.inputs, batch.use_mode, outputs=batch.channels)
            for c in batch.channels:
                model = np.asarray(result[c], dtype=float)
                res = batch.measured[c] - model
                value = float(np.sqrt(np.mean(res * res)))
                rms[c] = (res.size, value, value / batch.peak[c])
                if self.shows and c == self.channel and KIND[c] == kind:
                    model_chart = model[self.index]
        if not self.shows:
            empty = np.zeros(0)
            return Scores(empty, empty, empty, empty, rms)
        return Scores(self.x, self.measured, model_chart, self.measured - model_chart,
                      {c: rms[c] for c in TABLE if c in rms})
