"""`tyre-explorer envelope TYRE.tir --road ROAD.rdf --fz 4000 --output env.csv`.

Writes SWIFT's effective road input along the road as CSV: x, road_z (the road as given),
basic_curve (the sum of the steps' basic functions), w (effective height) and beta
(effective plane angle, rad), at one constant load. The road is sampled every
ROAD_INCREMENT of the tyre file, or every 0.01 m (said in one line) when the road has
features shorter than twice that, unless --increment sets it.
"""

from __future__ import annotations

import argparse

import numpy as np

from explorer.commands.common import (
    add_command,
    add_increment,
    add_memory_budget,
    add_output,
    add_swift_tyre_and_road,
    add_track,
    check_memory,
    check_output,
    in_range,
    read_tyre_and_road,
    say,
    write_output,
)
from models.errors import TyreFileError


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_command(
        subparsers, "envelope",
        "SWIFT effective road input (basic curve, w, beta) along a road, as CSV", __doc__)
    add_swift_tyre_and_road(parser)
    parser.add_argument("--fz", type=in_range(0.0, 1e6, "N"), default=None, metavar="N",
                        help="vertical load for the contact length [N] (default: FNOMIN)")
    add_output(parser, metavar="CSV")
    add_increment(parser)
    parser.add_argument("--dx", type=in_range(1e-6, 10.0, "m"), default=0.001, metavar="M",
                        help="spacing of the output rows [m] (default 0.001)")
    parser.add_argument("--from", dest="x_from", type=in_range(-1e5, 1e5, "m"),
                        default=None, metavar="X",
                        help="first x [m] (default: a tyre diameter before the first feature)")
    parser.add_argument("--to", dest="x_to", type=in_range(-1e5, 1e5, "m"),
                        default=None, metavar="X",
                        help="last x [m] (default: a tyre diameter after the last feature)")
    add_track(parser)
    add_memory_budget(parser)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from models.swift.road import EffectiveRoad, choose_increment

    check_output(args.output, [args.tyre, args.road], args.force)
    tyre, road = read_tyre_and_road(args)
    try:
        sampling = choose_increment(road, tyre, args.increment, track=args.track)
        effective = EffectiveRoad(road, tyre, sampling.increment, track=args.track)
    except TyreFileError:
        raise
    except ValueError as err:
        raise TyreFileError(str(err), file=args.road) from None
    for note in ([sampling.note] if sampling.note else []) + effective.notes:
        say(f"{args.road}: note: {note}")
    p = effective.params
    fz = p.Fz0 if args.fz is None else args.fz
    if not fz >= 0.0:
        raise TyreFileError(f"--fz must be a load ≥ 0 N, not {fz}")
    if not args.dx > 0.0:
        raise TyreFileError(f"--dx must be positive, not {args.dx}")
    feature = road.feature_range or (0.0, 0.0)
    x_from = feature[0] - 2.0 * p.R0 if args.x_from is None else args.x_from
    x_to = feature[1] + 2.0 * p.R0 if args.x_to is None else args.x_to
    if not x_to > x_from:
        raise TyreFileError(f"--to ({x_to}) must lie beyond --from ({x_from})")
    check_memory(args, (x_to - x_from) / args.dx, 8, "envelope")
    n = int(np.floor((x_to - x_from) / args.dx + 1e-9)) + 1
    x = x_from + args.dx * np.arange(n)
    w, beta = effective.evaluate(x, fz)
    table = np.column_stack([x, road.height(x, args.track), effective.basic_curve(x), w, beta])
    header = "x,road_z,basic_curve,w,beta"
    write_output(args.output, lambda out: np.savetxt(
        out, table, delimiter=",", header=header, comments="", fmt="%.9g"))
    if args.output != "-":
        a_mm = float(p.half_contact_length(fz)) * 1e3
        say(f"{args.output}: {n} rows, Fz = {fz:g} N, a = {a_mm:.1f} mm,"
            f" follower spacing {float(p.spacing(fz))*1e3:.1f} mm, increment "
            f"{effective.increment:g} m, {len(effective.steps)} steps; "
            f"w from {w.min()*1e3:.2f} to {w.max()*1e3:.2f} mm")
    return 0
