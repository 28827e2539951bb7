"""`tyre-explorer transient TYRE --manoeuvre step-alpha --alpha 2deg --speed 20 -o tr.csv`.

Simulates the transient (relaxation) model of MF-Tyre 5.2 or MF-MCTyre 1.1 (USE_MODE
11–14; a SWIFT file without its rigid ring) at constant speed, load and camber:
step-alpha (a step in slip angle to --alpha), step-kappa (a step in longitudinal slip to
--kappa), sine-alpha (slip angle --alpha·sin(2π·--frequency·t)) or sweep (gain and phase
of Fy for a small sinusoidal slip angle, --f-min to --f-max Hz). Angles take a unit
suffix (2deg, 2°, 0.035rad; a bare number is radians), κ may be given in percent (5%),
the speed as 20, 20m/s or 72km/h, and for a model with inflation pressure (MF-Tyre
6.x) --pressure in kPa as the GUI's slider (230, 230kPa, 2.3bar; default the file's
INFLPRES; the eval command's column p is in Pa). The CSV (SI units, radians) has t, the
inputs Vx, Vsx, Vsy, kappa, alpha, gamma, Fz, the outputs Fx, Fy, Mz, Mx, My and the
states u, v (plus kappa_prime, alpha_prime, sigma_kappa, sigma_alpha, Mz_gyr); for sweep
it has frequency, gain, phase, normalised_gain and the first-order-lag theory. A summary
goes to stderr.
"""

from __future__ import annotations

import argparse
import math
import re

import numpy as np

from explorer.commands.common import (
    add_command,
    add_memory_budget,
    add_model,
    add_no_limits,
    add_output,
    add_tyre,
    angle_arg,
    check_memory,
    check_output,
    force_arg,
    in_range,
    say,
    slip_arg,
    speed_arg,
    use_mode_arg,
    write_output,
)
from models.errors import TyreFileError

MANOEUVRES = ("step-alpha", "step-kappa", "sine-alpha", "sweep")
PRESSURE_MAX_KPA = 5000.0  # a sanity bound: above any road tyre's pressure
_PRESSURE = re.compile(r"([-+]?(?:\d+\.?\d*|\.\d+)(?:e[-+]?\d+)?)\s*(kpa|bar|pa)?")


