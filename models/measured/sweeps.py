"""Steady-state groups of a measurement and the fits the data supports.

A flat-track or drum test holds the load, camber, pressure and speed at a level while it
sweeps the slip; :func:`split_sweeps` finds those levels (one-dimensional clustering of
each quantity: sorted values split where the gap exceeds the tolerance; a cluster with
fewer than ``min_points`` rows is a transition, not a level) and makes one group per
combination. Within the data it tells the kinds of slip apart:

- pure lateral: |κ| ≤ ``kappa_zero`` (α sweeps at κ ≈ 0) — pure Fy, Mz, Mx;
- pure longitudinal: |α| ≤ ``alpha_zero`` (κ sweeps at α ≈ 0) — pure Fx, My;
- combined: both slips present — combined Fx, Fy, Mz.

:func:`supported_fits` says for each fit mode whether the data can feed it and why.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from models.measured.data import MeasuredData


@dataclass(frozen=True)
class Tolerances:
    """How far a quantity may wander within one steady-state level (SI units)."""

    Fz: float = 150.0                     # N
    gamma: float = math.radians(0.2)      # rad
    pressure: float = 5e3                 # Pa
    Vx: float = 2.0 / 3.6                 # m/s (2 km/h)
    min_points: int = 20                  # a level has at least this many rows
    kappa_zero: float = 0.005             # |κ| at or below: no longitudinal slip
    alpha_zero: float = math.radians(0.25)  # |α| at or below: no slip angle
    alpha_sweep: float = math.radians(3.0)  # an α sweep spans at least this
    kappa_sweep: float = 0.04             # a κ sweep spans at least this


def pure_lateral(data: MeasuredData, tol: Tolerances = Tolerances()) -> np.ndarray:
    return np.abs(data["kappa"]) <= tol.kappa_zero


def pure_longitudinal(data: MeasuredData, tol: Tolerances = Tolerances()) -> np.ndarray:
    return np.abs(data["alpha"]) <= tol.alpha_zero


def combined(data: MeasuredData, tol: Tolerances = Tolerances()) -> np.ndarray:
    return ~pure_lateral(data, tol) & ~pure_longitudinal(data, tol)


def levels(values: np.ndarray, tol: float, min_points: int) -> np.ndarray:
    """Level index per value (−1: in a transition), levels numbered in rising order."""
    n = values.size
    if n == 0:
        return np.empty(0, dtype=np.int64)
    order = np.argsort(values, kind="stable")
    ordered = values[order]
    breaks = np.flatnonzero(np.diff(ordered) > tol) + 1
    cluster = np.zeros(n, dtype=np.int64)
    cluster[breaks] = 1
    cluster = np.cumsum(cluster)
    sizes = np.bincount(cluster)
    kept = sizes >= min(min_points, n)
    renumber = np.where(kept, np.cumsum(kept) - 1, -1)
    out = np.empty(n, dtype=np.int64)
    out[order] = renumber[cluster]
    return out


@dataclass(frozen=True)
class Group:
    """One steady-state level: mean load, camber, pressure, speed and its rows."""

    index: int
    Fz: float
    gamma: float
    pressure: float | None
    Vx: float | None
    rows: np.ndarray
    lateral: int        # rows of pure lateral slip
    longitudinal: int   # rows of pure longitudinal slip
    combined: int       # rows with both slips
    alpha_span: float   # of the pure-lateral rows, rad
    kappa_span: float   # of the pure-longitudinal rows

    def describe(self) -> str:
        parts = [f"Fz {self.Fz:.0f} N", f"γ {math.degrees(self.gamma):+.1f}°"]
        if self.pressure is not None:
            parts.append(f"p {self.pressure / 1e3:.0f} kPa")
        if self.Vx is not None:
            parts.append(f"V {self.Vx * 3.6:.0f} km/h")
        kinds = []
        if self.lateral and self.alpha_span >= math.radians(1.0):
            kinds.append(f"α sweep ±{math.degrees(self.alpha_span) / 2:.1f}° ({self.lateral})")
        if self.longitudinal and self.kappa_span >= 0.02:
            kinds.append(f"κ sweep ±{self.kappa_span / 2:.2f} ({self.longitudinal})")
        if self.combined:
            kinds.append(f"combined ({self.combined})")
        return ", ".join(parts) + ": " + ("; ".join(kinds) or "no slip sweep")


@dataclass(frozen=True)
class Sweeps:
    groups: list[Group]
    labels: np.ndarray              # group index per row, −1 outside every group
    tolerances: Tolerances
    transitional: int               # rows in no group
    keys: tuple[str, ...] = field(default=("Fz", "gamma"))

    def nearest(self, Fz: float, gamma: float, pressure: float | None = None,
                Vx: float | None = None) -> Group | None:
        """The group nearest an operating point (distances in units of the tolerances)."""
        if not self.groups:
            return None
        tol = self.tolerances

        def distance(g: Group) -> float:
            d = ((g.Fz - Fz) / tol.Fz) ** 2 + ((g.gamma - gamma) / tol.gamma) ** 2
            if pressure is not None and g.pressure is not None:
                d += ((g.pressure - pressure) / tol.pressure) ** 2
            if Vx is not None and g.Vx is not None:
                d += ((g.Vx - Vx) / tol.Vx) ** 2
            return d

        return min(self.groups, key=distance)


def split_sweeps(data: MeasuredData, tol: Tolerances = Tolerances()) -> Sweeps:
    """The steady-state groups of ``data`` by load, camber, pressure and speed."""
    keys = ["Fz", "gamma"] + [k for k in ("pressure", "Vx") if k in data]
    tols = {"Fz": tol.Fz, "gamma": tol.gamma, "pressure": tol.pressure, "Vx": tol.Vx}
    label_sets = [levels(data[k], tols[k], tol.min_points) for k in keys]
    stacked = np.column_stack(label_sets)
    valid = np.all(stacked >= 0, axis=1)
    lateral = pure_lateral(data, tol)
    longitudinal = pure_longitudinal(data, tol)
    both = ~lateral & ~longitudinal
    labels = np.full(len(data), -1, dtype=np.int64)
    groups: list[Group] = []
    if np.any(valid):
        combos, inverse = np.unique(stacked[valid], axis=0, return_inverse=True)
        inverse = inverse.reshape(-1)
        valid_rows = np.flatnonzero(valid)
        order = np.argsort(inverse, kind="stable")
        bounds = np.searchsorted(inverse[order], np.arange(len(combos) + 1))
        for index in range(len(combos)):
            rows = valid_rows[order[bounds[index]:bounds[index + 1]]]
            if rows.size < tol.min_points:
                continue
            number = len(groups)
            labels[rows] = number
            lat, lon = rows[lateral[rows]], rows[longitudinal[rows]]
            groups.append(Group(
                index=number,
                Fz=float(np.mean(data["Fz"][rows])),
                gamma=float(np.mean(data["gamma"][rows])),
                pressure=float(np.mean(data["pressure"][rows])) if "pressure" in data else None,
                Vx=float(np.mean(data["Vx"][rows])) if "Vx" in data else None,
                rows=rows,
                lateral=int(lat.size), longitudinal=int(lon.size),
                combined=int(np.count_nonzero(both[rows])),
                alpha_span=float(np.ptp(data["alpha"][lat])) if lat.size else 0.0,
                kappa_span=float(np.ptp(data["kappa"][lon])) if lon.size else 0.0,
            ))
    return Sweeps(groups, labels, tol, int(np.count_nonzero(labels < 0)), tuple(keys))


@dataclass(frozen=True)
class Support:
    """Whether the data feeds a fit mode, and why (or why not)."""

    mode: str
    supported: bool
    reason: str
    loads: int = 0
    cambers: int = 0


def _distinct(values: list[float], tol: float) -> int:
    if not values:
        return 0
    ordered = np.sort(np.asarray(values))
    return int(1 + np.count_nonzero(np.diff(ordered) > tol))


def supported_fits(data: MeasuredData, sweeps: Sweeps) -> list[Support]:
    """For every fit mode (in the order fitting tools use), what the data supports."""
    tol = sweeps.tolerances
    has = set(data.outputs)
    y_groups = [g for g in sweeps.groups if g.lateral >= tol.min_points
                and g.alpha_span >= tol.alpha_sweep]
    x_groups = [g for g in sweeps.groups if g.longitudinal >= tol.min_points
                and g.kappa_span >= tol.kappa_sweep]
    c_groups = [g for g in sweeps.groups if g.combined >= tol.min_points]

    def scope(groups: list[Group]) -> tuple[int, int, str]:
        loads = _distinct([g.Fz for g in groups], tol.Fz)
        cambers = _distinct([g.gamma for g in groups], tol.gamma)
        notes = [f"{len(groups)} group(s) at {loads} load(s) and {cambers} camber(s)"]
        if loads < 2:
            notes.append("one load: load-dependence coefficients are not identifiable")
        if cambers < 2:
            notes.append("one camber: camber coefficients are not identifiable")
        return loads, cambers, "; ".join(notes)

    def mode(name: str, channels: tuple[str, ...], groups: list[Group], needs: str) -> Support:
        missing = [c for c in channels if c not in has]
        if missing:
            return Support(name, False, f"no {', '.join(missing)} channel")
        if not groups:
            return Support(name, False, f"needs {needs}; the data has none")
        loads, cambers, text = scope(groups)
        return Support(name, True, f"{needs}: {text}", loads, cambers)

    alpha_sweep = (f"α sweeps at κ ≈ 0 (|κ| ≤ {tol.kappa_zero:g}, span ≥ "
                   f"{math.degrees(tol.alpha_sweep):g}°)")
    kappa_sweep = (f"κ sweeps at α ≈ 0 (|α| ≤ {math.degrees(tol.alpha_zero):g}°, span ≥ "
                   f"{tol.kappa_sweep:g})")
    combined_runs = "runs with both slips (κ sweeps at α ≠ 0)"
    out = [
        mode("pure-fx", ("Fx",), x_groups, kappa_sweep),
        mode("pure-fy", ("Fy",), y_groups, alpha_sweep),
        mode("pure-mz", ("Mz",), y_groups, alpha_sweep),
        mode("combined-fxfy", ("Fx", "Fy"), c_groups, combined_runs),
    ]
    mx = mode("mx-my", ("Mx",), y_groups, alpha_sweep) if "Mx" in has else None
    my = mode("mx-my", ("My",), x_groups, kappa_sweep) if "My" in has else None
    if mx is None and my is None:
        out.append(Support("mx-my", False, "no Mx or My channel"))
    else:
        parts = [s for s in (mx, my) if s is not None]
        ok = any(s.supported for s in parts)
        reason = "; ".join(("Mx: " if s is mx else "My: ") + s.reason for s in parts)
        out.append(Support("mx-my", ok, reason, max(s.loads for s in parts),
                           max(s.cambers for s in parts)))
    out.append(mode("combined-mz", ("Mz",), c_groups, combined_runs))
    return out
