"""What a fit compares: the rows per channel, the parameters, their bounds, the residuals.

Residuals are ``(model − measured) / peak|measured|`` per channel (so forces and moments
of different size weigh alike), the model evaluated at the measured inputs through
``Tyre.with_params`` and ``Tyre.evaluate`` only (any model of the registry), with the
mode's USE_MODE so that only the outputs compared are computed. The inflation pressure is
passed only when the tyre's ``evaluate`` takes it.

Constraints that keep the model meaningful and are not boxes (E ≤ 1, C > 0, D of the sign
it has in the loaded file, over the fitted range of load, camber and slip signs) are hinge
penalties on the model's own intermediates at the corners of that range: zero while they
hold, so they do not bias a fit that respects them. They cost a full evaluation with
intermediates per residual, so the solver first runs without them and, only when its
result breaks one, runs again from there with them (``models.fit.solver``).
"""

from __future__ import annotations

import math
from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from models.errors import TyreFileError
from models.fit.modes import (
    MODES,
    POSITIVE_COEFFICIENTS,
    POSITIVE_LAMBDAS,
    SIGN_KEPT_COEFFICIENTS,
    FitMode,
)
from models.measured.data import MeasuredData, mostly_negative_load
from models.measured.sweeps import (
    Tolerances,
    combined,
    levels,
    pure_lateral,
    pure_longitudinal,
    split_sweeps,
)
from models.schema import find
from models.tyre import Tyre

PENALTY_WEIGHT = 10.0
LOWER_POSITIVE = 1e-6


def takes_pressure(tyre) -> bool:
    """True when the tyre's model takes the inflation pressure as an input (MF 6.x:
    ``Tyre.evaluate(p=...)``, Pa, as the data's ``pressure`` channel)."""
    spec = getattr(tyre, "spec", None)
    return bool(getattr(spec, "takes_pressure", False))


def required(inputs: dict[str, np.ndarray | None], key: str) -> np.ndarray:
    """``inputs[key]``, a column every fit has (Fz, κ, α, γ; only V and p may be absent)."""
    value = inputs[key]
    if value is None:  # pragma: no cover - build_problem always fills these
        raise KeyError(f"the fit's inputs have no {key}")
    return value


def evaluate(tyre, inputs: dict[str, np.ndarray | None], use_mode: int, *, limits=True,
             outputs: Collection[str] | None = None):
    """``tyre.evaluate`` at measured inputs (pressure only for a model that takes it);
    ``outputs``: only those (``Tyre.evaluate(outputs=...)``), None: everything."""
    extra: dict[str, Any] = {}
    if inputs.get("pressure") is not None and takes_pressure(tyre):
        extra["p"] = inputs["pressure"]
    if outputs is not None:
        extra["outputs"] = outputs
    return tyre.evaluate(inputs["Fz"], inputs["kappa"], inputs["alpha"], inputs["gamma"],
                         inputs.get("Vx"), use_mode=use_mode, limits=limits, **extra)


def compared_use_mode(use_mode: int, inputs: Mapping[str, np.ndarray | None]) -> int:
    """The USE_MODE rows of one kind are evaluated with (the fit and the Data tab alike).

    A pure mode evaluates just its outputs (Table 18: 1 for κ sweeps, 2 for α sweeps)
    when the other slip is exactly zero on every row; rows with a little of it
    (|κ| ≤ kappa_zero in an α sweep) are evaluated with combined slip (4), i.e. the
    model at the measured inputs."""
    other = {1: "alpha", 2: "kappa"}.get(use_mode)
    if other is not None:
        values = inputs[other]
        if values is not None and np.any(values != 0.0):
            return 4
    return use_mode


