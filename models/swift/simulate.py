"""The SWIFT-Tyre cleat-test rig: ``simulate(tyre, road, speed=...) -> SwiftRun``.

The wheel centre moves forward at constant speed V, at a constant axle height or pressed
down with a constant load through a soft suspension; the rim spins freely (with a settable
wheel inertia and an optional drive/brake torque) or is driven at constant spin; a slip
angle and camber can be set. The run starts from the steady state at its first position
(no start-up transient) and is recorded at a fixed output rate.

Defaults (issue 5): the axle height that gives FNOMIN in steady free rolling on the road
level under the start, free rolling, ROAD_INCREMENT from the file (0.01 m for a road with
features shorter than twice it, :func:`models.swift.road.choose_increment`), USE_MODE
from the file (it must be a rigid-ring mode, 21–24 or their mirrored negatives).

``SwiftRun.notes`` says what the user should know about the run, one line each: the road
increment when it is not the file's, contact lost (with the time spans), every guard of
:mod:`models.swift.guards` that acted (with its spans), a start that is not steady, the
default height not carrying FNOMIN (e.g. with the rim driven at another spin), inputs
ignored.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from models.errors import TyreFileError
from models.files import atomic_open
from models.swift import guards
from models.swift.contact import half_contact_length_scalar
from models.swift.integrate import Integrator, long_step_ticks, steady_state, step_size
from models.swift.model import INDEX, OUTPUTS, STATES, UNFILTERED_BANDWIDTH, Rig, SwiftModel
from models.swift.parameters import SwiftParameters
from models.swift.road import EffectiveRoad, choose_increment
from models.swift.slip import SlipForces
from models.swift.vertical import free_radius, load_factor, overall_deflection

# The fields of SwiftRun.data: the contract with the 3-D view (ARCHITECTURE.md) first,
# then extras. All SI (m, rad, N, N·m, rad/s, s).
FIELDS = (
    "t", "x", "road_z", "w", "beta", "Fz", "Fx", "Fy", "My", "Mz", "omega",
    "rho_bx", "rho_bz", "rho_btheta", "rho_by", "rho_bgamma", "rho_bpsi", "a",
    # extras
    "theta", "omega_belt", "kappa", "alpha", "Fn", "Fx_contact", "Mx",
    "Fx_axle", "Fy_axle", "Fz_axle", "My_axle", "Re", "Rl", "z_axle",
    "rho_rx", "rho_ry", "rho_rpsi", "rho_rz",
)  # fmt: skip
FIELD_DOC = {
    "t": "time [s]",
    "x": "axle position along the road [m]",
    "road_z": "road height under the axle, as given [m]",
    "w": "effective road height (two-point follower) [m]",
    "beta": "effective plane angle, rising ahead > 0 [rad]",
    "Fz": "vertical contact force in road axes [N]",
    "Fx": "longitudinal contact force in road axes (slip force and tilted normal force) [N]",
    "Fy": "lateral slip force [N]",
    "My": "rolling resistance moment (MF) [N·m]",
    "Mz": "aligning moment (MF) [N·m]",
    "omega": "rim spin [rad/s]",
    "rho_bx": "belt longitudinal displacement relative to the rim [m]",
    "rho_bz": "belt vertical displacement relative to the rim (up > 0) [m]",
    "rho_btheta": "belt wind-up relative to the rim [rad]",
    "rho_by": "belt lateral displacement [m]",
    "rho_bgamma": "belt camber [rad]",
    "rho_bpsi": "belt yaw [rad]",
    "a": "half contact length (231) at the normal force, FLT_A-filtered [m]",
    "theta": "rim rotation angle [rad]",
    "omega_belt": "belt spin Ω + dρbθ/dt [rad/s]",
    "kappa": "transient longitudinal slip of the contact patch (234) [-]",
    "alpha": "transient slip angle of the contact patch [rad]",
    "Fn": "normal force on the effective plane, bottoming included [N]",
    "Fx_contact": "longitudinal slip force in the effective plane (MF) [N]",
    "Mx": "overturning moment (MF) [N·m]",
    "Fx_axle": "longitudinal force of the belt on the rim (211) [N]",
    "Fy_axle": "lateral force of the belt on the rim (214) [N]",
    "Fz_axle": "vertical force of the belt (and bottoming) on the rim [N]",
    "My_axle": "wind-up torque of the belt on the rim (213) [N·m]",
    "Re": "effective rolling radius (222) [m]",
    "Rl": "loaded radius: axle to the effective plane [m]",
    "z_axle": "axle height [m]",
    "rho_rx": "residual longitudinal deflection (228) [m]",
    "rho_ry": "residual lateral deflection (229) [m]",
    "rho_rpsi": "residual yaw deflection (230) [rad]",
    "rho_rz": "residual vertical deflection [m]",
}
RIGID_RING_MODES = (21, 22, 23, 24)
OUTPUT_RATE = 1000.0  # [Hz]
GRID_DX = 0.5e-3  # spacing of the tabulated basic curve [m]
DEFAULT_WHEEL_INERTIA = 0.8  # rim, hub and brake of a car wheel [kg·m²] (ours)


@dataclass(frozen=True)
class SwiftRun:
    """One simulated run: ``data`` is a structured array with the fields :data:`FIELDS`.

    ``initial_state`` is the model state at t = 0 (order :data:`models.swift.model.STATES`),
    ``stats`` the step, step count, long steps, slip-force refreshes, Jacobian updates,
    ``start_residual`` (the largest scaled derivative left at the start: ≈ 0 means the run
    started in steady state) and wall time; ``notes`` what the user should know about
    this run (inputs adjusted or ignored, contact lost, guards that acted, with the time
    spans), one sentence each; ``guard_masks`` per output sample the bits of the guards
    (:data:`models.swift.guards.REPORTED`) that acted since the sample before.
    """

    data: np.ndarray
    tyre_name: str
    road_name: str
    speed: float
    use_mode: int
    rig: Rig
    increment: float
    initial_state: np.ndarray = field(default_factory=lambda: np.zeros(len(STATES)))
    stats: dict = field(default_factory=dict)
    notes: tuple[str, ...] = ()
    guard_masks: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))

    def __getitem__(self, name: str) -> np.ndarray:
        return self.data[name]

    def __len__(self) -> int:
        return int(self.data.size)

    @property
    def fields(self) -> tuple[str, ...]:
        return tuple(self.data.dtype.names or ())

    @property
    def mode(self) -> str:
        """'height' or 'load' (how the axle is held)."""
        return self.rig.axle

    def to_csv(self, path: str | Path) -> None:
        """Write the run as CSV: a ``# key: value`` metadata block, a header, the rows."""
        lines = [
            f"# tyre: {self.tyre_name}",
            f"# road: {self.road_name}",
            f"# speed: {self.speed:g} m/s",
            f"# use_mode: {self.use_mode}",
            f"# axle: {self.rig.axle} (height {self.rig.height:.6g} m, load {self.rig.load:g} N)",
            f"# spin: {self.rig.spin}",
            f"# road_increment: {self.increment:g} m",
            *(f"# note: {note}" for note in self.notes),
        ]
        table = np.column_stack([self.data[name] for name in self.fields])
        with atomic_open(path, newline=None) as out:  # never a half-written file
            out.write("\n".join(lines) + "\n")
            np.savetxt(out, table, delimiter=",", header=",".join(self.fields),
                       comments="", fmt="%.9g")


