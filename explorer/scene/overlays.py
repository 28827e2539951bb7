"""What the SWIFT plots show beside the current run: the previous runs as faint traces,
labelled with what differed, and the MF steady state on the level stretches (no viser).

Previous runs are kept per tab (the newest :data:`MAX_PREVIOUS`), each as its plotted
series against distance; they are put on the current run's x grid (NaN where they do
not reach).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from explorer.scene.runs import RunInputs

MAX_PREVIOUS = 3
# Faint colours of the previous runs' traces: Fz, Fx (and w), oldest palest.
PREVIOUS_ALPHA = (0.55, 0.4, 0.28)
LEVEL_TOLERANCE = 1e-6  # m and rad: w, β and road height as at the run's start


@dataclass(frozen=True)
class Trace:
    """One finished run as plotted (distance, kN, mm) with what it was run with."""

    inputs: RunInputs
    road_name: str
    tyre_name: str
    load: float  # the load at the run's start [N] (constant-load mode: the load)
    x: np.ndarray
    Fz_kN: np.ndarray
    Fx_kN: np.ndarray
    w_mm: np.ndarray

    @classmethod
    def of(cls, prepared, history: dict[str, np.ndarray]) -> Trace:
        return cls(inputs=prepared.inputs, road_name=str(prepared.road_name),
                   tyre_name=str(getattr(prepared.run, "tyre_name", "")),
                   load=float(prepared.anim.data["Fz"][0]), x=history["x"],
                   Fz_kN=history["Fz_kN"], Fx_kN=history["Fx_kN"], w_mm=history["w_mm"])

    def on(self, x: np.ndarray) -> dict[str, np.ndarray]:
        """The trace's series at x (NaN outside its range)."""
        inside = (x >= self.x[0]) & (x <= self.x[-1])
        out = {}
        for key in ("Fz_kN", "Fx_kN", "w_mm"):
            values = np.full(x.shape, np.nan)
            values[inside] = np.interp(x[inside], self.x, getattr(self, key))
            out[key] = values
        return out


def _short_road(name: str) -> str:
    stem = name.rsplit("/", 1)[-1]
    return stem[:-4] if stem.lower().endswith(".rdf") else stem


def difference(old: Trace, new: Trace) -> str:
    """What ``old`` was run with where it differs from ``new``, briefly (e.g.
    "15 m/s", "cleat_20x50mm, 4.2 kN"); "earlier parameters" when only the tyre's
    parameters (edits in the Parameters or Scaling tabs) can have changed."""
    a, b = old.inputs, new.inputs
    parts = []
    if old.tyre_name != new.tyre_name:
        parts.append(_short_road(old.tyre_name).removesuffix(".tir"))
    if old.road_name != new.road_name or (
            (a.road_kind, a.obstacle_height, a.obstacle_length, a.obstacle_start)
            != (b.road_kind, b.obstacle_height, b.obstacle_length, b.obstacle_start)):
        if a.road_kind in ("cleat", "plank"):
            parts.append(f"{a.road_kind} {1000 * a.obstacle_height:g}×"
                         f"{1000 * a.obstacle_length:g} mm")
        elif a.road_kind == "step":
            parts.append(f"step {1000 * a.obstacle_height:g} mm")
        else:
            parts.append(_short_road(old.road_name))
    if a.speed != b.speed:
        parts.append(f"{a.speed:g} m/s")
    if a.axle_mode != b.axle_mode or a.axle_height != b.axle_height or a.load != b.load \
            or abs(old.load - new.load) > 0.5:
        parts.append(f"{old.load / 1000:.2f} kN")
    if a.slip_angle != b.slip_angle:
        parts.append(f"α {math.degrees(a.slip_angle):g}°")
    if a.camber != b.camber:
        parts.append(f"γ {math.degrees(a.camber):g}°")
    if a.wheel_inertia != b.wheel_inertia:
        parts.append(f"I {a.wheel_inertia:g} kg m²")
    if a.distance != b.distance:
        parts.append(f"{a.distance:g} m run")
    return ", ".join(parts) if parts else "earlier parameters"


class PreviousRuns:
    """The last few runs of a tab, newest first (thread-safe enough: the panel's lock)."""

    def __init__(self, size: int = MAX_PREVIOUS) -> None:
        self._runs: deque[Trace] = deque(maxlen=size)
        self.size = size

    def push(self, trace: Trace) -> None:
        self._runs.appendleft(trace)

    def clear(self) -> None:
        self._runs.clear()

    def __len__(self) -> int:
        return len(self._runs)

    def __iter__(self):
        return iter(self._runs)


def level_mask(data: np.ndarray) -> np.ndarray:
    """Samples on a level stretch: w, β and the road as at the run's (steady) start."""
    w = np.asarray(data["w"], dtype=float)
    beta = np.asarray(data["beta"], dtype=float)
    road = np.asarray(data["road_z"], dtype=float)
    return ((np.abs(w - w[0]) < LEVEL_TOLERANCE) & (np.abs(beta) < LEVEL_TOLERANCE)
            & (np.abs(road - road[0]) < LEVEL_TOLERANCE))


def mf_steady_state(tyre, data: np.ndarray, *, speed: float, slip_angle: float,
                    camber: float) -> tuple[float, float, float]:
    """(Fz, Fx, Fy) [N] of the Magic Formula in steady state at the run's start: its load
    and longitudinal slip κ, the run's slip angle and camber. Steady rolling on a level
    road must give these (../shared/notes/swift.md, "Contact patch")."""
    fz = float(data["Fn"][0]) if "Fn" in (data.dtype.names or ()) else float(data["Fz"][0])
    kappa = float(data["kappa"][0]) if "kappa" in (data.dtype.names or ()) else 0.0
    result = tyre.evaluate(fz, kappa, slip_angle, camber, Vx=speed)
    return fz, float(np.asarray(result.Fx)), float(np.asarray(result.Fy))
