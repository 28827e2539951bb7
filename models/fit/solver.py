"""Least-squares fit of a tyre's parameters to measured data (scipy.optimize.least_squares).

:func:`fit` builds the problem (``models.fit.problem``), runs the trust-region reflective
solver with box bounds and a robust loss, and returns a :class:`FitResult`: the fitted
tyre (``Tyre.with_params``, so its ``.tir`` is the loaded file with only the fitted
values changed), the edits in SI, and a :class:`FitReport` (RMS per channel before and
after, each value ± its standard error from the Jacobian, parameters the data cannot
identify or that are strongly correlated, evaluations, time).

``progress(FitProgress)`` is called at most ``progress_interval`` apart with the best
values so far; ``cancel()`` (a callable or a ``threading.Event``) stops the fit at the next
evaluation, and the result then carries the best values reached, status ``"cancelled"``.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import least_squares

from models.fit.problem import PENALTY_WEIGHT, Problem, build_problem
from models.measured.data import MeasuredData
from models.measured.sweeps import Tolerances
from models.tyre import Tyre

CORRELATION_WARNING = 0.95


class FitCancelledError(Exception):
    """Raised inside the residual function when the caller cancels."""


@dataclass(frozen=True)
class FitProgress:
    evaluations: int
    cost: float
    values: dict[str, float]
    elapsed: float


@dataclass(frozen=True)
class FittedParameter:
    key: str
    initial: float
    value: float
    standard_error: float     # nan when the data cannot identify it
    lower: float
    upper: float

    @property
    def at_bound(self) -> bool:
        return bool(np.isclose(self.value, self.lower) or np.isclose(self.value, self.upper))


@dataclass
class FitReport:
    mode: str | None
    tyre: str
    data: str
    parameters: list[FittedParameter]
    rms_before: dict[str, float]
    rms_after: dict[str, float]
    peak: dict[str, float]
    points: dict[str, int]
    excluded: dict[str, int]
    evaluations: int
    jacobians: int
    seconds: float
    status: str
    message: str
    notes: list[str] = field(default_factory=list)
    unidentifiable: list[str] = field(default_factory=list)
    correlated: list[tuple[str, str, float]] = field(default_factory=list)
    loss: str = "soft_l1"

    def nrms(self, which: str = "after") -> dict[str, float]:
        rms = self.rms_after if which == "after" else self.rms_before
        return {c: rms[c] / self.peak[c] if self.peak[c] else math.nan for c in rms}

    def warnings(self) -> list[str]:
        out = list(self.notes)
        for key in self.unidentifiable:
            out.append(f"{key}: not identifiable from these data (standard error unbounded "
                       "or the Jacobian column is degenerate)")
        for a, b, r in self.correlated:
            out.append(f"{a} and {b} are strongly correlated (r = {r:+.3f}): the data "
                       "cannot tell them apart well")
        for p in self.parameters:
            if p.at_bound:
                out.append(f"{p.key} ended at its bound ({p.value:g})")
        return out

    def as_dict(self) -> dict:
        def num(x: float) -> float | None:
            return None if not math.isfinite(x) else float(x)

        return {
            "mode": self.mode, "tyre": self.tyre, "data": self.data, "status": self.status,
            "message": self.message, "loss": self.loss,
            "parameters": [{"key": p.key, "initial": p.initial, "value": p.value,
                            "standard_error": num(p.standard_error),
                            "lower": num(p.lower), "upper": num(p.upper)}
                           for p in self.parameters],
            "channels": {c: {"points": self.points[c], "rms_before": self.rms_before[c],
                             "rms_after": self.rms_after[c], "peak": self.peak[c],
                             "nrms_before": self.nrms("before")[c],
                             "nrms_after": self.nrms("after")[c]} for c in self.rms_after},
            "excluded_rows": self.excluded, "evaluations": self.evaluations,
            "jacobians": self.jacobians, "seconds": self.seconds,
            "warnings": self.warnings(),
            "unidentifiable": self.unidentifiable,
            "correlated": [{"a": a, "b": b, "r": r} for a, b, r in self.correlated],
        }

    def text(self) -> str:
        lines = [f"fit {self.mode or 'joint'}: {self.status} ({self.message}); "
                 f"{self.evaluations} evaluations, {self.seconds:.2f} s"]
        for c in self.rms_after:
            lines.append(f"  {c}: {self.points[c]} points, RMS {self.rms_before[c]:.4g} → "
                         f"{self.rms_after[c]:.4g} (normalised {self.nrms('before')[c]:.2%} "
                         f"→ {self.nrms('after')[c]:.2%} of peak {self.peak[c]:.4g})")
        for p in self.parameters:
            se = "unidentifiable" if not math.isfinite(p.standard_error) else \
                f"± {p.standard_error:.3g}"
            lines.append(f"  {p.key:<8} {p.initial:>12.6g} → {p.value:>12.6g} {se}")
        lines += [f"  warning: {w}" for w in self.warnings()]
        return "\n".join(lines)


@dataclass
class FitResult:
    tyre: Tyre            # the fitted Tyre
    initial: Tyre         # the tyre before the fit
    edits: dict[str, float]
    report: FitReport

    def to_tir(self) -> bytes:
        return self.tyre.to_tir()


@dataclass
class _State:
    """What the residual function has seen: evaluations, the best point, last report."""

    x: np.ndarray
    n: int = 0
    best: float = math.inf
    last: float = 0.0


def _cancelled(cancel) -> bool:
    if cancel is None:
        return False
    if hasattr(cancel, "is_set"):
        return bool(cancel.is_set())
    return bool(cancel())


def fit(
    tyre: Tyre,
    data: MeasuredData,
    *,
    mode: str | None = None,
    params: Sequence[str] | None = None,
    lambdas: bool = False,
    tolerances: Tolerances | None = None,
    loss: str = "soft_l1",
    f_scale: float = 0.05,
    within_validity: bool = True,
    max_evaluations: int | None = None,
    progress: Callable[[FitProgress], object] | None = None,
    progress_interval: float = 0.2,
    cancel=None,
    tolerance: float = 1e-10,
) -> FitResult:
    """Fit ``tyre`` to ``data`` (see the module text). ``f_scale`` is the residual size
    (fraction of the channel's peak) beyond which the robust loss down-weights a point."""
    started = time.perf_counter()
    problem = build_problem(tyre, data, mode=mode, params=params, lambdas=lambdas,
                            tolerances=tolerances, within_validity=within_validity)
    state = _State(x=problem.x0.copy())

    def fun(x: np.ndarray) -> np.ndarray:
        if _cancelled(cancel):
            raise FitCancelledError
        r = problem.residuals(x)
        state.n += 1
        cost = float(r @ r)
        if cost < state.best:
            state.best, state.x = cost, x.copy()
        now = time.perf_counter()
        if progress is not None and now - state.last >= progress_interval:
            state.last = now
            progress(FitProgress(state.n, state.best / 2,
                                 dict(zip(problem.keys, map(float, state.x), strict=True)),
                                 now - started))
        return r

    def solve(start: np.ndarray):
        return least_squares(
            fun, start, bounds=(problem.lower, problem.upper), method="trf",
            loss=loss, f_scale=f_scale, x_scale="jac", max_nfev=max_evaluations,
            ftol=tolerance, xtol=tolerance, gtol=tolerance)

    before = problem.model_outputs(tyre)
    status, message, jac, njev = "converged", "", None, 0
    notes = list(problem.notes)
    try:
        result = solve(problem.x0)
        njev = int(result.njev or 0)
        broken = problem.constraint_violations(problem.tyre_at(result.x))
        if broken:
            # The unconstrained optimum leaves the meaningful side: again from there,
            # with the hinge penalties in the residuals, each time 100× heavier until
            # they hold (a hinge is an exact penalty once its weight exceeds the
            # constraint's multiplier).
            notes.append("the fit without constraints broke " + "; ".join(broken)
                         + ": fitted again with them held")
            problem.penalties = True
            m = sum(len(r) for r in problem.channel_rows.values())
            problem.penalty_weight = PENALTY_WEIGHT * math.sqrt(m)
            for _ in range(4):
                state.best = math.inf
                result = solve(np.clip(result.x, problem.lower, problem.upper))
                njev += int(result.njev or 0)
                if not problem.constraint_violations(problem.tyre_at(result.x)):
                    break
                problem.penalty_weight *= 100.0
        x, jac = result.x, result.jac
        message = result.message
        if result.status == 0:
            status = "stopped"  # the evaluation budget ran out
        elif result.status < 0:  # pragma: no cover - improper input, caught above
            status = "failed"
    except FitCancelledError:
        x, status, message = state.x, "cancelled", "cancelled by the user"
    fitted = problem.tyre_at(x, check=True)
    after = problem.model_outputs(fitted)
    se, unidentifiable, correlated = _uncertainty(problem, jac, x)
    notes += problem.constraint_violations(fitted)
    parameters = [FittedParameter(k, float(problem.x0[i]), float(x[i]), float(se[i]),
                                  float(problem.lower[i]), float(problem.upper[i]))
                  for i, k in enumerate(problem.keys)]
    report = FitReport(
        mode=mode, tyre=tyre.document.name, data=data.name, parameters=parameters,
        rms_before={c: _rms(before[c] - problem.measured[c]) for c in problem.channel_rows},
        rms_after={c: _rms(after[c] - problem.measured[c]) for c in problem.channel_rows},
        peak={c: float(np.max(np.abs(problem.measured[c]))) for c in problem.channel_rows},
        points={c: len(r) for c, r in problem.channel_rows.items()},
        excluded=dict(problem.excluded), evaluations=state.n, jacobians=njev,
        seconds=time.perf_counter() - started, status=status, message=message, notes=notes,
        unidentifiable=unidentifiable, correlated=correlated, loss=loss)
    if progress is not None:
        progress(FitProgress(state.n, state.best / 2,
                             dict(zip(problem.keys, map(float, x), strict=True)),
                             report.seconds))
    edits = {k: float(fitted.params[k]) for k in problem.keys}
    return FitResult(fitted, tyre, edits, report)


def _rms(values: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(values)))) if values.size else math.nan


