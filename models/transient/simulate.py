"""Time simulation of the transient Magic Formula (USE_MODE 11–14, both models).

Given time histories of V_x, the slip (κ or V_sx, α or V_sy), γ and F_z, the tyre's
deformations u, v follow the relaxation equations in slip speeds (86)–(87) / (187)–(188),
which start from standstill; the deformation slips κ' (90)/(191) and α' (91)/(192) then
replace κ and α in the steady-state model (92)–(94) / (193)–(195), and the gyroscopic
couple (95)–(98) / (196)–(198) is added to M_z.

The equations are linear in u, v for given inputs and σ depends on F_z and γ only, so the
work is: σ on the whole grid (one steady-state call), u and v on the whole grid at once
(models.transient.integrate), then the forces on the whole grid (one more call).
"""

from __future__ import annotations

import csv
import io
import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from models.files import atomic_open
from models.magic import sgn
from models.result import MFResult
from models.transient.integrate import solve_recurrence, step_coefficients
from models.transient.relaxation import gyroscopic_couple, relaxation_lengths
from models.transient.signals import Signal, sample
from models.use_mode import OUTPUT_MASK, parse_use_mode

Array = np.ndarray

# CSV columns, in order: time, the inputs, the outputs, the states (SI, radians).
CSV_COLUMNS = (
    "t", "Vx", "Vsx", "Vsy", "kappa", "alpha", "gamma", "Fz",
    "Fx", "Fy", "Mz", "Mx", "My",
    "u", "v", "kappa_prime", "alpha_prime", "sigma_kappa", "sigma_alpha", "Mz_gyr",
)  # fmt: skip


@dataclass(frozen=True, eq=False)
class TransientRun:
    """A simulated time history; every array has the shape of ``t`` (time along axis 0).

    Inputs (values at each instant): ``Vx, Vsx, Vsy, kappa, alpha, gamma, Fz`` (``kappa``
    and ``alpha`` as given, or from the slip speeds by (9), (10) when those were); states
    ``u, v`` [m]; deformation slips ``kappa_prime, alpha_prime``; relaxation lengths
    ``sigma_kappa, sigma_alpha`` [m]; outputs ``Fx, Fy, Mz, Mx, My`` (Mz including
    ``Mz_gyr``). ``result`` is the steady-state model at (κ', α') with every intermediate.
    """

    t: Array
    Vx: Array
    Vsx: Array
    Vsy: Array
    kappa: Array
    alpha: Array
    gamma: Array
    Fz: Array
    u: Array
    v: Array
    kappa_prime: Array
    alpha_prime: Array
    sigma_kappa: Array
    sigma_alpha: Array
    Fx: Array
    Fy: Array
    Mz: Array
    Mx: Array
    My: Array
    Mz_gyr: Array
    result: MFResult = field(repr=False)
    tyre: Any = field(repr=False)
    use_mode: int = 14
    limits: bool = True
    notes: tuple[str, ...] = ()
    p: float | None = None  # inflation pressure (Pa; None: INFLPRES or no pressure model)

    def columns(self) -> dict[str, Array]:
        """The CSV columns (:data:`CSV_COLUMNS`) as full arrays."""
        return {name: np.broadcast_to(getattr(self, name), self.t.shape) for name in CSV_COLUMNS}

    def steady(self) -> MFResult:
        """The steady-state model at the same slip speeds: what the transient one tends to
        (at standstill no slip speed, so no slip, whatever slip angle was given)."""
        moving = np.abs(self.Vx) > 0.0
        kappa = np.where(moving, -self.Vsx / np.where(moving, self.Vx, 1.0), 0.0)  # (9)
        alpha = np.arctan2(self.Vsy, np.abs(self.Vx))  # (10)
        return self.tyre.evaluate(
            self.Fz, kappa, alpha, self.gamma, self.Vx,
            use_mode=self.use_mode, limits=self.limits, **pressure_input(self.p),
        )  # fmt: skip

    def to_csv(self, target: str | os.PathLike[str] | io.TextIOBase) -> None:
        """Write the columns as CSV with a header row (SI units, radians)."""
        if self.t.ndim != 1:
            raise ValueError("only a single time history (1-D) can be written as CSV")
        cols = self.columns()
        rows = np.column_stack([cols[name] for name in CSV_COLUMNS])
        if isinstance(target, io.TextIOBase):
            _write(target, rows)
        else:
            with atomic_open(target) as handle:  # never a half-written file
                _write(handle, rows)


def _write(handle, rows: Array) -> None:
    writer = csv.writer(handle, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)
    writer.writerows([f"{x:.10g}" for x in row] for row in rows + 0.0)  # + 0.0: no "-0"