def pressure_kpa_arg(text: str) -> float:
    """A pressure in kPa from '230', '230kPa', '2.3bar' or '230000Pa'."""
    match = _PRESSURE.fullmatch(text.strip().lower())
    if not match:
        raise argparse.ArgumentTypeError(f"{text!r} is not a pressure (write e.g. 230 or "
                                         "230kPa, 2.3bar)")
    value = float(match.group(1))
    return {"bar": 100.0, "pa": 1e-3}.get(match.group(2) or "kpa", 1.0) * value


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_command(
        subparsers, "transient",
        "simulate the transient (relaxation) model: slip steps, sines, a frequency sweep",
        __doc__)
    add_tyre(parser)
    parser.add_argument("--manoeuvre", "-m", choices=MANOEUVRES, default="step-alpha",
                        help="what to simulate (default: step-alpha)")
    parser.add_argument("--alpha", type=in_range(-math.pi / 2, math.pi / 2, "rad",
                                                 parse=angle_arg), default=None, metavar="ANGLE",
                        help="slip angle: the step (default 1deg), the sine amplitude "
                             "(default 1deg; sweep 0.5deg) or, for step-kappa, held (0)")
    parser.add_argument("--kappa", type=in_range(-10.0, 10.0, parse=slip_arg),
                        default=None, metavar="SLIP",
                        help="longitudinal slip: the step of step-kappa (default 5%%), "
                             "else held (default 0)")
    parser.add_argument("--gamma", type=in_range(-math.pi / 2, math.pi / 2, "rad",
                                                 parse=angle_arg), default=0.0, metavar="ANGLE",
                        help="camber angle (default 0)")
    parser.add_argument("--speed", type=in_range(-150.0, 150.0, "m/s", parse=speed_arg),
                        default=None, metavar="V",
                        help="forward speed Vx, m/s or km/h (default: the file's LONGVL)")
    parser.add_argument("--fz", type=in_range(0.0, 1e6, "N", parse=force_arg),
                        default=None, metavar="FZ",
                        help="vertical load in N or kN (default: the file's FNOMIN)")
    parser.add_argument("--pressure", type=in_range(0.0, PRESSURE_MAX_KPA, "kPa",
                                                    parse=pressure_kpa_arg, low_open=True),
                        default=None, metavar="KPA",
                        help="inflation pressure in kPa, as the GUI's slider (230, 230kPa, "
                             "2.3bar; models with pressure, MF-Tyre 6.x; default: the "
                             "file's INFLPRES; outside PRESMIN-PRESMAX it is clipped with "
                             "limits on, said)")
    parser.add_argument("--frequency", type=in_range(0.0, 100.0, "Hz", low_open=True),
                        default=1.0, metavar="HZ",
                        help="frequency of sine-alpha (default 1 Hz)")
    parser.add_argument("--f-min", type=in_range(0.0, 100.0, "Hz", low_open=True),
                        default=0.1, metavar="HZ",
                        help="sweep: lowest frequency (default 0.1 Hz)")
    parser.add_argument("--f-max", type=in_range(0.0, 100.0, "Hz", low_open=True),
                        default=8.0, metavar="HZ",
                        help="sweep: highest frequency (default 8 Hz, the model's range)")
    parser.add_argument("--points", type=in_range(2, 10_000, integer=True), default=41, metavar="N",
                        help="sweep: number of frequencies, log spaced (default 41)")
    parser.add_argument("--duration", type=in_range(0.0, 3600.0, "s", low_open=True),
                        default=None, metavar="S",
                        help="simulated time (default 2 s; sine: at least 5 periods)")
    parser.add_argument("--dt", type=in_range(1e-6, 1.0, "s"), default=1e-3, metavar="S",
                        help="output time step (default 1 ms)")
    parser.add_argument("--at", type=in_range(0.0, 3600.0, "s"), default=0.1, metavar="S",
                        help="time of the step (default 0.1 s)")
    parser.add_argument("--use-mode", type=use_mode_arg, default=None, metavar="N",
                        help="USE_MODE 11-14 (negative mirrors; 1-4 are made transient); "
                             "default: the file's")
    add_no_limits(parser)
    add_model(parser)
    add_output(parser)
    add_memory_budget(parser)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from models import load_tyre
    from models import transient as tr
    from models.transient.simulate import CSV_COLUMNS

    check_output(args.output, [args.tyre], args.force)
    tyre = load_tyre(args.tyre, model=args.model, strict=not args.lenient)
    speed = args.speed if args.speed is not None else tyre.params.get("LONGVL", 0.0)
    if args.manoeuvre == "sweep":
        # all frequencies at once: 256 samples a period over the settling periods (10
        # relaxation times, with a relaxation length of at most ~1 m) and 2 measured ones
        settle = math.ceil(10.0 * 1.0 / max(abs(speed), 1e-3) * args.f_max)
        rows = args.points * (settle + 2) * 256.0
    else:
        duration = args.duration or 2.0
        if args.manoeuvre == "sine-alpha" and args.duration is None:
            duration = max(2.0, 5.0 / args.frequency)
        rows = duration / args.dt
    check_memory(args, rows, len(CSV_COLUMNS) + 4, f"transient {args.manoeuvre}")
    if not speed and args.manoeuvre == "sweep":
        raise TyreFileError("a frequency sweep needs a speed: give --speed", file=args.tyre)
    Fz = args.fz if args.fz is not None else tyre.params["FNOMIN"]
    pressure = _pressure_pa(args, tyre)
    common = dict(speed=speed, Fz=Fz, gamma=args.gamma, use_mode=args.use_mode,
                  limits=not args.no_limits, p=pressure)  # fmt: skip
    timing = dict(duration=args.duration or 2.0, dt=args.dt, at=args.at)
    deg = math.degrees
    if args.manoeuvre == "sweep":
        if args.f_max <= args.f_min or args.points < 2:
            raise TyreFileError("--f-max must exceed --f-min, with --points ≥ 2")
        amplitude = args.alpha if args.alpha is not None else math.radians(0.5)
        response = tr.frequency_sweep(
            tyre, amplitude=amplitude, kappa=args.kappa or 0.0,
            frequencies=np.geomspace(args.f_min, args.f_max, args.points), **common,
        )  # fmt: skip
        write_output(args.output, response.to_csv)
        worst = int(np.argmax(response.frequency))
        say(f"{args.tyre}: sweep of α = {deg(amplitude):g}° at {speed:g} m/s, Fz {Fz:g} N: "
            f"σα = {response.sigma_alpha:.4g} m; at {response.frequency[worst]:g} Hz gain "
            f"{response.normalised_gain[worst]:.3f} of static, phase "
            f"{response.phase[worst]:.1f}°")  # fmt: skip
        _say_pressure(args.tyre, tyre, pressure, args.no_limits)
        return 0
    if args.manoeuvre == "step-alpha":
        alpha = args.alpha if args.alpha is not None else math.radians(1.0)
        run_ = tr.step_alpha(tyre, alpha, kappa=args.kappa or 0.0, **common, **timing)
        what, output, sigma = f"step α = {deg(alpha):g}°", "Fy", run_.sigma_alpha
    elif args.manoeuvre == "step-kappa":
        kappa = args.kappa if args.kappa is not None else 0.05
        run_ = tr.step_kappa(tyre, kappa, alpha=args.alpha or 0.0, **common, **timing)
        what, output, sigma = f"step κ = {kappa:g}", "Fx", run_.sigma_kappa
    else:
        alpha = args.alpha if args.alpha is not None else math.radians(1.0)
        run_ = tr.sine_alpha(tyre, alpha, args.frequency, kappa=args.kappa or 0.0,
                             duration=args.duration, **common)  # fmt: skip
        what, output, sigma = (f"α = {deg(alpha):g}°·sin(2π·{args.frequency:g} Hz·t)",
                               "Fy", run_.sigma_alpha)  # fmt: skip
    write_output(args.output, run_.to_csv)
    y, steady = getattr(run_, output), run_.steady()[output]
    sigma0 = float(np.asarray(sigma).reshape(-1)[-1])
    tau = f" (τ = {sigma0 / abs(speed) * 1e3:.3g} ms)" if speed else " (standstill)"
    if args.manoeuvre == "sine-alpha":  # amplitudes over the last period
        last = run_.t >= run_.t[-1] - 1.0 / args.frequency
        change = (f"{output} amplitude {np.ptp(y[last]) / 2:.6g} N "
                  f"(steady {np.ptp(steady[last]) / 2:.6g} N)")  # fmt: skip
    else:
        change = (f"{output} {y[0] + 0.0:.6g} → {y[-1] + 0.0:.6g} N "
                  f"(steady {float(steady[-1]) + 0.0:.6g} N)")  # fmt: skip
    say(f"{args.tyre}: {what} at {speed:g} m/s, Fz {Fz:g} N, USE_MODE {run_.use_mode}: "
        f"σ = {sigma0:.4g} m{tau}; {change}")
    for note in run_.notes:
        say(f"{args.tyre}: {note}")
    _say_pressure(args.tyre, tyre, pressure, args.no_limits)
    return 0


