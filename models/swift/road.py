"""SWIFT's effective road input: basic functions, basic curve and the two-point follower.

The manual (Effective Road Input, (225)–(227), Figs. 43–48) describes the construction in
words; docs/readings.md ("Effective road input", steps 1–7) fixes our reading:

1. the road is sampled every ROAD_INCREMENT with a zero-order hold, and every change of the
   sampled height Δh_i at x_i is a step;
2. λ_RIGID(h) = √(2·R0·|h| − h²), the length of a rigid wheel's response to a step
   (:func:`rigid_wheel_length`, inference);
3. each step gets a quarter-sine basic function of height Δh_i and length
   λ_bf = Q_LBF·λ_RIGID (225), ending at the step when going up and starting at it when
   going down (:data:`BASIC_FUNCTION_PLACEMENT`, inference);
4. shifted by the offset λ_os (226), read as Q_LOS2·λ_RIGID(|h| − Q_LOS1·R0): an up-step's
   function moves λ_os past the step, a down-step's is the exact mirror image of an
   up-step's, offset included (:data:`OFFSET_PLACEMENT`, the note's ruling);
5. the basic curve is the base height plus the sum of all basic functions;
6. two points ``spacing`` = λ_imp (227) apart ride the basic curve; w is the mean of their
   heights and β the angle of the line through them (rising ahead > 0);
7. λ_imp follows from the half contact length a (231) at the current load.

Two invariants follow from 3–4 and are tested (tests/test_swift_envelope_invariants.py):
fore-aft symmetry (a mirrored road gives the mirrored w and −β) and, for the example tyre,
w = β = 0 until the loaded tyre's undeformed contour reaches a step's edge.

Everything is vectorised over the road positions; :meth:`EffectiveRoad.grid` tabulates the
basic curve once per simulation so the time integration only interpolates.
:func:`choose_increment` picks the ROAD_INCREMENT a run uses (0.01 m for roads with
features shorter than twice the file's) and says so.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from models.errors import TyreFileError
from models.swift.contact import half_contact_length
from models.swift.parameters import SwiftParameters, as_params, require

# The manual: "values below 0.01 meter are ignored" for ROAD_INCREMENT.
MIN_ROAD_INCREMENT = 0.01
# Sample positions k·Δ are rounded to this many decimals (sub-nanometre), so that k·Δ
# landing a rounding error short of a vertical edge of the road data (e.g. 105·0.01 vs 1.05)
# does not move a step by a whole increment.
SAMPLE_DECIMALS = 12
# Note step 4, ruling: an up-step's basic function moves λ_os past the step (along +x: the
# enveloping tyre lifts later than a rigid wheel would); a down-step's is the exact mirror
# image of an up-step's about the step, offset included (it moves λ_os back over the step,
# against +x). The earlier reading, every function shifted toward the approaching tyre,
# broke fore-aft symmetry and made w rise before the tyre touched a cleat.
OFFSET_PLACEMENT = ("up-step: moved λ_os past the step; down-step: the mirror image of an "
                    "up-step, offset included (moved λ_os back over the step)")
# Note step 3: an up-step's quarter sine ends at the step (steep start, flat top, like a
# rigid wheel climbing an edge); a down-step's is its mirror image and starts at the step.
BASIC_FUNCTION_PLACEMENT = "up: ends at the step; down: starts at the step (mirror image)"
# The manual: the enveloping "has been validated for isolated obstacles up to 10% of the
# tire radius"; a run over higher steps says so (EffectiveRoad.notes). A step of R0 or more
# has no rigid-wheel length (note step 2) and is refused.
VALIDATED_STEP_RATIO = 0.1
# Along-road distance [m] below which two height changes are one vertical edge (a file
# may write an edge as x and x + 1 µm to keep x increasing): not a feature of its own.
EDGE_TOLERANCE = 1.0e-4
# The two follower points stay at least this far apart [m], so that β is the slope of the
# basic curve when the contact length vanishes (a = 0 after lift-off), not 0/0 (ours).
MIN_FOLLOWER_SPACING = 1.0e-6


# --- the formulas ----------------------------------------------------------------------
def rigid_wheel_length(h, R0: float):
    """λ_RIGID(h) = √(2·R0·|h| − h²) (note step 2, inference); |h| is capped at R0."""
    h = np.minimum(np.abs(np.asarray(h, dtype=float)), R0)
    return np.sqrt(np.maximum(2.0 * R0 * h - h * h, 0.0))


def basic_function_length(h, R0: float, q_lbf: float):
    """(225): λ_bf = q_lbf·λ_RIGID(h)."""
    return q_lbf * rigid_wheel_length(h, R0)


def basic_function_offset(h, R0: float, q_los1: float, q_los2: float):
    """(226), as the note reads it: λ_os = q_los2·λ_RIGID(|h| − q_los1·R0) above the threshold.

    The printed product of two lengths is read as λ_RIGID evaluated at the reduced height;
    λ_os = 0 for |h| ≤ q_los1·R0.
    """
    excess = np.abs(np.asarray(h, dtype=float)) - q_los1 * R0
    return np.where(excess > 0.0, q_los2 * rigid_wheel_length(np.maximum(excess, 0.0), R0),
                    0.0)


def follower_spacing(a, q_limp1: float, q_limp2: float):
    """(227): λ_imp = 2·(q_limp1·a + q_limp2·a²), the distance between the follower points,
    at least MIN_FOLLOWER_SPACING.

    Floats (the rig's right-hand side calls it) or arrays; a list is read as an array.
    """
    if isinstance(a, float | int):
        return max(2.0 * (q_limp1 * a + q_limp2 * a * a), MIN_FOLLOWER_SPACING)
    a = np.asarray(a, dtype=float)
    return np.maximum(2.0 * (q_limp1 * a + q_limp2 * a * a), MIN_FOLLOWER_SPACING)


def unit_basic_function(xi, up):
    """Quarter sine rising from 0 to 1 over ξ ∈ [0, 1] (note step 3).

    Up-step: sin(π·ξ/2) (steep start, flat top at the step). Down-step: its mirror image,
    1 − cos(π·ξ/2) (flat at the step, steep at the end). Broadcasts ``xi`` and ``up``.
    """
    xi = np.clip(np.asarray(xi, dtype=float), 0.0, 1.0)
    quarter = 0.5 * np.pi * xi
    return np.where(up, np.sin(quarter), 1.0 - np.cos(quarter))


# --- parameters ------------------------------------------------------------------------
# The .tir key of each field of EnvelopingParameters (a subset of SwiftParameters).
ENVELOPING_KEYS = {
    "R0": "UNLOADED_RADIUS", "Fz0": "FNOMIN", "q_a1": "Q_A1", "q_a2": "Q_A2",
    "q_lbf": "Q_LBF", "q_los1": "Q_LOS1", "q_los2": "Q_LOS2", "q_limp1": "Q_LIMP1",
    "q_limp2": "Q_LIMP2", "road_increment": "ROAD_INCREMENT",
}


@dataclass(frozen=True)
class EnvelopingParameters:
    """The parameters of the effective road input (SI)."""

    R0: float
    Fz0: float
    q_a1: float
    q_a2: float
    q_lbf: float
    q_los1: float
    q_los2: float
    q_limp1: float
    q_limp2: float
    road_increment: float

    @classmethod
    def from_params(cls, tyre_or_params) -> EnvelopingParameters:
        """From a :class:`models.Tyre`, a flat SI mapping or :class:`SwiftParameters`."""
        if isinstance(tyre_or_params, EnvelopingParameters):
            return tyre_or_params
        if isinstance(tyre_or_params, SwiftParameters):  # the same fields by name
            return cls(**{name: getattr(tyre_or_params, name) for name in ENVELOPING_KEYS})
        params, source = as_params(tyre_or_params)
        return cls(**{name: require(params, key, source)
                      for name, key in ENVELOPING_KEYS.items()})

    def half_contact_length(self, Fz):
        """(231), vectorised: the half contact length a [m] at load Fz [N]."""
        return half_contact_length(Fz, self.R0, self.Fz0, self.q_a1, self.q_a2)

    def spacing(self, Fz):
        """λ_imp (227) at load Fz, from a (231) [m]."""
        return follower_spacing(self.half_contact_length(Fz), self.q_limp1, self.q_limp2)


# --- results ---------------------------------------------------------------------------
@dataclass(frozen=True)
class Steps:
    """The steps of the sampled road and their basic functions (arrays of one length)."""

    x: np.ndarray  # where the sampled height changes [m]
    dh: np.ndarray  # the change Δh_i [m]
    z_before: np.ndarray  # sampled height just before the step [m]
    length: np.ndarray  # λ_bf (225) [m]
    offset: np.ndarray  # λ_os (226) [m]
    start: np.ndarray  # where the (shifted) basic function starts [m]
    end: np.ndarray  # where it ends [m]

    def __len__(self) -> int:
        return int(self.x.size)

    @property
    def up(self) -> np.ndarray:
        return self.dh > 0.0


@dataclass(frozen=True)
class BasicFunction:
    """One step's basic function, for drawing: its numbers and its sampled curve."""

    step_x: float  # where the sampled road steps [m]
    height: float  # Δh [m] (negative for a down-step)
    z_before: float  # road level before the step [m]
    length: float  # λ_bf (225) [m]
    offset: float  # λ_os (226) [m]
    start: float  # start of the quarter sine [m]
    end: float  # end of the quarter sine [m]
    x: np.ndarray  # sampled curve, shape (n,) [m]
    z: np.ndarray  # z_before + Δh·(quarter sine), shape (n,) [m]


@dataclass(frozen=True)
class Construction:
    """Everything needed to draw the effective-road construction at one position.

    All lengths in metres along the road, heights in metres; arrays are 1-D.
    """

    x: float  # where the construction is evaluated (the wheel centre) [m]
    Fz: float  # the load used for the contact length [N]
    a: float  # half contact length (231) [m]
    spacing: float  # λ_imp (227), distance between the follower points [m]
    w: float  # effective height [m]
    beta: float  # effective plane angle [rad], rising ahead > 0
    rear: tuple[float, float]  # (x, z) of the rear follower point on the basic curve
    front: tuple[float, float]  # (x, z) of the front follower point
    window: tuple[float, float]  # x-range the arrays below cover
    road_x: np.ndarray  # the road as given (polyline) within the window
    road_z: np.ndarray
    sampled_x: np.ndarray  # the zero-order-hold staircase within the window
    sampled_z: np.ndarray
    basic_functions: tuple[BasicFunction, ...]  # of the steps whose function meets the window
    basic_x: np.ndarray  # the basic curve within the window
    basic_z: np.ndarray

    def plane(self, half_length: float | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Two points (x, z) of the effective plane through (x, w) at angle β."""
        h = self.spacing / 2.0 if half_length is None else half_length
        xs = np.array([self.x - h, self.x + h])
        return xs, self.w + (xs - self.x) * math.tan(self.beta)


@dataclass(frozen=True)
class BasicCurveGrid:
    """The basic curve tabulated on a fine grid, with a float-only two-point follower.

    For the time integration: :meth:`follower` takes and returns plain floats.
    """

    x0: float
    dx: float
    z: tuple[float, ...]

    @cached_property
    def uneven(self) -> list[int]:
        """Prefix counts of the cells where the basic curve is not level: entry i counts
        the cells before node i (computed once per grid, shared by the models on it)."""
        z = np.fromiter(self.z, dtype=float, count=len(self.z))
        return np.concatenate(([0], np.cumsum(np.diff(z) != 0.0))).tolist()

    def height(self, x: float) -> tuple[float, float]:
        """(B(x), dB/dx) by linear interpolation; held level beyond the grid."""
        z = self.z
        u = (x - self.x0) / self.dx
        i = int(u) if u >= 0.0 else -1
        if i < 0:
            return z[0], 0.0
        if i >= len(z) - 1:
            return z[-1], 0.0
        z0 = z[i]
        slope = (z[i + 1] - z0) / self.dx
        return z0 + (u - i) * (z[i + 1] - z0), slope

    def follower(self, x: float, spacing: float) -> tuple[float, float, float]:
        """(w, tan β, dw/dx) of the two-point follower at ``x`` (note step 6); ``spacing``
        is held at least MIN_FOLLOWER_SPACING."""
        spacing = max(spacing, MIN_FOLLOWER_SPACING)
        half = 0.5 * spacing
        zr, sr = self.height(x - half)
        zf, sf = self.height(x + half)
        tan_beta = (zf - zr) / spacing
        return 0.5 * (zr + zf), tan_beta, 0.5 * (sr + sf)


class EffectiveRoad:
    """The effective road input of SWIFT for one road, tyre and sample increment.

    ``road`` is a :class:`models.rdf.Road` (or anything with ``height(s, track)`` and, for
    drawing, ``x``); ``tyre`` a :class:`models.Tyre`, a flat SI parameter mapping or
    :class:`SwiftParameters`. ``increment`` overrides the file's ROAD_INCREMENT (cleats
    need 0.01 m); values below 0.01 m are raised to 0.01 m as the manual prescribes.
    ``x_range`` limits the sampling to where a simulation runs (default: where the road
    is not level, plus one increment either side).
    """

    def __init__(self, road, tyre, increment: float | None = None, *, track: str = "left",
                 x_range: tuple[float, float] | None = None) -> None:
        self.road = road
        self.track = track
        self.params = EnvelopingParameters.from_params(tyre)
        p = self.params
        requested = p.road_increment if increment is None else float(increment)
        if not requested > 0.0 or not math.isfinite(requested):
            raise ValueError(f"road increment must be positive, not {requested!r}")
        self.increment = max(requested, MIN_ROAD_INCREMENT)
        self.increment_raised = requested < MIN_ROAD_INCREMENT
        self.name = getattr(road, "name", "road")
        self._sample(x_range)

    @classmethod
    def from_profile(cls, x, z, tyre, increment: float | None = None, *,
                     name: str = "profile") -> EffectiveRoad:
        """From plain arrays: a polyline road with heights ``z`` at ``x`` (sorted)."""
        return cls(_Profile(np.asarray(x, float), np.asarray(z, float), name), tyre, increment)

    # -- step 1: zero-order-hold sampling and the steps ----------------------------------
    def _sample(self, x_range: tuple[float, float] | None) -> None:
        d = self.increment
        lo, hi = _feature_range(self.road, self.track)
        if x_range is not None:
            lo = max(lo, x_range[0]) if lo is not None else None
            hi = min(hi, x_range[1]) if hi is not None else None
        if lo is None or hi is None or hi < lo:
            level = float(self.road.height(x_range[0] if x_range else 0.0, self.track))
            k = np.array([0.0])
            self.sample_x = k
            self.sample_z = np.array([level])
        else:
            k = np.arange(math.floor(lo / d) - 1, math.ceil(hi / d) + 2, dtype=float)
            self.sample_x = np.round(k * d, SAMPLE_DECIMALS)
            self.sample_z = np.asarray(self.road.height(self.sample_x, self.track), dtype=float)
        self.base_height = float(self.sample_z[0])
        dz = np.diff(self.sample_z)
        where = np.flatnonzero(dz != 0.0) + 1
        x, dh = self.sample_x[where], dz[where - 1]
        p = self.params
        tall = np.flatnonzero(np.abs(dh) >= p.R0)
        if tall.size:
            i = tall[0]
            raise TyreFileError(
                f"the road steps by {dh[i] * 1e3:.0f} mm at x = {x[i]:g} m "
                f"(sampled every {d:g} m), not less than the tyre's radius R0 = "
                f"{p.R0 * 1e3:.0f} mm: no rigid-wheel length (225) for it; SWIFT's "
                "enveloping is validated for obstacles up to 10 % of R0", file=self.name)
        self.max_step = float(np.abs(dh).max()) if dh.size else 0.0
        length = np.maximum(basic_function_length(dh, p.R0, p.q_lbf), 1e-12)
        offset = basic_function_offset(dh, p.R0, p.q_los1, p.q_los2)
        up = dh > 0.0
        # OFFSET_PLACEMENT: up ends λ_os past the step, down (the mirror) starts λ_os before
        start = np.where(up, x + offset - length, x - offset)
        self.steps = Steps(x=x, dh=dh, z_before=self.sample_z[where - 1], length=length,
                           offset=offset, start=start, end=start + length)
        order = np.argsort(self.steps.end, kind="stable")
        self._end_sorted = self.steps.end[order]
        self._end_cumsum = np.cumsum(self.steps.dh[order])

    @property
    def notes(self) -> list[str]:
        """What a user should know about how this road was read (one line each)."""
        lines = []
        if self.increment_raised:
            lines.append(f"road increment raised to the manual's minimum {self.increment:g} m")
        limit = VALIDATED_STEP_RATIO * self.params.R0
        if self.max_step > limit:
            lines.append(
                f"the sampled road steps by up to {self.max_step * 1e3:.0f} mm, beyond the "
                f"{limit * 1e3:.0f} mm (10 % of R0) the manual's enveloping is validated for")
        return lines

    def sampled_height(self, x) -> np.ndarray:
        """The zero-order-hold road (step 1) at ``x``: height of the last sample ≤ x."""
        x = np.asarray(x, dtype=float)
        i = np.clip(np.searchsorted(self.sample_x, x, side="right") - 1, 0, None)
        return self.sample_z[i]

    # -- steps 3–5: the basic curve -----------------------------------------------------
    def basic_curve(self, x) -> np.ndarray:
        """The basic curve at ``x`` (any shape): base height + Σ basic functions."""
        x = np.asarray(x, dtype=float)
        flat = x.ravel()
        out = np.full(flat.shape, self.base_height)
        s = self.steps
        if len(s) == 0 or flat.size == 0:
            return out.reshape(x.shape)
        # steps whose basic function is complete at x contribute their whole Δh
        n_done = np.searchsorted(self._end_sorted, flat, side="right")
        out += np.where(n_done > 0, self._end_cumsum[np.maximum(n_done - 1, 0)], 0.0)
        # steps whose basic function is under way at x (start < x < end): pair them up
        order = np.argsort(flat, kind="stable")
        xs = flat[order]
        first = np.searchsorted(xs, s.start, side="right")
        last = np.searchsorted(xs, s.end, side="left")
        counts = np.maximum(last - first, 0)
        total = int(counts.sum())
        if total:
            which = np.repeat(np.arange(len(s)), counts)
            begin = np.cumsum(counts) - counts
            pos = first[which] + (np.arange(total) - begin[which])
            xi = (xs[pos] - s.start[which]) / s.length[which]
            part = s.dh[which] * unit_basic_function(xi, s.dh[which] > 0.0)
            extra = np.bincount(pos, weights=part, minlength=xs.size)
            out[order] += extra
        return out.reshape(x.shape)

    # -- steps 6–7: the two-point follower ----------------------------------------------
    def spacing(self, Fz) -> np.ndarray:
        """λ_imp (227) from the half contact length (231) at load ``Fz`` [m]."""
        return self.params.spacing(Fz)

    def follower(self, x, Fz):
        """(x_rear, z_rear, x_front, z_front) of the two follower points, vectorised."""
        x = np.asarray(x, dtype=float)
        half = 0.5 * self.spacing(Fz)
        xr, xf = np.broadcast_arrays(x - half, x + half)
        return xr, self.basic_curve(xr), xf, self.basic_curve(xf)

    def evaluate(self, x, Fz) -> tuple[np.ndarray, np.ndarray]:
        """Effective height w and plane angle β [rad] at ``x`` for load ``Fz`` (broadcast)."""
        return self.evaluate_at_length(x, self.params.half_contact_length(Fz))

    def evaluate_at_length(self, x, a) -> tuple[np.ndarray, np.ndarray]:
        """w and β [rad] at ``x`` for the half contact length ``a`` [m] (broadcast).

        For redrawing a simulated instant: the rig's ``a`` ((231) at its load,
        FLT_A-filtered) is in ``SwiftRun.data["a"]``, and ``x`` is the belt centre,
        ``x + rho_bx``.
        """
        x = np.asarray(x, dtype=float)
        half = 0.5 * follower_spacing(a, self.params.q_limp1, self.params.q_limp2)
        xr, xf = np.broadcast_arrays(x - half, x + half)
        zr, zf = self.basic_curve(xr), self.basic_curve(xf)
        return 0.5 * (zr + zf), np.arctan((zf - zr) / (xf - xr))

    def grid(self, x_lo: float, x_hi: float, dx: float = 0.001) -> BasicCurveGrid:
        """The basic curve tabulated on [x_lo, x_hi] every ``dx`` (for the simulation)."""
        n = max(math.ceil((x_hi - x_lo) / dx) + 1, 2)
        xs = x_lo + dx * np.arange(n)
        return BasicCurveGrid(x0=float(x_lo), dx=float(dx),
                              z=tuple(self.basic_curve(xs).tolist()))

    # -- the picture --------------------------------------------------------------------
    def construction_at(self, x: float, Fz: float, *, a: float | None = None,
                        half_width: float | None = None, samples: int = 201,
                        samples_per_function: int = 33) -> Construction:
        """The construction at wheel position ``x`` and load ``Fz`` (for the 3-D view).

        ``a`` [m], when given, is the half contact length to use instead of (231) at
        ``Fz`` — pass ``SwiftRun.data["a"]`` of the instant to draw exactly the follower
        the simulation used. ``half_width`` (default R0) sets the window
        [x − half_width, x + half_width]; the basic functions of every step whose function
        meets the window are included whole; ``samples`` points sample the basic curve
        over the window, ``samples_per_function`` each basic function.
        """
        x, Fz = float(x), float(Fz)
        p = self.params
        hw = p.R0 if half_width is None else float(half_width)
        lo, hi = x - hw, x + hw
        a = float(p.half_contact_length(Fz)) if a is None else max(float(a), 0.0)
        spacing = float(follower_spacing(a, p.q_limp1, p.q_limp2))
        w, beta = (float(v) for v in self.evaluate_at_length(x, a))
        xr, xf = x - spacing / 2.0, x + spacing / 2.0
        zr, zf = (float(v) for v in self.basic_curve(np.array([xr, xf])))

        s = self.steps
        near = np.flatnonzero((s.end >= lo) & (s.start <= hi))
        functions = []
        for i in near:  # a handful of steps near the tyre, each drawn as a sampled curve
            fx = np.linspace(s.start[i], s.end[i], samples_per_function)
            fz = s.z_before[i] + s.dh[i] * unit_basic_function(
                (fx - s.start[i]) / s.length[i], s.dh[i] > 0.0)
            functions.append(BasicFunction(
                step_x=float(s.x[i]), height=float(s.dh[i]), z_before=float(s.z_before[i]),
                length=float(s.length[i]), offset=float(s.offset[i]),
                start=float(s.start[i]), end=float(s.end[i]), x=fx, z=fz))

        road_x, road_z = self._polyline(lo, hi)
        sampled_x, sampled_z = self._staircase(lo, hi)
        basic_x = np.linspace(lo, hi, samples)
        return Construction(
            x=x, Fz=Fz, a=a, spacing=spacing, w=w, beta=beta, rear=(xr, zr), front=(xf, zf),
            window=(lo, hi), road_x=road_x, road_z=road_z, sampled_x=sampled_x,
            sampled_z=sampled_z, basic_functions=tuple(functions), basic_x=basic_x,
            basic_z=self.basic_curve(basic_x))

    def _polyline(self, lo: float, hi: float) -> tuple[np.ndarray, np.ndarray]:
        """The road's own vertices within (lo, hi), with its heights at the window ends.

        The vertices' own heights are used, not ``height()`` at them: heights are
        right-continuous, so at a vertical edge (two vertices at one x) ``height()`` gives
        the upper value twice and a cleat would draw as a ramp.
        """
        ends = np.asarray(self.road.height(np.array([lo, hi]), self.track), dtype=float)
        x_all = np.asarray(getattr(self.road, "x", np.empty(0)), dtype=float)
        z_name = "z_right" if self.track == "right" else "z_left"
        if not hasattr(self.road, z_name):
            return np.array([lo, hi]), ends
        z_all = np.asarray(getattr(self.road, z_name), dtype=float) + float(
            getattr(self.road, "offset", 0.0))
        inside = (x_all > lo) & (x_all < hi)
        return (np.concatenate(([lo], x_all[inside], [hi])),
                np.concatenate((ends[:1], z_all[inside], ends[1:])))

    def _staircase(self, lo: float, hi: float) -> tuple[np.ndarray, np.ndarray]:
        """The zero-order-hold road on [lo, hi] as a polyline with vertical risers."""
        inside = self.steps.x[(self.steps.x > lo) & (self.steps.x < hi)]
        edges = np.concatenate(([lo], inside, [hi]))
        levels = self.sampled_height(edges[:-1])
        xs = np.repeat(edges, 2)[1:-1]
        zs = np.repeat(levels, 2)
        return xs, zs


def shortest_feature(road, track: str = "left") -> float | None:
    """The shortest distance [m] between two height changes of the road's polyline, or None.

    A height change is where a segment starts or stops changing height; a vertical edge (x
    repeated, or written within EDGE_TOLERANCE) is one change, not a feature 0 mm long. A
    cleat gives its length, a ramp its run, a bevelled cleat its bevel.
    """
    x = np.asarray(getattr(road, "x", ()), dtype=float)
    z = np.asarray(getattr(road, "z_right" if track == "right" else "z_left", ()), dtype=float)
    if x.size < 2 or z.shape != x.shape:
        return None
    changing = np.diff(z) != 0.0
    points = np.sort(np.concatenate([x[:-1][changing], x[1:][changing]]))
    if points.size < 2:
        return None
    gaps = np.diff(points)
    gaps = gaps[gaps > EDGE_TOLERANCE]
    return float(gaps.min()) if gaps.size else None


def _on_grid(road, track: str, increment: float) -> bool:
    """True when every point where the road's height changes lies on k·increment."""
    x = np.asarray(getattr(road, "x", ()), dtype=float)
    z = np.asarray(getattr(road, "z_right" if track == "right" else "z_left", ()), dtype=float)
    changing = np.diff(z) != 0.0
    points = np.concatenate([x[:-1][changing], x[1:][changing]]) / increment
    return bool(np.all(np.abs(points - np.round(points)) < 1e-6))


