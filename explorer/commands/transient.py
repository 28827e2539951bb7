"""`tyre-explorer transient TYRE --manoeuvre step-alpha --alpha 2deg --speed 20 -o tr.csv`.

Simulates the transient (relaxation) model of MF-Tyre 5.2 or MF-MCTyre 1.1 (USE_MODE
11–14; a SWIFT file without its rigid ring) at constant speed, load and camber:
step-alpha (a step in slip angle to --alpha), step-kappa (a step in longitudinal slip to
--kappa), sine-alpha (slip angle --alpha·sin(2π·--frequency·t)) or sweep (gain and phase
of Fy for a small sinusoidal slip angle, --f-min to --f-max Hz). Angles take a unit
suffix (2deg, 2°, 0.035rad; a bare number is radians), κ may be given in percent (5%),
the speed as 20, 20m/s or 72km/h. The CSV (SI units, radians) has t, the inputs Vx, Vsx,
Vsy, kappa, alpha, gamma, Fz, the outputs Fx, Fy, Mz, Mx, My and the states u, v (plus
kappa_prime, alpha_prime, sigma_kappa, sigma_alpha, Mz_gyr); for sweep it has frequency,
gain, phase, normalised_gain and the first-order-lag theory. A summary goes to stderr.
"""

from __future__ import annotations

import argparse
import io
import math
import os
import re
import sys

import numpy as np

from explorer.commands.check import model_arg
from models.errors import TyreFileError
from models.use_mode import parse_use_mode

MANOEUVRES = ("step-alpha", "step-kappa", "sine-alpha", "sweep")

_NUMBER = r"([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)"


def angle_arg(text: str) -> float:
    """An angle in radians from '2deg', '2 °', '0.035rad' or '0.035' (radians)."""
    match = re.fullmatch(_NUMBER + r"\s*(deg|degrees?|°|rad|radians?)?", text.strip())
    if not match:
        raise argparse.ArgumentTypeError(
            f"{text!r} is not an angle (write e.g. 2deg, 2°, 0.035rad; a bare number is rad)"
        )
    value = float(match.group(1))
    unit = (match.group(2) or "rad").lower()
    return math.radians(value) if unit.startswith(("deg", "°")) else value


def slip_arg(text: str) -> float:
    """Longitudinal slip κ from '0.05' or '5%'."""
    match = re.fullmatch(_NUMBER + r"\s*(%)?", text.strip())
    if not match:
        raise argparse.ArgumentTypeError(f"{text!r} is not a slip (write e.g. 0.05 or 5%)")
    value = float(match.group(1))
    return value / 100.0 if match.group(2) else value


def speed_arg(text: str) -> float:
    """A speed in m/s from '20', '20m/s' or '72km/h'."""
    match = re.fullmatch(_NUMBER + r"\s*(m/s|km/h|kmh|kph)?", text.strip().lower())
    if not match:
        raise argparse.ArgumentTypeError(f"{text!r} is not a speed (write e.g. 20, 72km/h)")
    value = float(match.group(1))
    return value / 3.6 if match.group(2) in ("km/h", "kmh", "kph") else value