@dataclass
class Problem:
    """Everything a solver needs, built once by :func:`build_problem`."""

    tyre: Tyre
    mode: FitMode | None
    keys: list[str]
    x0: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    use_mode: int
    inputs: dict[str, np.ndarray | None]        # at the union of the compared rows
    channel_rows: dict[str, np.ndarray]         # channel → indices into the inputs
    measured: dict[str, np.ndarray]
    scale: dict[str, float]
    corners: dict[str, np.ndarray | None] | None
    notes: list[str]
    excluded: dict[str, int]                    # rows left out, by reason
    rows_used: np.ndarray                       # indices into the data
    signs: dict[str, float] | None = None       # sign each "signed" intermediate keeps
    penalties: bool = False                     # hinge constraints in the residuals
    penalty_weight: float = PENALTY_WEIGHT

    def tyre_at(self, x: np.ndarray, *, check: bool = False):
        """The tyre at the fit's point ``x``. A trial point is not checked (its refusal
        or non-finite outputs become large residuals, never a result); the fitted tyre
        is (``check=True``: an impossible set is refused as an edit would be)."""
        return self.tyre.with_params(check=check,
                                     **dict(zip(self.keys, map(float, x), strict=True)))

    def model_outputs(self, tyre) -> dict[str, np.ndarray]:
        result = evaluate(tyre, self.inputs, self.use_mode, outputs=tuple(self.channel_rows))
        return {c: np.asarray(result[c])[rows] for c, rows in self.channel_rows.items()}

    def residuals(self, x: np.ndarray) -> np.ndarray:
        try:
            tyre = self.tyre_at(x)
        except TyreFileError:
            # A trial point the model refuses (e.g. a derived constant out of range): a
            # large residual steers the solver back; never part of a result.
            return np.full(self.size, 1e3)
        model = self.model_outputs(tyre)
        parts = [(model[c] - self.measured[c]) / self.scale[c] for c in self.channel_rows]
        if self.penalties and self.corners is not None and self.mode is not None:
            parts.append(self._penalties(tyre))
        out = np.concatenate(parts)
        bad = ~np.isfinite(out)
        if bad.any():
            out[bad] = 1e3  # a non-finite model value: far from any data, never returned
        return out

    def _penalties(self, tyre) -> np.ndarray:
        assert self.corners is not None and self.mode is not None  # checked by the caller
        result = evaluate(tyre, self.corners, self.use_mode)
        out = []
        fz = np.abs(required(self.corners, "Fz"))
        for name in self.mode.positive:
            if name in result:
                out.append(self.penalty_weight * np.maximum(
                    0.0, -np.asarray(result[name], dtype=float)))
        for name, sign in (self.signs or {}).items():
            out.append(self.penalty_weight * np.maximum(
                0.0, -sign * np.asarray(result[name], dtype=float) / fz))
        for name in self.mode.at_most_one:
            if name in result:
                out.append(self.penalty_weight * np.maximum(
                    0.0, np.asarray(result[name], dtype=float) - 1.0))
        return np.concatenate(out) if out else np.zeros(0)

    @property
    def size(self) -> int:
        n = sum(len(r) for r in self.channel_rows.values())
        if self.penalties and self.corners is not None and self.mode is not None:
            per_corner = (len(self.mode.positive) + len(self.signs or {})
                          + len(self.mode.at_most_one))
            n += len(required(self.corners, "Fz")) * per_corner
        return n

    def constraint_violations(self, tyre) -> list[str]:
        """The constraints the fitted tyre breaks at the corners of the range (said)."""
        if self.corners is None or self.mode is None:
            return []
        result = evaluate(tyre, self.corners, self.use_mode)
        notes = []
        for name in self.mode.positive:
            if name in result and np.any(np.asarray(result[name]) <= 0.0):
                notes.append(f"{name} ≤ 0 somewhere in the fitted range")
        for name, sign in (self.signs or {}).items():
            if np.any(sign * np.asarray(result[name]) <= 0.0):
                notes.append(f"{name} changes sign somewhere in the fitted range")
        for name in self.mode.at_most_one:
            if name in result and np.any(np.asarray(result[name]) > 1.0 + 1e-9):
                notes.append(f"{name} > 1 somewhere in the fitted range "
                             f"(max {float(np.max(result[name])):.4f})")
        return notes


def _row_mask(kind: str, data: MeasuredData, tol: Tolerances) -> np.ndarray:
    if kind == "lateral":
        return pure_lateral(data, tol)
    if kind == "longitudinal":
        return pure_longitudinal(data, tol)
    if kind == "combined":
        return combined(data, tol)
    return np.ones(len(data), dtype=bool)