def rigid_ring_mode(use_mode: int) -> tuple[int, bool, bool]:
    """(steady MF mode with sign, in-plane slip on, out-of-plane on) for USE_MODE 21–24."""
    mode = int(use_mode)
    base = abs(mode)
    if base not in RIGID_RING_MODES:
        raise ValueError(
            f"USE_MODE {mode} has no rigid ring; the SWIFT rig runs USE_MODE 21–24 "
            "(or their mirrored negatives)")
    mf = base - 20
    sign = -1 if mode < 0 else 1
    return sign * mf, mf in (1, 3, 4), mf in (2, 3, 4)


def simulate(
    tyre,
    road,
    *,
    speed: float,
    duration: float = 1.0,
    height: float | None = None,
    load: float | None = None,
    x0: float = 0.0,
    increment: float | None = None,
    use_mode: int | None = None,
    slip_angle: float = 0.0,
    camber: float = 0.0,
    spin: str = "free",
    omega: float | None = None,
    wheel_inertia: float = DEFAULT_WHEEL_INERTIA,
    drive_torque: float = 0.0,
    axle_mass: float = 30.0,
    suspension_stiffness: float = 20000.0,
    suspension_damping: float = 1500.0,
    output_rate: float = OUTPUT_RATE,
    track: str = "left",
    params: SwiftParameters | None = None,
) -> SwiftRun:
    """Roll ``tyre`` (a SWIFT :class:`models.Tyre`) over ``road`` and record the run.

    ``height`` [m] holds the axle at that height; ``load`` [N] presses it down with that
    static load through the soft suspension (``axle_mass``, ``suspension_*``); neither:
    the height giving FNOMIN in steady free rolling. ``spin`` is "free" (inertia
    I_AY·I0 + ``wheel_inertia``, ``drive_torque`` > 0 drives) or "driven" (Ω held at
    ``omega``, default the free-rolling spin). ``slip_angle``, ``camber`` in rad.
    ``params`` replaces the parameters derived from the tyre (e.g. ``.undamped()``).
    ``increment`` [m] samples the road; None: :func:`models.swift.road.choose_increment`
    (the file's ROAD_INCREMENT, or 0.01 m for short features, said in the notes).
    """
    started = time.perf_counter()
    if height is not None and load is not None:
        raise ValueError("give either height= or load=, not both")
    if not (math.isfinite(speed) and speed >= 0.0):
        raise ValueError(f"speed must be ≥ 0 m/s, not {speed}")
    if not duration > 0.0:
        raise ValueError(f"duration must be positive, not {duration}")
    if not math.isfinite(duration):
        raise ValueError(f"duration must be finite, not {duration}")
    if spin not in ("free", "driven"):
        raise ValueError(f"spin must be 'free' or 'driven', not {spin!r}")
    if omega is not None and spin != "driven":
        raise ValueError("omega= sets the spin of a driven rim: pass spin='driven' too")
    p = params or SwiftParameters.from_params(tyre)
    mode = tyre.use_mode if use_mode is None else int(use_mode)
    try:
        mf_mode, in_plane, out_of_plane = rigid_ring_mode(mode)
    except ValueError as err:
        raise TyreFileError(str(err), file=p.source, key="USE_MODE") from None

    if load is not None and not (math.isfinite(load) and load > 0.0):
        raise ValueError(f"load must be a positive force [N], not {load}")
    if height is not None and not math.isfinite(height):
        raise ValueError(f"height must be a finite axle height [m], not {height}")
    if not (math.isfinite(wheel_inertia) and wheel_inertia >= 0.0):
        raise ValueError(f"wheel inertia must be ≥ 0 kg·m², not {wheel_inertia}")

    x_end = x0 + speed * duration
    margin = 2.0 * p.R0 + 0.5
    sampling = choose_increment(road, p, increment, track=track)
    road_in = EffectiveRoad(road, p, sampling.increment, track=track,
                            x_range=(x0 - margin, x_end + margin))
    grid = road_in.grid(x0 - margin, x_end + margin, GRID_DX)
    w0 = grid.follower(x0, 0.0)[0]  # road level under the start
    if height is not None and not height > w0:
        raise ValueError(f"height {height:g} m puts the axle at or below the road (level "
                         f"{w0:g} m under the start): give the axle height above the road")

    rig = Rig(speed=speed, x0=x0, slip_angle=slip_angle, camber=camber,
              axle="load" if load is not None else "height",
              height=_height_guess(p, w0, speed, load or p.Fz0) if height is None else height,
              load=p.Fz0 if load is None else float(load), axle_mass=axle_mass,
              suspension_stiffness=suspension_stiffness,
              suspension_damping=suspension_damping, spin="free",
              wheel_inertia=wheel_inertia, drive_torque=drive_torque,
              in_plane=in_plane, out_of_plane=out_of_plane)

    def build(r: Rig) -> SwiftModel:
        slip = SlipForces(tyre, mf_mode, camber, r.Vx, p.q_amin)
        return SwiftModel(p, r, grid, slip)

    # 1. the steady state at the start. Without a height, find the one that carries the
    #    load (FNOMIN by default) in steady free rolling: solve with the axle pressed down
    #    by exactly that load (no spring), then hold it there (or hang the spring there).
    if height is None:
        solve_rig = replace(rig, axle="load", spin="free", suspension_stiffness=0.0)
        model = build(solve_rig)
        y = steady_state(model, _initial_guess(model, w0))
        rig = replace(rig, height=solve_rig.height + y[INDEX["z_axle"]])
        y[INDEX["z_axle"]] = y[INDEX["v_axle"]] = 0.0
    else:
        model = build(rig)
        y = steady_state(model, _initial_guess(model, w0))
    # 2. the rig as asked (spin held, if so) from there
    if spin == "driven":
        rig = replace(rig, spin="driven")
        if omega is not None:
            y[INDEX["omega"]] = float(omega)
    if rig != model.rig:
        model = build(rig)
        y = steady_state(model, y)

    n_out = max(round(duration * output_rate), 1) + 1
    interval = 1.0 / output_rate
    h = step_size(speed, interval)
    every = round(interval / h)
    integrator = Integrator(model, h, coarse=long_step_ticks(h, every))
    y0 = y.copy()
    t, states, outputs = integrator.run(y, 0.0, n_out, every)
    data = _pack(t, states, outputs, rig, road, track)
    stats = {
        "step": h, "steps": integrator.steps, "long_steps": integrator.long_steps,
        "rejected_steps": integrator.rejected, "single_stage_steps": integrator.single_stage,
        "slip_refreshes": model.slip.refreshes,
        "jacobian_updates": integrator.jacobian_updates,
        "start_residual": model.steady_residual,
        "wall_time": time.perf_counter() - started,
    }
    notes = [sampling.note] if sampling.note else []
    notes += road_in.notes
    if p.flt_a <= 0.0:
        notes.append("FLT_A ≤ 0 (no contact length filter): a lag of "
                     f"{UNFILTERED_BANDWIDTH:g} rad/s stands in for the algebraic loop "
                     "a → λ_imp → w → Fz → a")
    if p.road_direction < 0.0:
        notes.append("ROAD_DIRECTION < 0 is ignored: the rig always drives toward +x")
    if model.steady_residual > 1e-6:
        notes.append("no exact steady state under the start position: the run starts "
                     "with a transient")
    if height is None and abs(float(data["Fn"][0]) - rig.load) > 1e-3 * rig.load:
        why = " with the rim driven at the spin asked" if spin == "driven" else ""
        notes.append(f"the default axle height (the one carrying FNOMIN = {rig.load:g} N in "
                     f"steady free rolling) carries {data['Fn'][0]:.0f} N at the start of "
                     f"this run{why}")
    lost = outputs[:, OUTPUTS.index("Fn")] <= 0.0
    if lost.any():
        notes.append("the tyre lost contact with the road at "
                     + guards.spans(t, data["x"], lost, interval))
    notes += guards.notes(t, data["x"], integrator.guard_masks, interval)
    return SwiftRun(data=data, tyre_name=p.source or "tyre",
                    road_name=getattr(road, "name", "road"), speed=float(speed),
                    use_mode=mode, rig=rig, increment=road_in.increment,
                    initial_state=y0, stats=stats, notes=tuple(notes),
                    guard_masks=integrator.guard_masks)


