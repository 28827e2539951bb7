"""One SWIFT run prepared for the 3-D view: inputs → road → simulation → frames.

No viser here: the panel calls :func:`prepare` in a background thread and then asks the
result for frames and plot data.
"""

from __future__ import annotations

import dataclasses
import math
import threading
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from explorer.scene import geometry as g
from explorer.scene import poses as p

if TYPE_CHECKING:  # models.swift is imported when a run is made (the tab opens fast)
    from models.swift.road import EffectiveRoad
    from models.swift.simulate import SwiftRun

ROAD_KINDS = ("cleat", "step", "plank", "session")  # "session": the tab's loaded .rdf


@dataclass(frozen=True)
class RunInputs:
    """What the SWIFT panel lets the user set (SI)."""

    road_kind: str = "cleat"
    obstacle_height: float = 0.02  # [m]
    obstacle_length: float = 0.05  # [m] along the road (cleat, plank; step: back down)
    obstacle_start: float = 0.7  # [m] where the obstacle begins
    speed: float = 10.0  # forward speed [m/s]
    axle_mode: str = "height"  # "height": axle held at a height; "load": constant load
    axle_height: float | None = None  # [m]; None: the height carrying FNOMIN
    load: float | None = None  # [N] in "load" mode; None: FNOMIN
    wheel_inertia: float = 0.8  # rim + brake + hub about the spin axis [kg m²]
    slip_angle: float = 0.0  # [rad]
    camber: float = 0.0  # [rad]
    distance: float = 2.0  # [m] the run, starting at x = 0
    # ROAD_INCREMENT [m] of the effective road; None: the CLI's rule, chosen in
    # models.swift.simulate by models.swift.road.choose_increment (the file's value, or
    # 0.01 m for features shorter than twice it, said in the run's notes)
    increment: float | None = None

    @property
    def duration(self) -> float:
        return self.distance / self.speed


def make_road(inputs: RunInputs, session_road=None):
    """The road to run on: a synthetic obstacle, or the tab's loaded road."""
    from models import rdf

    kind = inputs.road_kind
    if kind == "session":
        if session_road is None:
            raise ValueError("no road file is loaded in this tab")
        return session_road
    h, length, start = inputs.obstacle_height, inputs.obstacle_length, inputs.obstacle_start
    if kind == "cleat":
        return rdf.cleat(h, length, start)
    if kind == "plank":
        return rdf.plank(h, length, start)
    if kind == "step":
        return rdf.step(h, start)
    raise ValueError(f"unknown road kind {kind!r}")


def nominal_load(params) -> float:
    return float(params.get("FNOMIN") or 4000.0)


def simulate(tyre, road, inputs: RunInputs):
    """Run ``models.swift.simulate`` for these inputs (the one place that calls it).

    The increment is left to ``simulate`` as ``swift`` on the command line leaves it
    (``increment=None`` there too): the same :func:`models.swift.road.choose_increment`
    samples the road, so GUI and CLI run a road at the same increment and say why.
    """
    from models.swift.simulate import simulate as swift_simulate

    kwargs: dict = dict(speed=inputs.speed, duration=inputs.duration, x0=0.0,
                        wheel_inertia=inputs.wheel_inertia, increment=inputs.increment,
                        slip_angle=inputs.slip_angle, camber=inputs.camber)
    if inputs.axle_mode == "load":
        kwargs["load"] = inputs.load if inputs.load is not None else nominal_load(tyre.params)
    elif inputs.axle_height is not None:
        kwargs["height"] = inputs.axle_height
    return swift_simulate(tyre, road, **kwargs)