@dataclass(frozen=True)
class Sampling:
    """The ROAD_INCREMENT a run uses, and the one line that says why when it is not the
    file's (``note`` None: the file's value, nothing to say)."""

    increment: float  # [m], at least MIN_ROAD_INCREMENT
    note: str | None
    requested: bool  # True when the caller gave the increment (CLI --increment)


def choose_increment(road, tyre, increment: float | None = None, *,
                     track: str = "left") -> Sampling:
    """The sampling of ``road`` for ``tyre`` (a Tyre, SI mapping or parameters).

    ``increment`` given: that value (at least the manual's 0.01 m). Not given: the file's
    ROAD_INCREMENT, or 0.01 m (the manual's lower limit) when the road has features shorter
    than twice that — a 50 mm cleat sampled every 0.1 m is missed or stretched — unless
    every height change of the road lies on that increment's grid (road data at the
    sample interval, as the manual advises: the hold then reproduces it exactly). Either
    way features shorter than the increment used are said (the hold stretches them).
    """
    p = EnvelopingParameters.from_params(tyre)
    requested = increment is not None
    value = p.road_increment if increment is None else float(increment)
    if not (value > 0.0 and math.isfinite(value)):
        raise ValueError(f"road increment must be positive, not {value!r}")
    used = max(value, MIN_ROAD_INCREMENT)
    shortest = shortest_feature(road, track)
    parts = []
    if used > value:
        parts.append(f"road increment {value:g} m raised to the manual's minimum "
                     f"{MIN_ROAD_INCREMENT:g} m")
    if (not requested and shortest is not None and shortest < 2.0 * used
            and used > MIN_ROAD_INCREMENT and not _on_grid(road, track, used)):
        parts.append(f"the road has features {shortest * 1e3:.0f} mm long, shorter than "
                     f"twice ROAD_INCREMENT = {used:g} m: sampled every "
                     f"{MIN_ROAD_INCREMENT:g} m (the manual's lower limit; --increment "
                     "sets it)")
        used = MIN_ROAD_INCREMENT
    if (shortest is not None and shortest < used * (1.0 - 1e-6)
            and not _on_grid(road, track, used)):
        parts.append(f"features {shortest * 1e3:.0f} mm long are shorter than the "
                     f"increment {used:g} m: the zero-order hold misses or stretches them")
    return Sampling(increment=used, note="; ".join(parts) or None, requested=requested)