def make_model(tyre, road, rig: Rig, *, params: SwiftParameters | None = None,
               increment: float | None = None, duration: float = 1.0,
               use_mode: int | None = None, track: str = "left") -> SwiftModel:
    """The bare model of ``tyre`` on ``rig`` over ``road`` (for linearisation and tests).

    Its ``rhs(t, y)`` is the right-hand side over :data:`models.swift.model.STATES`.
    """
    p = params or SwiftParameters.from_params(tyre)
    mode = tyre.use_mode if use_mode is None else int(use_mode)
    mf_mode, in_plane, out_of_plane = rigid_ring_mode(mode)
    rig = replace(rig, in_plane=in_plane, out_of_plane=out_of_plane)
    margin = 2.0 * p.R0 + 0.5
    x_end = rig.x0 + rig.speed * duration
    road_in = EffectiveRoad(road, p, increment, track=track,
                            x_range=(rig.x0 - margin, x_end + margin))
    grid = road_in.grid(rig.x0 - margin, x_end + margin, GRID_DX)
    return SwiftModel(p, rig, grid, SlipForces(tyre, mf_mode, rig.camber, rig.Vx, p.q_amin))


def _height_guess(p: SwiftParameters, w0: float, speed: float, load: float) -> float:
    """Axle height for ``load`` from (220) and the belt spring, before the exact solve."""
    Om = speed / p.R0
    s = load_factor(Om, 0.0, 0.0, p)
    return w0 + free_radius(Om, p) - overall_deflection(load, s, p)