def _validity(tyre, data: MeasuredData) -> tuple[np.ndarray, dict[str, int]]:
    """Rows inside the tyre's validity ranges (and with a load), and counts left out."""
    p = tyre.params
    keep = np.ones(len(data), dtype=bool)
    counts: dict[str, int] = {}
    checks = [("Fz", "FZMIN", "FZMAX"), ("kappa", "KPUMIN", "KPUMAX"),
              ("alpha", "ALPMIN", "ALPMAX"), ("gamma", "CAMMIN", "CAMMAX")]
    for channel, lo_key, hi_key in checks:
        lo, hi = p.get(lo_key), p.get(hi_key)
        values = data[channel]
        outside = np.zeros(len(data), dtype=bool)
        if lo is not None and math.isfinite(lo):
            outside |= values < lo
        if hi is not None and math.isfinite(hi):
            outside |= values > hi
        if channel == "Fz":
            outside |= values <= 0.0
        if outside.any():
            counts[f"{channel} outside [{lo_key}, {hi_key}]"] = int(np.count_nonzero(
                outside & keep))
        keep &= ~outside
    return keep, counts


def _known(tyre, key: str) -> bool:
    return key in tyre.params or find(key) is not None


def build_problem(
    tyre,
    data: MeasuredData,
    *,
    mode: str | None = None,
    params: Sequence[str] | None = None,
    lambdas: bool = False,
    tolerances: Tolerances | None = None,
    within_validity: bool = True,
) -> Problem:
    """The fit problem for ``mode`` (or, with ``params`` and no mode, every channel the
    parameters influence), refusing data or choices that cannot work, with the reason."""
    name = data.name
    tolerances = tolerances or Tolerances()
    if mostly_negative_load(data):
        raise TyreFileError(
            f"Fz is negative in most rows as read with convention {data.convention!r}: "
            "probably SAE axes; read the data with convention 'sae' (CLI: --convention sae)",
            file=name)
    notes: list[str] = []
    fit_mode = None
    if mode is not None:
        if mode not in MODES:
            raise TyreFileError(f"unknown fit mode {mode!r}; one of {', '.join(MODES)}")
        fit_mode = MODES[mode]
    elif lambdas:
        raise TyreFileError("a λ-only fit needs a mode (e.g. --mode pure-fy --lambdas)")
    elif not params:
        raise TyreFileError("give a fit mode or the parameters to fit")
    user_keys = [k.strip().upper() for k in params or () if k.strip()]
    for key in user_keys:
        if not _known(tyre, key):
            raise TyreFileError(f"unknown parameter {key!r}", file=tyre.document.name, key=key)
    if len(set(user_keys)) != len(user_keys):
        raise TyreFileError("a parameter is listed twice: " + ", ".join(user_keys))
    if fit_mode is not None:
        defaults = fit_mode.lambdas if lambdas else fit_mode.coefficients
        keys = user_keys or [k for k in defaults if k in tyre.params]
        channels = {c: k for c, k in fit_mode.rows.items() if c in data}
        missing = [c for c in fit_mode.rows if c not in data]
        if not channels:
            raise TyreFileError(f"mode {mode}: the data has no {', '.join(missing)} channel",
                                file=name)
        if missing:
            notes.append(f"no {', '.join(missing)} channel: fitted to "
                         f"{', '.join(channels)} only")
        use_mode = fit_mode.use_mode
    else:
        keys = user_keys
        channels = {c: "all" for c in data.outputs}
        use_mode = 4
        if not channels:
            raise TyreFileError("the data has no force or moment channel", file=name)

    # Rows: the mode's kind of slip, in a steady-state group, within the validity ranges.
    sweeps = split_sweeps(data, tolerances)
    in_group = sweeps.labels >= 0
    excluded: dict[str, int] = {}
    if sweeps.transitional:
        excluded["between steady-state levels"] = sweeps.transitional
    valid = np.ones(len(data), dtype=bool)
    if within_validity:
        valid, counts = _validity(tyre, data)
        excluded.update(counts)
    else:
        valid = data["Fz"] > 0.0
    base = in_group & valid
    masks = {c: base & _row_mask(kind, data, tolerances) for c, kind in channels.items()}
    masks = {c: m for c, m in masks.items() if np.count_nonzero(m) > 0}
    if not masks:
        raise TyreFileError(f"no rows for {mode or 'the fit'}: the data has no "
                            f"{' / '.join(sorted(set(channels.values())))} slip rows "
                            "inside the validity ranges (tyre-explorer data lists what "
                            "the data supports)", file=name)
    union = np.zeros(len(data), dtype=bool)
    for m in masks.values():
        union |= m
    rows_used = np.flatnonzero(union)
    position = np.full(len(data), -1, dtype=np.int64)
    position[rows_used] = np.arange(rows_used.size)
    inputs: dict[str, np.ndarray | None] = {
        k: data[k][rows_used] for k in ("Fz", "kappa", "alpha", "gamma")}
    inputs["Vx"] = data["Vx"][rows_used] if "Vx" in data else None
    inputs["pressure"] = data["pressure"][rows_used] if "pressure" in data else None
    channel_rows = {c: position[np.flatnonzero(m)] for c, m in masks.items()}
    use_mode = compared_use_mode(use_mode, inputs)
    measured = {c: data[c][np.flatnonzero(m)] for c, m in masks.items()}
    scale = {c: max(float(np.max(np.abs(v))), 1e-9) for c, v in measured.items()}

    # Terms the data cannot identify: one load level or one camber level.
    gamma_levels = int(np.max(levels(required(inputs, "gamma"), tolerances.gamma, 1))) + 1
    load_levels = int(np.max(levels(required(inputs, "Fz"), tolerances.Fz, 1))) + 1
    if fit_mode is not None and not user_keys:
        if gamma_levels < 2:
            dropped = [k for k in keys if k in fit_mode.camber]
            if dropped:
                notes.append("one camber in the data: camber coefficients left as they are "
                             f"({', '.join(dropped)})")
            keys = [k for k in keys if k not in fit_mode.camber]
        if load_levels < 2:
            dropped = [k for k in keys if k in fit_mode.load]
            if dropped:
                notes.append("one load in the data: load coefficients left as they are "
                             f"({', '.join(dropped)})")
            keys = [k for k in keys if k not in fit_mode.load]
    elif fit_mode is not None and user_keys:
        weak = [k for k in keys if (gamma_levels < 2 and k in fit_mode.camber)
                or (load_levels < 2 and k in fit_mode.load)]
        if weak:
            notes.append(f"the data has one load or one camber: {', '.join(weak)} may not "
                         "be identifiable")

    problem = Problem(tyre, fit_mode, list(keys), np.zeros(0), np.zeros(0), np.zeros(0),
                      use_mode, inputs, channel_rows, measured, scale, None, notes, excluded,
                      rows_used)
    # Parameters that change none of the compared channels: not fitted, said.
    problem.keys = _influential(problem, keys, notes, user_keys)
    if fit_mode is None:
        problem.channel_rows, problem.measured, problem.scale = _influenced_channels(
            problem, notes)
    if not problem.keys:
        raise TyreFileError("no parameter left to fit (see the notes above): "
                            + "; ".join(notes))
    x0 = np.array([float(tyre.params.get(k, _default(k))) for k in problem.keys])
    lower = np.full(x0.size, -np.inf)
    upper = np.full(x0.size, np.inf)
    for i, key in enumerate(problem.keys):
        if key in SIGN_KEPT_COEFFICIENTS and x0[i] != 0.0:
            if x0[i] > 0.0:
                lower[i] = LOWER_POSITIVE
            else:
                upper[i] = -LOWER_POSITIVE
            continue
        if key in POSITIVE_LAMBDAS or key in POSITIVE_COEFFICIENTS:
            lower[i] = LOWER_POSITIVE
            if x0[i] <= LOWER_POSITIVE:
                notes.append(f"{key} = {x0[i]:g} starts below its bound ({LOWER_POSITIVE:g}, "
                             "the factor must stay positive): started at 1.0 instead"
                             if key.startswith("L") else
                             f"{key} = {x0[i]:g} must be positive (C > 0, μ > 0): "
                             "started at 1.0 instead")
                x0[i] = 1.0
    problem.x0, problem.lower, problem.upper = x0, lower, upper
    if fit_mode is not None and (fit_mode.positive or fit_mode.signed
                                 or fit_mode.at_most_one):
        problem.corners = _corners(inputs)
        # The sign D has in the tyre as loaded, at the centre of the data (mean load,
        # no camber): the side of zero the fit keeps it on.
        centre = {k: (None if v is None else v[:1] * 0.0 + float(np.mean(required(inputs, k))))
                  for k, v in problem.corners.items() if k not in ("gamma", "kappa")}
        centre["gamma"] = np.zeros(1)
        centre["kappa"] = np.zeros(1)
        centre["alpha"] = np.full(1, float(np.max(np.abs(required(inputs, "alpha")))) or 0.1)
        start = evaluate(tyre, centre, use_mode)
        problem.signs = {}
        for name in fit_mode.signed:
            if name in start:
                problem.signs[name] = 1.0 if float(np.asarray(start[name])[0]) >= 0 else -1.0
    return problem


