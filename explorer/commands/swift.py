"""`tyre-explorer swift TYRE.tir --road ROAD.rdf --speed 10 --output sim.csv`.

Rolls a SWIFT-Tyre (rigid ring, USE_MODE 21–24) over a road on a cleat-test rig: the axle
moves forward at constant speed at a constant height (--height; default: the height that
carries FNOMIN in steady free rolling) or pressed down with a constant load through a soft
suspension (--load), the rim spinning freely. The run starts in steady state and is
written at 1 kHz as CSV (t, x, road_z, w, beta, Fz, Fx, Fy, My, Mz, omega, belt
displacements and rotations, contact half length, and more).
"""

from __future__ import annotations

import argparse
import math

from explorer.commands.common import (
    add_command,
    add_force,
    add_increment,
    add_memory_budget,
    add_swift_tyre_and_road,
    add_track,
    check_memory,
    check_output,
    in_range,
    read_tyre_and_road,
    say,
)
from models.errors import TyreFileError


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_command(
        subparsers, "swift",
        "simulate a SWIFT-Tyre rolling over a road (cleat test) and write CSV", __doc__)
    add_swift_tyre_and_road(parser)
    parser.add_argument("--speed", type=in_range(0.0, 100.0, "m/s", low_open=True),
                        required=True, metavar="M/S",
                        help="forward speed of the axle [m/s]")
    parser.add_argument("--output", "-o", required=True, metavar="CSV", help="output file")
    add_force(parser)
    axle = parser.add_mutually_exclusive_group()
    # --height, --load and --wheel-inertia are checked in run(): the height against the road
    axle.add_argument("--height", type=float, default=None, metavar="M",
                      help="constant axle height [m] (default: the height carrying FNOMIN)")
    axle.add_argument("--load", type=float, default=None, metavar="N",
                      help="constant vertical load through a soft suspension [N]")
    parser.add_argument("--duration", type=in_range(0.0, 600.0, "s", low_open=True),
                        default=1.0, metavar="S",
                        help="simulated time [s] (default 1)")
    parser.add_argument("--x0", type=in_range(-1e5, 1e5, "m"), default=None, metavar="M",
                        help="start position [m] (default: 0.5 m before the first feature)")
    add_increment(parser)
    parser.add_argument("--use-mode", type=int, default=None, metavar="N",
                        help="USE_MODE 21–24 (default: the file's)")
    parser.add_argument("--slip-angle", type=in_range(-90.0, 90.0, "deg"),
                        default=0.0, metavar="DEG",
                        help="slip angle [deg]")
    parser.add_argument("--camber", type=in_range(-90.0, 90.0, "deg"), default=0.0, metavar="DEG",
                        help="camber angle [deg]")
    parser.add_argument("--drive-torque", type=in_range(-1e5, 1e5, "N·m"),
                        default=0.0, metavar="NM",
                        help="drive (> 0) or brake (< 0) torque on the rim [N·m]")
    parser.add_argument("--spin", choices=("free", "driven"), default="free",
                        help="rim free to spin (default) or driven at constant spin")
    parser.add_argument("--omega", type=in_range(-1e4, 1e4, "rad/s"), default=None, metavar="RAD/S",
                        help="spin for --spin driven (default: the free-rolling spin)")
    parser.add_argument("--wheel-inertia", type=float, default=None, metavar="KGM2",
                        help="rim/hub inertia added to the tyre's I_AY share [kg·m²]")
    parser.add_argument("--rate", type=in_range(1.0, 1e5, "Hz"), default=1000.0, metavar="HZ",
                        help="output rate [Hz] (default 1000)")
    add_track(parser)
    add_memory_budget(parser)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from models.swift.simulate import DEFAULT_WHEEL_INERTIA, simulate

    check_output(args.output, [args.tyre, args.road], args.force)
    check_memory(args, args.duration * args.rate, 48, "swift")
    # refused before any work (the axle height is checked against the road by simulate)
    if args.load is not None and not (math.isfinite(args.load) and 0.0 < args.load <= 1e6):
        raise TyreFileError(f"--load must be a positive force [N] up to 1e6, not {args.load:g}")
    if args.wheel_inertia is not None and not (math.isfinite(args.wheel_inertia)
                                               and 0.0 <= args.wheel_inertia <= 1e3):
        raise TyreFileError(
            f"--wheel-inertia must be ≥ 0 kg·m² (at most 1e3), not {args.wheel_inertia:g}")
    if args.height is not None and not (math.isfinite(args.height) and args.height <= 10.0):
        raise TyreFileError(f"--height must be a finite axle height up to 10 m, not "
                            f"{args.height:g}")
    tyre, road = read_tyre_and_road(args)
    if args.x0 is None:
        feature = road.feature_range
        x0 = feature[0] - 0.5 if feature else 0.0
    else:
        x0 = args.x0
    try:
        result = simulate(
            tyre, road, speed=args.speed, duration=args.duration, height=args.height,
            load=args.load, x0=x0, increment=args.increment, use_mode=args.use_mode,
            slip_angle=math.radians(args.slip_angle), camber=math.radians(args.camber),
            spin=args.spin, omega=args.omega, drive_torque=args.drive_torque,
            wheel_inertia=(DEFAULT_WHEEL_INERTIA if args.wheel_inertia is None
                           else args.wheel_inertia),
            output_rate=args.rate, track=args.track,
        )
    except TyreFileError:
        raise
    except (ValueError, FloatingPointError) as err:
        raise TyreFileError(str(err), file=args.tyre) from None
    for note in result.notes:  # also in the CSV header
        say(f"{args.output}: note: {note}")
    try:
        result.to_csv(args.output)
    except OSError as err:
        raise TyreFileError(f"cannot write the file: {err.strerror}", file=args.output) from None
    d = result.data
    stats = result.stats
    say(f"{args.output}: {len(result)} rows, {args.duration:g} s at {args.speed:g} m/s over "
        f"{result.road_name} (USE_MODE {result.use_mode}, axle {result.rig.axle} "
        f"{result.rig.height:.4f} m); Fz {d['Fz'].min():.0f}…{d['Fz'].max():.0f} N, "
        f"Fx {d['Fx'].min():.0f}…{d['Fx'].max():.0f} N; computed in "
        f"{stats['wall_time']:.3f} s ({args.duration / stats['wall_time']:.1f}× real time)")
    return 0
