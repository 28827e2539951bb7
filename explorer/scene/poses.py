"""What the SWIFT 3-D view shows at one instant, as plain numbers (no viser here).

``Animation`` wraps a ``SwiftRun``'s data: it interpolates the run at any time, with the
rim angle θ (the run's ``theta``, or ∫Ω dt) and the axle height. ``frame_state`` turns
one such sample and the effective-road construction at that place into node poses
(name → position, wxyz), line segments, arrows and label texts;
``explorer.scene.scene`` only copies them onto viser nodes.

Axes are the road's: x forward, y left, z up (the manual's and ISO 8855's). A positive
rotation about +y moves the wheel's top forward, so the rim spin angle θ = ∫Ω dt with
Ω > 0 when rolling forward; belt wind-up ρbθ, camber ρbγ (about x) and yaw ρbψ
(about z) are rotations of the belt relative to the rim in the same right-handed axes.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from explorer.scene.geometry import TyreDimensions

# Scene-node names. The wheel frame sits at the axle and does not rotate; the rim and
# the belt (rigid ring) hang under it, so the belt's pose is relative to the rim axle.
ROOT = "/swift"
ROAD = f"{ROOT}/road"
ROAD_PROFILE = f"{ROOT}/road_profile"
ROAD_TICKS = f"{ROOT}/road_ticks"
WHEEL = f"{ROOT}/wheel"
RIM = f"{WHEEL}/rim"
BELT = f"{WHEEL}/belt"
CONTACT = f"{ROOT}/contact"  # frame on the effective plane under the belt centre
PATCH = f"{CONTACT}/patch"
SPRING = f"{CONTACT}/spring"  # the residual spring, contact patch to belt
CONSTRUCTION = f"{ROOT}/construction"
PLANE = f"{CONSTRUCTION}/plane"
SAMPLED_ROAD = f"{CONSTRUCTION}/sampled_road"
BASIC_FUNCTIONS = f"{CONSTRUCTION}/basic_functions"
BASIC_CURVE = f"{CONSTRUCTION}/basic_curve"
FOLLOWER_REAR = f"{CONSTRUCTION}/follower_rear"
FOLLOWER_LINE = f"{FOLLOWER_REAR}/line"  # points relative to the rear follower
FOLLOWER_FRONT = f"{CONSTRUCTION}/follower_front"
FORCES = f"{ROOT}/forces"
FORCE_FZ = f"{FORCES}/fz"  # one arrow node per force, so each can hide on its own
FORCE_FX = f"{FORCES}/fx"
FORCE_FY = f"{FORCES}/fy"
LABEL_STATE = f"{ROOT}/label_state"
# Labels in world coordinates: viser draws a label at its own position, not its parent's.
LABEL_FZ = f"{ROOT}/label_fz"
LABEL_FX = f"{ROOT}/label_fx"
LABEL_FY = f"{ROOT}/label_fy"

# The construction and the force arrows are drawn in a vertical plane just in front of
# the tyre's near (−y) sidewall, where the side-view camera sees them.
OVERLAY_GAP = 0.02  # metres outside the sidewall

PLANE_LIFT = 0.0015  # metres: the effective plane's drawing above its true height

# Arrow length per newton: Fz0 draws as 0.45·R0.
FORCE_ARROW_PER_FZ0 = 0.45

# Fy is drawn when it exceeds this fraction of Fz0 (with a slip angle or camber).
LATERAL_SHOWN = 0.005

# Displacement fields of the rigid ring (manual Table 50) and the residual slip ρrx that
# the view exaggerates: only their dynamic part, relative to the run's start.
BELT_FIELDS = ("rho_bx", "rho_by", "rho_bz", "rho_btheta", "rho_bgamma", "rho_bpsi")
EXAGGERATED_FIELDS = (*BELT_FIELDS, "rho_rx")


@dataclass(frozen=True)
class Pose:
    position: np.ndarray  # (3,)
    wxyz: np.ndarray  # (4,) unit quaternion, scalar first

    def __iter__(self):  # `position, wxyz = pose`
        return iter((self.position, self.wxyz))


def quat_axis(axis: int, angle: float) -> np.ndarray:
    """Quaternion (w, x, y, z) of a rotation by ``angle`` about axis 0, 1 or 2."""
    q = np.zeros(4)
    q[0] = np.cos(angle / 2)
    q[1 + axis] = np.sin(angle / 2)
    return q


def quat_mul(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Hamilton product p·q (apply q first, then p)."""
    w1, x1, y1, z1 = p
    w2, x2, y2, z2 = q
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
                     w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                     w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rotate vector(s) v (…, 3) by the unit quaternion q."""
    w, u = q[0], q[1:]
    v = np.asarray(v, dtype=float)
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


@dataclass(frozen=True)
class ConstructionView:
    """The effective-plane construction at one place, as the view draws it (SI).

    Curves are (n, 2) arrays of (x, z) in road axes.
    """

    basic_functions: tuple[np.ndarray, ...]  # one sampled curve per step near the tyre
    basic_curve: np.ndarray  # the sum of the basic functions over the base height
    followers: np.ndarray  # (2, 2): rear and front follower points
    w: float  # effective height
    beta: float  # effective plane angle, rising ahead > 0
    a: float  # half contact length

    # Not part of the drawing in 3-D, but of the 2-D side view.
    sampled: np.ndarray | None = None  # (n, 2): the zero-order-hold road SWIFT sees
    road: np.ndarray | None = None  # (n, 2): the road as given
    # Each basic function's step, counted along the whole road (its colour's parity);
    # None: counted within this view.
    steps: tuple[int, ...] | None = None

    def step_numbers(self) -> tuple[int, ...]:
        return self.steps if self.steps is not None else tuple(range(len(self.basic_functions)))

    @property
    def centre(self) -> np.ndarray:
        return self.followers.mean(axis=0)

    @classmethod
    def from_construction(cls, c, step_x: np.ndarray | None = None) -> ConstructionView:
        """From ``models.swift.road.Construction`` (``EffectiveRoad.construction_at``);
        ``step_x``: the x of every step of the road (``EffectiveRoad.steps.x``), to
        number the basic functions along the whole road."""
        steps = None
        if step_x is not None and len(step_x):
            xs = np.asarray(step_x, dtype=float)
            steps = tuple(int(np.argmin(np.abs(xs - f.step_x))) for f in c.basic_functions)
        return cls(
            basic_functions=tuple(np.stack([f.x, f.z], -1) for f in c.basic_functions),
            basic_curve=np.stack([c.basic_x, c.basic_z], -1),
            followers=np.array([c.rear, c.front], dtype=float),
            w=float(c.w), beta=float(c.beta), a=float(c.a),
            sampled=np.stack([c.sampled_x, c.sampled_z], -1),
            road=np.stack([c.road_x, c.road_z], -1), steps=steps)


@dataclass(frozen=True)
class Sample:
    """One instant of a run: every data field interpolated, plus the spin angle."""

    t: float
    values: Mapping[str, float]
    spin: float  # rim spin angle θ = ∫Ω dt, radians
    axle_z: float
    # The steady state the run starts in (its first sample) of EXAGGERATED_FIELDS:
    # the view magnifies only the motion about it (see :func:`exaggerated`).
    reference: Mapping[str, float] = field(default_factory=dict)

    def __getitem__(self, key: str) -> float:
        return float(self.values.get(key, 0.0))

    def exaggerated(self, key: str, factor: float) -> float:
        """ρ_ref + factor·(ρ − ρ_ref): the static part true, the dynamic part magnified."""
        ref = float(self.reference.get(key, 0.0))
        return ref + factor * (self[key] - ref)


class Animation:
    """A ``SwiftRun`` prepared for playback: interpolation in time, spin angle, axle height.

    The axle height is the data's ``z_axle`` field; ``axle_z`` gives it where the data
    lack it. The rim angle is the ``theta`` field, else the integral of ``omega``.
    """

    def __init__(self, data: np.ndarray, *, axle_z: float | np.ndarray | None = None):
        self.data = data
        self.t = np.asarray(data["t"], dtype=float)
        if len(self.t) < 2:
            raise ValueError("a run needs at least two samples to animate")
        names = data.dtype.names or ()
        self.fields = tuple(n for n in names if n != "t")
        if "theta" in names:  # the simulation's own rim angle
            self.spin = np.asarray(data["theta"], dtype=float)
        else:  # trapezoidal integral of Ω, consistent with linear interpolation of Ω
            omega = np.asarray(data["omega"], dtype=float)
            self.spin = np.concatenate([[0.0], np.cumsum(0.5 * (omega[1:] + omega[:-1])
                                                         * np.diff(self.t))])
        axle_field = next((n for n in ("z_axle", "z") if n in names), None)
        if axle_field is not None:
            self.axle_z = np.asarray(data[axle_field], dtype=float)
        elif axle_z is not None:
            self.axle_z = np.broadcast_to(np.asarray(axle_z, dtype=float), self.t.shape)
        else:
            raise ValueError("the run has no axle height: pass axle_z")
        # The run starts in steady state (models.swift.simulate): its first sample.
        self.reference = {name: float(data[name][0]) for name in EXAGGERATED_FIELDS
                          if name in names}

    @property
    def duration(self) -> float:
        return float(self.t[-1] - self.t[0])

    @property
    def x(self) -> np.ndarray:
        return np.asarray(self.data["x"], dtype=float)

    def time_at_distance(self, x: float) -> float:
        """The time at which the wheel centre passes x (x grows with t)."""
        return float(np.interp(x, self.x, self.t))

    def sample(self, t: float) -> Sample:
        t = float(np.clip(t, self.t[0], self.t[-1]))
        values = {name: float(np.interp(t, self.t, self.data[name])) for name in self.fields}
        return Sample(t=t, values=values, spin=float(np.interp(t, self.t, self.spin)),
                      axle_z=float(np.interp(t, self.t, self.axle_z)),
                      reference=self.reference)


@dataclass
class FrameState:
    """Everything that changes from frame to frame."""

    poses: dict[str, Pose] = field(default_factory=dict)
    # Points are in the frame of the node's parent (see frame_state).
    segments: dict[str, np.ndarray] = field(default_factory=dict)  # name → (N, 2, 3)
    arrows: dict[str, np.ndarray] = field(default_factory=dict)  # name → (2, 3) tail, tip
    labels: dict[str, tuple[str, np.ndarray]] = field(default_factory=dict)  # text, pos


FZ_COLOR = (40, 110, 230)
FX_COLOR = (220, 40, 40)
FY_COLOR = (30, 160, 60)


def belt_pose(sample: Sample, exaggeration: float) -> Pose:
    """The belt (rigid ring) relative to the wheel frame at the axle.

    Translations ρbx, ρby, ρbz and rotations ρbθ, ρbγ, ρbψ are drawn with their part
    at the run's start (the static deflection) true and their change since then
    ``exaggeration`` times its size, so a magnified view neither lifts the tyre off a
    level road nor pushes the rim through it; the spin angle θ is not exaggerated.
    """
    def e(key: str) -> float:
        return sample.exaggerated(key, exaggeration)

    offset = np.array([e("rho_bx"), e("rho_by"), e("rho_bz")])
    q = quat_mul(quat_axis(2, e("rho_bpsi")),
                 quat_mul(quat_axis(0, e("rho_bgamma")),
                          quat_axis(1, sample.spin + e("rho_btheta"))))
    return Pose(offset, q)


def _at_overlay(xz: np.ndarray, y: float) -> np.ndarray:
    xz = np.asarray(xz, dtype=float)
    return np.stack([xz[..., 0], np.full(xz.shape[:-1], y), xz[..., 1]], axis=-1)


def _polyline(points: np.ndarray) -> np.ndarray:
    return np.stack([points[:-1], points[1:]], axis=1)


def spring_points(length: float, *, y: float, coils: int = 5, amplitude: float = 0.01,
                  lead: float = 0.0, lean: float = 0.0) -> np.ndarray:
    """A spring up the local z axis at y: a straight ``lead`` from 0, then a zigzag
    ``length`` long swinging along x; the top is moved ``lean`` along x (a sheared spring:
    x grows in proportion to z)."""
    n = 2 * coils + 1
    s = np.concatenate([[0.0], 0.1 + 0.8 * np.linspace(0.0, 1.0, n), [1.0]])
    swing = np.concatenate([[0.0], amplitude * np.where(np.arange(n) % 2 == 0, 1.0, -1.0),
                            [0.0]])  # straight lead-ins at both ends, as a drawn spring has
    z = np.concatenate([[0.0], lead + s * length]) if lead > 0.0 else s * length
    x = np.concatenate([[0.0], swing]) if lead > 0.0 else swing
    top = float(z[-1])
    if top > 0.0:
        x = x + lean * z / top
    return np.stack([x, np.full(z.shape, y), z], axis=-1)


IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])

# Shortest drawn coil length [m]: fully compressed coils still read as a spring.
SPRING_MIN_COILS = 0.004


def residual_spring(gap: float, rho_rz: float, dims: TyreDimensions) -> tuple[float, float]:
    """(coil length, straight lead) of the drawn residual vertical spring across ``gap``,
    the drawn distance from the patch up to the ring.

    The coils show the spring as simulated: its free length is the drawn tread band
    (unloaded radius − ring radius) and it is shortened by the residual deflection ρ_rz
    true to scale — ρ_rz is most of the tyre's deflection (≈ 19 mm of 22 at FNOMIN
    standstill), so exaggerated it would not fit the band. A straight lead below the coils
    takes up the rest of the gap: what the exaggerated belt offset adds to the drawing.
    """
    free = dims.unloaded_radius - dims.ring_radius
    coils = min(max(free - rho_rz, SPRING_MIN_COILS), gap)
    return coils, gap - coils


def basic_segments(construction: ConstructionView, y: float
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The construction's road-fixed curves as line segments in the overlay plane:
    (basic-function segments, the step number of each segment, basic-curve segments,
    sampled-road segments).

    They depend on the road only, not on the wheel's position: the view draws them once
    per run, for the whole stretch (:meth:`explorer.scene.runs.Prepared.overview`).
    """
    bfs, numbers = [], []
    for curve, step in zip(construction.basic_functions, construction.step_numbers(),
                           strict=True):
        if len(curve) >= 2:
            bfs.append(_polyline(_at_overlay(curve, y)))
            numbers.append(np.full(len(curve) - 1, step))
    sampled = construction.sampled
    sampled_segments = (_polyline(_at_overlay(sampled, y)) if sampled is not None
                        and len(sampled) >= 2 else np.zeros((0, 2, 3)))
    return (np.concatenate(bfs) if bfs else np.zeros((0, 2, 3)),
            np.concatenate(numbers) if numbers else np.zeros(0, dtype=int),
            _polyline(_at_overlay(construction.basic_curve, y)), sampled_segments)