class _Profile:
    """A minimal road from arrays (x sorted, heights z), for :meth:`EffectiveRoad.from_profile`."""

    def __init__(self, x: np.ndarray, z: np.ndarray, name: str) -> None:
        if x.ndim != 1 or x.shape != z.shape or x.size == 0 or np.any(np.diff(x) < 0):
            raise ValueError("profile x and z must be 1-D, of one length, x non-decreasing")
        self.x, self.z, self.name = x, z, name
        self.z_left = self.z_right = z  # one track: the Road attributes construction_at reads

    def height(self, s, track: str = "left") -> np.ndarray:
        # right-continuous at vertical edges, like models.rdf.Road.height
        s = np.asarray(s, dtype=float)
        i = np.clip(np.searchsorted(self.x, s, side="right") - 1, 0, self.x.size - 1)
        j = np.minimum(i + 1, self.x.size - 1)
        dx = self.x[j] - self.x[i]
        t = np.where(dx > 0.0, (s - self.x[i]) / np.where(dx > 0.0, dx, 1.0), 0.0)
        t = np.clip(np.where(s < self.x[0], 0.0, t), 0.0, 1.0)
        return self.z[i] + t * (self.z[j] - self.z[i])

    @property
    def feature_range(self) -> tuple[float, float] | None:
        changes = np.flatnonzero(np.diff(self.z) != 0.0)
        if changes.size == 0:
            return None
        return float(self.x[changes[0]]), float(self.x[changes[-1] + 1])


def _feature_range(road, track: str) -> tuple[float | None, float | None]:
    """(first, last) x where the road height changes, from the road or its polyline."""
    rng = getattr(road, "feature_range", None)
    if rng is None and hasattr(road, "x"):
        x = np.asarray(road.x, dtype=float)
        z = np.asarray(road.height(x, track), dtype=float)
        changes = np.flatnonzero(np.diff(z) != 0.0)
        rng = None if changes.size == 0 else (float(x[changes[0]]), float(x[changes[-1] + 1]))
    if rng is None:
        return None, None
    return rng