def transient_use_mode(use_mode: int) -> int:
    """The transient USE_MODE 1x of a file's USE_MODE (4 → 14, 24 → 14, −2 → −12)."""
    mode = parse_use_mode(use_mode)
    value = 10 + mode.mode if mode.mode else 0
    return -value if mode.mirrored else value


def run_use_mode(tyre, use_mode: int | None) -> int:
    """``use_mode``, or the tyre's USE_MODE as its model reads it (MF 6.x: 124 → 4)."""
    if use_mode is not None:
        return use_mode
    steady = tyre.spec.steady_use_mode(tyre.use_mode)
    if abs(steady) > 4:
        raise ValueError(f"USE_MODE {tyre.use_mode}: a transient run has no turn slip; "
                         "give a use_mode of 11–14")
    return steady


def time_grid(duration: float, dt: float, start: float = 0.0) -> Array:
    """``start, start + dt, …, start + duration`` (the end included, dt adjusted to fit)."""
    if not (duration > 0.0 and dt > 0.0):
        raise ValueError("duration and dt must be positive")
    steps = max(1, int(np.ceil(duration / dt - 1e-9)))
    return start + np.linspace(0.0, duration, steps + 1)


def pressure_input(p: float | None) -> dict[str, Any]:
    """The ``p=`` keyword of ``tyre.evaluate`` when a pressure is given (a model without
    pressure refuses one, so none is passed for None)."""
    return {} if p is None else {"p": float(p)}