def wheel_orientation(slip_angle: float, camber: float) -> np.ndarray:
    """The wheel plane in road axes: yawed by −α (a positive slip angle, with Fy < 0,
    heads the wheel to the right of its path) and inclined by γ about x (positive γ,
    also giving Fy < 0, leans the top to the right), as the MF sign conventions imply."""
    return quat_mul(quat_axis(2, -slip_angle), quat_axis(0, camber))


def frame_state(sample: Sample, construction: ConstructionView, dims: TyreDimensions, *,
                exaggeration: float, fz0: float, slip_angle: float = 0.0,
                camber: float = 0.0) -> FrameState:
    """Poses, curves, arrows and labels of the SWIFT view at one instant.

    Everything that moves with the wheel is a node *pose*; line and arrow points are in
    the local frame of a posed node (spring: the contact frame; follower line: the rear
    follower; arrows and their labels: the force origin), so that a browser which
    applies poses a frame before geometry still draws them in the right place.
    """
    state = FrameState()
    y_overlay = -(dims.width / 2 + OVERLAY_GAP)

    # Wheel at the axle; rim turned by the spin angle; belt offset and turned further.
    centre = np.array([sample["x"], 0.0, sample.axle_z])
    state.poses[WHEEL] = Pose(centre, wheel_orientation(slip_angle, camber))
    state.poses[RIM] = Pose(np.zeros(3), quat_axis(1, sample.spin))
    belt = belt_pose(sample, exaggeration)  # in the wheel's axes
    state.poses[BELT] = belt
    belt_centre = centre + rotate(state.poses[WHEEL].wxyz, belt.position)

    # The effective plane: through the follower line's midpoint at height w, angle β.
    beta = construction.beta
    normal = np.array([-np.sin(beta), 0.0, np.cos(beta)])
    plane_q = quat_axis(1, -beta)  # turns +x onto the rising tangent, +z onto the normal
    x_mid = float(construction.centre[0])
    on_plane = np.array([x_mid, 0.0, construction.w])
    # Drawn a hair above the road, so that on level road it is not hidden in it.
    state.poses[PLANE] = Pose(on_plane + PLANE_LIFT * normal, plane_q)

    # Contact patch on the effective plane, under the belt centre and moved along the plane
    # by the residual longitudinal deflection ρrx (exaggerated like the belt).
    foot = belt_centre - float(np.dot(belt_centre - on_plane, normal)) * normal
    foot[1] = 0.0
    tangent = np.array([np.cos(beta), 0.0, np.sin(beta)])
    shift = sample.exaggerated("rho_rx", exaggeration)
    patch = foot + shift * tangent
    state.poses[CONTACT] = Pose(patch, plane_q)

    # Residual spring (contact frame: x along the plane, z along its normal), drawn in
    # front of the tyre, from the patch up to the ring's bottom under the belt centre.
    gap = max(float(np.dot(belt_centre - dims.ring_radius * normal - foot, normal)),
              SPRING_MIN_COILS)
    coils, lead = residual_spring(gap, sample["rho_rz"], dims)
    state.segments[SPRING] = _polyline(spring_points(coils, y=y_overlay, lead=lead,
                                                     lean=-shift))

    # The two follower points and the line between them.
    followers = _at_overlay(construction.followers, y_overlay)
    state.poses[FOLLOWER_REAR] = Pose(followers[0], IDENTITY.copy())
    state.poses[FOLLOWER_FRONT] = Pose(followers[1], IDENTITY.copy())
    state.segments[FOLLOWER_LINE] = np.stack([np.zeros(3), followers[1] - followers[0]])[None]

    # Forces on the tyre at the contact patch, in road axes.
    scale = FORCE_ARROW_PER_FZ0 * dims.unloaded_radius / fz0
    origin = patch.copy()
    origin[1] = y_overlay - 0.01
    state.poses[FORCES] = Pose(origin, IDENTITY.copy())
    forces = [("Fz", 2, sample["Fz"], FORCE_FZ, LABEL_FZ),
              ("Fx", 0, sample["Fx"], FORCE_FX, LABEL_FX)]
    if abs(sample["Fy"]) > LATERAL_SHOWN * fz0:  # lateral force only when there is one
        forces.append(("Fy", 1, sample["Fy"], FORCE_FY, LABEL_FY))
    for name, axis, value, node, label in forces:
        tip = np.zeros(3)
        tip[axis] = scale * value
        if abs(scale * value) > 1e-3:  # shorter than its own head: label only
            state.arrows[node] = np.stack([np.zeros(3), tip])
        state.labels[label] = (f"{name} {value / 1000:+.2f} kN", origin + tip)

    # w and β by the effective plane, just ahead of the front follower and above it.
    text = f"w = {construction.w * 1000:.1f} mm   β = {np.degrees(beta):+.1f}°"
    front = followers[1]
    state.labels[LABEL_STATE] = (text, np.array([front[0] + 0.02, y_overlay,
                                                 front[2] + 0.035]))
    return state