def _uncertainty(problem: Problem, jac: np.ndarray | None, x: np.ndarray
                 ) -> tuple[np.ndarray, list[str], list[tuple[str, str, float]]]:
    """Standard errors s·sqrt(diag((JᵀJ)⁻¹)) with s² = Σr²/(m − n) over the data
    residuals (penalties excluded), unidentifiable parameters (a degenerate direction of
    the column-normalised Jacobian) and pairs with |correlation| > 0.95."""
    n = len(problem.keys)
    # cancelled: no Jacobian from the solver at the point reached
    problem_jac = _jacobian(problem, x) if jac is None else np.asarray(jac)
    m_data = sum(len(r) for r in problem.channel_rows.values())
    J = problem_jac[:m_data]
    residuals = problem.residuals(x)[:m_data]
    dof = max(m_data - n, 1)
    s2 = float(residuals @ residuals) / dof
    norms = np.linalg.norm(J, axis=0)
    unidentifiable: list[str] = []
    safe = np.where(norms > 0, norms, 1.0)
    Jn = J / safe
    _, sv, vt = np.linalg.svd(Jn, full_matrices=False)
    degenerate = sv < 1e-8 * max(sv[0], 1e-300)
    for row in vt[degenerate]:
        for i in np.flatnonzero(np.abs(row) > 0.3):
            if problem.keys[i] not in unidentifiable:
                unidentifiable.append(problem.keys[i])
    for i in np.flatnonzero(norms == 0):
        if problem.keys[i] not in unidentifiable:
            unidentifiable.append(problem.keys[i])
    se = np.full(n, math.nan)
    correlated: list[tuple[str, str, float]] = []
    try:
        cov_n = np.linalg.inv(Jn.T @ Jn)  # in normalised columns: better conditioned
    except np.linalg.LinAlgError:
        return se, unidentifiable, correlated
    cov = s2 * cov_n / np.outer(safe, safe)
    diag = np.diag(cov)
    se = np.where(diag > 0, np.sqrt(np.abs(diag)), math.nan)
    for key in unidentifiable:
        se[problem.keys.index(key)] = math.nan
    d = np.sqrt(np.abs(np.diag(cov_n)))
    corr = np.clip(cov_n / np.outer(d, d), -1.0, 1.0)
    weak = {problem.keys.index(k) for k in unidentifiable}
    for i in range(n):
        for j in range(i + 1, n):
            if i in weak or j in weak:
                continue
            if abs(corr[i, j]) > CORRELATION_WARNING:
                correlated.append((problem.keys[i], problem.keys[j], float(corr[i, j])))
    return se, unidentifiable, correlated


def _jacobian(problem: Problem, x: np.ndarray) -> np.ndarray:
    """Forward-difference Jacobian at ``x`` (only when the solver gave none)."""
    r0 = problem.residuals(x)
    J = np.empty((r0.size, x.size))
    for i in range(x.size):
        step = 1e-7 * max(abs(x[i]), 1.0)
        trial = x.copy()
        trial[i] += step
        J[:, i] = (problem.residuals(trial) - r0) / step
    return J