def _initial_guess(model: SwiftModel, w0: float) -> np.ndarray:
    p, rig = model.p, model.rig
    y = np.zeros(len(STATES))
    Om = rig.Vx / p.R0
    R_om = free_radius(Om, p)
    deflection = R_om - (rig.height - w0)
    load = rig.load if rig.axle == "load" else max(
        load_factor(Om, 0.0, 0.0, p) * p.Fz0 * deflection / p.R0 * p.q_fz1, 0.0)
    y[INDEX["omega"]] = rig.Vx / max(R_om - 0.3 * max(deflection, 0.0), 0.5 * p.R0)
    y[INDEX["rho_bz"]] = y[INDEX["rho_bq"]] = (load + p.F_grv) / p.c_bx0
    y[INDEX["a"]] = half_contact_length_scalar(load, p.R0, p.Fz0, p.q_a1, p.q_a2)
    return y


def _pack(t, states, outputs, rig: Rig, road, track: str) -> np.ndarray:
    data = np.zeros(t.size, dtype=[(name, float) for name in FIELDS])
    data["t"] = t
    data["x"] = rig.x0 + rig.speed * t
    data["road_z"] = road.height(data["x"], track)
    for name in ("w", "beta", "Fz", "Fx", "Fy", "My", "Mz", "Mx", "Fn", "Fx_axle", "Fy_axle",
                 "Fz_axle", "My_axle", "Re", "Rl", "kappa", "alpha", "rho_rz", "omega_belt"):
        data[name] = outputs[:, OUTPUTS.index(name)]
    data["Fx_contact"] = outputs[:, OUTPUTS.index("Fx_contact")]
    for name in ("theta", "omega", "rho_bx", "rho_bz", "rho_btheta", "rho_by", "rho_bgamma",
                 "rho_bpsi", "a", "rho_rx", "rho_ry", "rho_rpsi"):
        data[name] = states[:, INDEX[name]]
    data["z_axle"] = rig.height + states[:, INDEX["z_axle"]]
    return data