def _default(key: str) -> float:
    spec = find(key)
    if spec is not None and isinstance(spec.default, int | float):
        return float(spec.default)
    return 1.0 if key.startswith("L") else 0.0


def _step(value: float) -> float:
    return 1e-3 * max(abs(value), 1e-2)


def _influential(problem: Problem, keys: list[str], notes: list[str],
                 user_keys: list[str]) -> list[str]:
    """The keys whose small change moves at least one compared channel, and in a way the
    keys before them do not (a key whose effect on these data is a combination of theirs,
    e.g. QSY3 beside QSY1 at one speed, cannot be identified: left as it is, said)."""
    base = problem.model_outputs(problem.tyre)
    kept: list[str] = []
    basis = np.zeros((sum(v.size for v in base.values()), 0))
    for key in keys:
        value = float(problem.tyre.params.get(key, _default(key)))
        try:
            moved = problem.model_outputs(problem.tyre.with_params(
                check=False, **{key: value + _step(value)}))
        except TyreFileError:
            kept.append(key)
            continue
        if not any(np.any(np.abs(moved[c] - base[c]) > 1e-12 * problem.scale[c]) for c in base):
            if key in user_keys:
                notes.append(f"{key} does not change {', '.join(base)} on these data: "
                             "not fitted")
            else:
                notes.append(f"{key} has no effect on {', '.join(base)} here: not fitted")
            continue
        column = np.concatenate([(moved[c] - base[c]) / problem.scale[c] for c in base])
        column /= np.linalg.norm(column)
        if basis.shape[1]:
            left = column - basis @ (basis.T @ column)  # what the kept keys cannot do
            if np.linalg.norm(left) < 1e-6:
                alike = [kept[i] for i in np.flatnonzero(np.abs(basis.T @ column) > 0.05)]
                notes.append(f"{key} acts on these data as a combination of "
                             f"{', '.join(alike) or 'the others'}: not identifiable, "
                             "not fitted")
                continue
            column = left / np.linalg.norm(left)
        basis = np.column_stack([basis, column])
        kept.append(key)
    return kept