def positive_arg(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (value > 0.0 and math.isfinite(value)):
        raise argparse.ArgumentTypeError(f"{text!r} must be positive")
    return value


def force_arg(text: str) -> float:
    match = re.fullmatch(_NUMBER + r"\s*(n|kn)?", text.strip().lower())
    if not match:
        raise argparse.ArgumentTypeError(f"{text!r} is not a force (write e.g. 4000 or 4kN)")
    value = float(match.group(1))
    return value * 1000.0 if match.group(2) == "kn" else value


def transient_mode_arg(text: str) -> int:
    try:
        value = int(text)
        parse_use_mode(value)
    except ValueError as err:
        raise argparse.ArgumentTypeError(str(err)) from None
    return value


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "transient",
        help="simulate the transient (relaxation) model: slip steps, sines, a frequency sweep",
        description=__doc__.split("\n\n")[1] if __doc__ else None,
    )
    parser.add_argument("tyre", metavar="TYRE.tir", help="tyre property file")
    parser.add_argument("--manoeuvre", "-m", choices=MANOEUVRES, default="step-alpha",
                        help="what to simulate (default: step-alpha)")
    parser.add_argument("--alpha", type=angle_arg, default=None, metavar="ANGLE",
                        help="slip angle: the step (default 1deg), the sine amplitude "
                             "(default 1deg; sweep 0.5deg) or, for step-kappa, held (0)")
    parser.add_argument("--kappa", type=slip_arg, default=None, metavar="SLIP",
                        help="longitudinal slip: the step of step-kappa (default 5%%), "
                             "else held (default 0)")
    parser.add_argument("--gamma", type=angle_arg, default=0.0, metavar="ANGLE",
                        help="camber angle (default 0)")
    parser.add_argument("--speed", type=speed_arg, default=None, metavar="V",
                        help="forward speed Vx, m/s or km/h (default: the file's LONGVL)")
    parser.add_argument("--fz", type=force_arg, default=None, metavar="FZ",
                        help="vertical load in N or kN (default: the file's FNOMIN)")
    parser.add_argument("--frequency", type=positive_arg, default=1.0, metavar="HZ",
                        help="frequency of sine-alpha (default 1 Hz)")
    parser.add_argument("--f-min", type=positive_arg, default=0.1, metavar="HZ",
                        help="sweep: lowest frequency (default 0.1 Hz)")
    parser.add_argument("--f-max", type=positive_arg, default=8.0, metavar="HZ",
                        help="sweep: highest frequency (default 8 Hz, the model's range)")
    parser.add_argument("--points", type=int, default=41, metavar="N",
                        help="sweep: number of frequencies, log spaced (default 41)")
    parser.add_argument("--duration", type=positive_arg, default=None, metavar="S",
                        help="simulated time (default 2 s; sine: at least 5 periods)")
    parser.add_argument("--dt", type=positive_arg, default=1e-3, metavar="S",
                        help="output time step (default 1 ms)")
    parser.add_argument("--at", type=float, default=0.1, metavar="S",
                        help="time of the step (default 0.1 s)")
    parser.add_argument("--use-mode", type=transient_mode_arg, default=None, metavar="N",
                        help="USE_MODE 11-14 (negative mirrors; 1-4 are made transient); "
                             "default: the file's")
    parser.add_argument("--no-limits", action="store_true",
                        help="do not clip inputs to the file's validity ranges")
    parser.add_argument("--model", type=model_arg, default=None,
                        help="evaluate as this model instead of the detected one "
                             "(mf52, mc11, swift, mf6x)")
    parser.add_argument("--output", "-o", default="-", metavar="OUT.csv",
                        help="CSV to write (default: - for stdout)")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from models import load_tyre
    from models import transient as tr

    tyre = load_tyre(args.tyre, model=args.model)
    speed = args.speed if args.speed is not None else tyre.params.get("LONGVL", 0.0)
    if not speed and args.manoeuvre == "sweep":
        raise TyreFileError("a frequency sweep needs a speed: give --speed", file=args.tyre)
    Fz = args.fz if args.fz is not None else tyre.params["FNOMIN"]
    common = dict(speed=speed, Fz=Fz, gamma=args.gamma, use_mode=args.use_mode,
                  limits=not args.no_limits)  # fmt: skip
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
        _write(args.output, response.to_csv)
        worst = int(np.argmax(response.frequency))
        _say(f"{args.tyre}: sweep of α = {deg(amplitude):g}° at {speed:g} m/s, Fz {Fz:g} N: "
             f"σα = {response.sigma_alpha:.4g} m; at {response.frequency[worst]:g} Hz gain "
             f"{response.normalised_gain[worst]:.3f} of static, phase "
             f"{response.phase[worst]:.1f}°")  # fmt: skip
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
    _write(args.output, run_.to_csv)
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
    _say(f"{args.tyre}: {what} at {speed:g} m/s, Fz {Fz:g} N, USE_MODE {run_.use_mode}: "
         f"σ = {sigma0:.4g} m{tau}; {change}")
    for note in run_.notes:
        _say(f"{args.tyre}: {note}")
    return 0


def _write(target: str, writer) -> None:
    if target == "-":
        try:
            writer(sys.stdout)
            sys.stdout.flush()
        except BrokenPipeError:  # `… | head`: the reader has what it wanted
            sys.stdout = open(os.devnull, "w")  # noqa: SIM115 - no flush error at exit
        return
    buffer = io.StringIO()
    writer(buffer)
    try:
        with open(target, "w", newline="", encoding="utf-8") as out:
            out.write(buffer.getvalue())
    except OSError as err:
        raise TyreFileError(f"cannot write the file: {err.strerror}", file=target) from None


def _say(text: str) -> None:
    print(text, file=sys.stderr)