def simulate(
    tyre,
    t,
    *,
    Vx: Signal,
    kappa: Signal | None = None,
    Vsx: Signal | None = None,
    alpha: Signal | None = None,
    Vsy: Signal | None = None,
    gamma: Signal = 0.0,
    Fz: Signal | None = None,
    use_mode: int | None = None,
    limits: bool = True,
    initial: str = "rest",
    p: float | None = None,
) -> TransientRun:
    """Integrate u, v over the grid ``t`` and return forces and moments over time.

    Each input is a number, an array of the grid's shape, or a function of time
    (models.transient.signals: Step, Sine, Ramp, Sampled, or any callable). Give the
    longitudinal slip as ``kappa`` (V_sx = −κ·V_x, (9)) or ``Vsx``, the lateral one as
    ``alpha`` (V_sy = |V_x|·tan α, (10)) or ``Vsy``; missing slip is zero, ``Fz`` defaults
    to FNOMIN. ``use_mode``: the file's USE_MODE made transient (4 → 14) when None.
    ``p``: the inflation pressure (Pa) of a model that takes it (None: the file's INFLPRES).
    ``initial``: "rest" (u = v = 0, undeformed) or "steady" (the steady deformation of
    the first instant).
    """
    t = np.asarray(t, dtype=float)
    if t.ndim not in (1, 2) or t.shape[0] < 2 or not np.all(np.diff(t, axis=0) > 0):
        raise ValueError("t must be a strictly increasing time grid with at least 2 points")
    if kappa is not None and Vsx is not None:
        raise ValueError("give the longitudinal slip as kappa or as Vsx, not both")
    if alpha is not None and Vsy is not None:
        raise ValueError("give the lateral slip as alpha or as Vsy, not both")
    if initial not in ("rest", "steady"):
        raise ValueError("initial must be 'rest' or 'steady'")
    file_mode = tyre.use_mode if use_mode is None else None
    mode_value = transient_use_mode(run_use_mode(tyre, use_mode))
    mode = parse_use_mode(mode_value)
    steady_mode = mode.value  # the steady-state part, sign kept (14 → 4)
    notes: list[str] = []
    if file_mode is not None and 20 <= abs(file_mode) < 30:  # Table 18's rigid-ring digit
        notes.append("SWIFT USE_MODE 2x simulated without the rigid ring (as 1x)")

    # -- the inputs at every node: right limits (the instant itself) and left limits
    Vx_r, Vx_l = sample(Vx, t, "Vx")
    Fz_in = tyre.params["FNOMIN"] if Fz is None else Fz
    Fz_r, Fz_l = sample(Fz_in, t, "Fz")
    gamma_r, gamma_l = sample(gamma, t, "gamma")
    # The slips reported with the run are the ones given (at standstill a slip angle
    # gives no slip speed, but it is still the input); from slip speeds, (9) and (10).
    if Vsx is not None:
        Vsx_r, Vsx_l = sample(Vsx, t, "Vsx")
        moving = np.abs(Vx_r) > 0.0
        k_r = np.where(moving, -Vsx_r / np.where(moving, Vx_r, 1.0), 0.0)  # (9), 0 at rest
    else:
        k_r, k_l = sample(0.0 if kappa is None else kappa, t, "kappa")
        Vsx_r, Vsx_l = -k_r * Vx_r, -k_l * Vx_l  # (9)/(108)
    if Vsy is not None:
        Vsy_r, Vsy_l = sample(Vsy, t, "Vsy")
        a_r = np.arctan2(Vsy_r, np.abs(Vx_r))  # (10)
    else:
        a_r, a_l = sample(0.0 if alpha is None else alpha, t, "alpha")
        Vsy_r, Vsy_l = np.abs(Vx_r) * np.tan(a_r), np.abs(Vx_l) * np.tan(a_l)  # (10)/(109)

    # -- relaxation lengths (88)–(89) / (189)–(190) / (236)–(237) at both limits
    pressure = pressure_input(p)
    sk_r, sa_r, more = relaxation_lengths(
        tyre, Fz_r, gamma_r, Vx_r, use_mode=steady_mode, limits=limits, **pressure
    )
    notes += more
    if Fz_l is Fz_r and gamma_l is gamma_r and Vx_l is Vx_r:
        sk_l, sa_l = sk_r, sa_r
    else:
        sk_l, sa_l, _ = relaxation_lengths(
            tyre, Fz_l, gamma_l, Vx_l, use_mode=steady_mode, limits=limits, **pressure
        )

    # -- (86)–(87) / (187)–(188): du/dt = −(|Vx|/σκ)·u − Vsx, dv/dt = −(|Vx|/σα)·v + Vsy
    h = np.diff(t, axis=0)
    speed_r, speed_l = np.abs(Vx_r), np.abs(Vx_l)

    def states(sigma_r, sigma_l, f_r, f_l, x0):
        rate_r = np.broadcast_to(speed_r / sigma_r, t.shape)
        rate_l = np.broadcast_to(speed_l / sigma_l, t.shape)
        rate = 0.5 * (rate_r[:-1] + rate_l[1:])  # the interval's mean rate
        f_r, f_l = np.broadcast_to(f_r, t.shape), np.broadcast_to(f_l, t.shape)
        z, beta = step_coefficients(rate, h, f_r[:-1], f_l[1:])
        return solve_recurrence(x0, z, beta)

    u0 = v0 = 0.0
    if initial == "steady":  # u = −σκ·Vsx/|Vx|, v = σα·Vsy/|Vx| where the wheel rolls
        first = {name: np.broadcast_to(x, t.shape)[0] for name, x in
                 (("V", speed_r), ("sk", sk_r), ("sa", sa_r), ("Vsx", Vsx_r), ("Vsy", Vsy_r))}
        rolling0 = first["V"] > 0.0
        inv_speed = np.where(rolling0, 1.0 / np.where(rolling0, first["V"], 1.0), 0.0)
        u0 = -first["sk"] * first["Vsx"] * inv_speed
        v0 = first["sa"] * first["Vsy"] * inv_speed
    u = states(sk_r, sk_l, -Vsx_r, -Vsx_l, u0)
    v = states(sa_r, sa_l, Vsy_r, Vsy_l, v0)

    # -- (90)–(91) / (191)–(192) and the forces (92)–(94) / (193)–(195), one call
    kappa_prime = u / sk_r * sgn(Vx_r)
    alpha_prime = np.arctan(v / sa_r)
    result = tyre.evaluate(
        Fz_r, kappa_prime, alpha_prime, gamma_r, Vx_r, use_mode=steady_mode, limits=limits,
        **pressure,
    )

    # -- the gyroscopic couple (95)–(98) / (196)–(198), with dv/dt from (87)/(188)
    dv_dt = Vsy_r - speed_r * v / sa_r
    Mz_gyr = np.zeros(t.shape)
    if "Mz" in OUTPUT_MASK[mode.mode]:
        Mz_gyr = np.broadcast_to(gyroscopic_couple(tyre, result, Vx_r - Vsx_r, dv_dt), t.shape)

    full = np.broadcast_to
    return TransientRun(
        t=t,
        Vx=full(Vx_r, t.shape),
        Vsx=full(Vsx_r, t.shape),
        Vsy=full(Vsy_r, t.shape),
        kappa=full(k_r, t.shape),
        alpha=full(a_r, t.shape),
        gamma=full(gamma_r, t.shape),
        Fz=full(Fz_r, t.shape),
        u=u,
        v=v,
        kappa_prime=kappa_prime,
        alpha_prime=alpha_prime,
        sigma_kappa=full(sk_r, t.shape),
        sigma_alpha=full(sa_r, t.shape),
        Fx=result.Fx,
        Fy=result.Fy,
        Mz=result.Mz + Mz_gyr,  # (98)/(198)
        Mx=result.Mx,
        My=result.My,
        Mz_gyr=Mz_gyr,
        result=result,
        tyre=tyre,
        use_mode=mode_value,
        limits=limits,
        notes=tuple(dict.fromkeys(notes)),
        p=None if p is None else float(p),
    )