def _influenced_channels(problem: Problem, notes: list[str]):
    """For a joint fit: the channels at least one parameter moves."""
    base = problem.model_outputs(problem.tyre)
    moved_any = {c: False for c in base}
    for key in problem.keys:
        value = float(problem.tyre.params.get(key, _default(key)))
        moved = problem.model_outputs(problem.tyre.with_params(
                check=False, **{key: value + _step(value)}))
        for c in base:
            moved_any[c] |= bool(np.any(np.abs(moved[c] - base[c]) > 1e-12 * problem.scale[c]))
    chosen = [c for c, m in moved_any.items() if m]
    if not chosen:
        raise TyreFileError("the parameters change none of the measured channels")
    notes.append(f"fitted jointly to {', '.join(chosen)} (the channels the parameters "
                 "influence)")
    return ({c: problem.channel_rows[c] for c in chosen},
            {c: problem.measured[c] for c in chosen}, {c: problem.scale[c] for c in chosen})


def _corners(inputs: dict[str, np.ndarray | None]) -> dict[str, np.ndarray | None]:
    """Load and camber extremes × both slip signs: where E ≤ 1, C > 0, D > 0 are held."""
    Fz, gamma = required(inputs, "Fz"), required(inputs, "gamma")
    fz = (float(np.min(Fz)), float(np.max(Fz)))
    ga = (float(np.min(gamma)), float(np.max(gamma)))
    amax = max(float(np.max(np.abs(required(inputs, "alpha")))), 1e-3)
    kmax = max(float(np.max(np.abs(required(inputs, "kappa")))), 1e-3)
    grid = np.array(np.meshgrid(fz, ga, (-amax, amax), (-kmax, kmax), indexing="ij"))
    grid = grid.reshape(4, -1)
    out: dict[str, np.ndarray | None] = {"Fz": grid[0], "gamma": grid[1], "alpha": grid[2],
                                         "kappa": grid[3]}
    for key in ("Vx", "pressure"):
        column = inputs.get(key)
        out[key] = None if column is None else np.full(grid.shape[1], float(np.mean(column)))
    return out