def _pressure_pa(args: argparse.Namespace, tyre) -> float | None:
    """--pressure in Pa (None: the file's INFLPRES); refused for a model without one."""
    if args.pressure is None:
        return None
    if not tyre.spec.takes_pressure:
        raise TyreFileError(f"--pressure: {tyre.spec.kind} takes no inflation pressure",
                            file=args.tyre)
    return float(args.pressure) * 1e3


def _say_pressure(name: str, tyre, pressure: float | None, no_limits: bool) -> None:
    """The inflation pressure a model with pressure ran at: said, not implied (and where
    the validity range clips it, that too)."""
    if not tyre.spec.takes_pressure:
        return
    lo, hi, default = tyre.spec.pressure_range(tyre.params)
    if pressure is None:
        say(f"{name}: at the file's inflation pressure INFLPRES = {default / 1e3:g} kPa")
        return
    say(f"{name}: at inflation pressure {pressure / 1e3:g} kPa")
    if not no_limits and not lo <= pressure <= hi:
        used = min(max(pressure, lo), hi)
        say(f"{name}: {pressure / 1e3:g} kPa is outside PRESMIN-PRESMAX "
            f"({lo / 1e3:g}-{hi / 1e3:g} kPa): evaluated at {used / 1e3:g} kPa "
            "(--no-limits evaluates it as given)")