@dataclass
class Prepared:
    """A finished run with everything the view needs to draw any instant of it."""

    run: SwiftRun
    anim: p.Animation
    effective_road: EffectiveRoad
    dims: g.TyreDimensions
    fz0: float
    road_x: np.ndarray  # the drawn stretch of road
    road_z: np.ndarray
    plane_length: float
    inputs: RunInputs
    road_name: str
    focus_x: float  # where the road is interesting (the obstacle), within the run
    _cache: dict[float, p.ConstructionView] = field(default_factory=dict)
    _lock: threading.Lock = field(default_factory=threading.Lock)

    def construction(self, t: float) -> p.ConstructionView:
        """The effective-plane construction at time t (cached by the sample)."""
        key = round(t, 6)
        with self._lock:
            hit = self._cache.get(key)
        if hit is not None:
            return hit
        s = self.anim.sample(t)
        # The follower the simulation used: under the belt centre, with the run's own
        # (FLT_A-filtered) contact length, so w and β are the simulated ones.
        c = self.effective_road.construction_at(s["x"] + s["rho_bx"], s["Fz"], a=s["a"])
        # The road as drawn: the polyline itself, whose vertical edges are two points
        # at one x (Construction.road_z samples Road.height there, which is
        # right-continuous, so both points of an edge get the upper height).
        road = np.stack(g.road_window(self.road_x, self.road_z, *c.window), -1)
        view = dataclasses.replace(self._view(c), road=road)
        with self._lock:
            if len(self._cache) > 4096:
                self._cache.clear()
            self._cache[key] = view
        return view

    def passage(self, before: float = 0.6, after: float = 0.6) -> tuple[float, float]:
        """The times at which the wheel centre is ``before`` short of and ``after`` past
        the focus: the stretch worth a recording."""
        return (self.anim.time_at_distance(self.focus_x - before),
                self.anim.time_at_distance(self.focus_x + after))

    def overview(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Basic functions (with each segment's step number), basic curve and sampled
        road over the whole drawn stretch, as overlay segments (:func:`poses.basic_segments`;
        they belong to the road, so they are drawn once per run)."""
        lo, hi = float(self.road_x[0]), float(self.road_x[-1])
        n = min(int((hi - lo) / 0.002) + 1, 20001)  # 2 mm: smooth at any zoom
        c = self.effective_road.construction_at(0.5 * (lo + hi), self.fz0,
                                                half_width=0.5 * (hi - lo), samples=n)
        y = -(self.dims.width / 2 + p.OVERLAY_GAP)
        return p.basic_segments(self._view(c), y)

    def _view(self, c) -> p.ConstructionView:
        steps = getattr(self.effective_road, "steps", None)
        return p.ConstructionView.from_construction(
            c, step_x=None if steps is None else np.asarray(steps.x, dtype=float))

    def frame(self, t: float, exaggeration: float) -> tuple[p.Sample, p.ConstructionView,
                                                            p.FrameState]:
        s = self.anim.sample(t)
        c = self.construction(t)
        return s, c, p.frame_state(s, c, self.dims, exaggeration=exaggeration, fz0=self.fz0,
                                   slip_angle=self.inputs.slip_angle,
                                   camber=self.inputs.camber)


# The CLI's wording in a note, and what the tab says instead (the tab has no option).
_CLI_WORDING = {"--increment sets it": "the command line's --increment sets it"}


def run_notes(run) -> list[str]:
    """The run's notes as the SWIFT tab shows them (models.swift.SwiftRun.notes: guards
    that acted, the increment chosen and why, contact lost), in the tab's words."""
    out = []
    for note in getattr(run, "notes", ()) or ():
        text = str(note)
        for cli, gui in _CLI_WORDING.items():
            text = text.replace(cli, gui)
        out.append(text)
    return out


def patch_half_length(sample) -> float:
    """The contact patch drawn at an instant: the run's half length a (231) while the
    tyre touches the road, none while it is off (a, filtered, lags the lift-off)."""
    return float(sample["a"]) if sample["Fz"] > 0.0 else 0.0


def axle_heights(run) -> np.ndarray | float:
    """The axle height of every sample (the data's ``z_axle``, else the rig's height)."""
    names = run.data.dtype.names
    if "z_axle" in names:
        return np.asarray(run.data["z_axle"], dtype=float)
    return float(run.rig.height)


def prepare(tyre, road, inputs: RunInputs) -> Prepared:
    """Simulate and set up the drawing of one run."""
    from models.swift.road import EffectiveRoad, follower_spacing

    run = simulate(tyre, road, inputs)
    anim = p.Animation(run.data, axle_z=axle_heights(run))
    dims = g.TyreDimensions.from_params(tyre.params)
    x = anim.x
    margin = 1.2 * dims.unloaded_radius + 0.3
    lo, hi = float(x.min()) - margin, float(x.max()) + margin
    effective = EffectiveRoad(road, tyre, run.increment, x_range=(lo, hi))
    z = np.asarray(road.z_left, dtype=float) + float(getattr(road, "offset", 0.0))
    road_x, road_z = g.road_window(np.asarray(road.x, dtype=float), z, lo, hi)
    # long enough for the widest follower of the run (227) at its own contact length
    spacing = float(follower_spacing(float(np.max(run.data["a"])), effective.params.q_limp1,
                                     effective.params.q_limp2))
    plane_length = max(2.0 * spacing, 0.15) + 0.06
    return Prepared(run=run, anim=anim, effective_road=effective, dims=dims,
                    fz0=nominal_load(tyre.params), road_x=road_x, road_z=road_z,
                    plane_length=plane_length, inputs=inputs,
                    road_name=str(getattr(road, "name", "road")),
                    focus_x=focus(road_x, road_z, float(x.min()), float(x.max())))


def focus(road_x: np.ndarray, road_z: np.ndarray, x_lo: float, x_hi: float) -> float:
    """The middle of the first height change within [x_lo, x_hi], else the run's middle."""
    change = np.flatnonzero(np.diff(road_z) != 0)
    xs = road_x[change]
    xs = xs[(xs >= x_lo) & (xs <= x_hi)]
    if xs.size == 0:
        return 0.5 * (x_lo + x_hi)
    first = xs[0]
    near = xs[xs <= first + 0.5]
    return float(0.5 * (near[0] + near[-1]))


def slow_motion_factors() -> dict[str, float]:
    """Playback rate choices: fraction of real time."""
    return {"1/100": 0.01, "1/50": 0.02, "1/20": 0.05, "1/10": 0.1, "1/5": 0.2,
            "1/2": 0.5, "real time": 1.0}


def frame_period(fps: float) -> float:
    return 1.0 / fps if fps > 0 and math.isfinite(fps) else 1.0 / 30.0
