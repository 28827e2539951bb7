"""`tyre-explorer data DATA [--json]`: read measured tyre data and say what it holds.

Reads TYDEX 1.3 (`.tdx`), CSV/TSV text (header row, optional units row) and MATLAB v5/v7
`.mat` files, in SI units and ISO axes (``--convention sae`` or ``adapted-sae`` converts
SAE data; Fz mostly negative is flagged as probably SAE, never converted silently). Prints
the channels (file column, unit, range), rows and dropped rows, the steady-state groups
(load, camber, pressure, speed levels within the tolerances) and, per fit mode, whether
the data supports it and why. A bad file prints ``FILE:LINE: message`` (exit status 2).
"""

from __future__ import annotations

import argparse
import json
import math
import sys

from explorer.commands.common import add_command
from models.measured.channels import CHANNELS

_SHOWN_GROUPS = 40


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_command(subparsers, "data",
                         "read measured tyre data (TYDEX, CSV, MATLAB) and list channels, "
                         "groups and the fits it supports", __doc__)
    parser.add_argument("data", metavar="DATA", help="measured data: .tdx, .csv/.tsv/.txt, .mat")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    add_data_options(parser)
    parser.set_defaults(func=run)


def add_data_options(parser: argparse.ArgumentParser) -> None:
    """The options of reading data, shared by `data` and `fit`."""
    parser.add_argument("--convention", choices=("iso", "sae", "adapted-sae"), default="iso",
                        help="sign convention of the data (default iso = TYDEX W-axis)")
    parser.add_argument("--map", dest="mapping", default=None, metavar="MAPPING",
                        help="columns by name, e.g. alpha=SA:deg,kappa=SL,Fz=LOAD:kN")
    parser.add_argument("--fz-tol", type=float, default=150.0, metavar="N",
                        help="load tolerance of a steady-state level [N] (default 150)")
    parser.add_argument("--camber-tol", type=float, default=0.2, metavar="DEG",
                        help="camber tolerance [deg] (default 0.2)")
    parser.add_argument("--pressure-tol", type=float, default=5.0, metavar="KPA",
                        help="pressure tolerance [kPa] (default 5)")
    parser.add_argument("--speed-tol", type=float, default=2.0, metavar="KMH",
                        help="speed tolerance [km/h] (default 2)")


def tolerances(args: argparse.Namespace):
    from models.measured import Tolerances

    return Tolerances(Fz=args.fz_tol, gamma=math.radians(args.camber_tol),
                      pressure=args.pressure_tol * 1e3, Vx=args.speed_tol / 3.6)


def read(args: argparse.Namespace, path: str):
    from models.measured import read_data

    return read_data(path, mapping=args.mapping, convention=args.convention)


def summary(data, sweeps, supports) -> dict:
    import numpy as np

    channels = {}
    for key, values in data.channels.items():
        channel = CHANNELS[key]
        entry = {"description": channel.description, "unit": channel.si_unit,
                 "source": data.source_units.get(key, "assumed" if key in data.assumed
                                                 else "constant"),
                 "min": float(np.min(values)), "max": float(np.max(values))}
        channels[key] = entry
    return {
        "file": data.name, "rows": len(data), "dropped_rows": data.dropped_nan,
        "convention": data.convention, "channels": channels,
        "constants": data.constant, "assumed": data.assumed,
        "groups": [{"Fz": g.Fz, "gamma": g.gamma, "pressure": g.pressure, "Vx": g.Vx,
                    "rows": int(g.rows.size), "pure_lateral": g.lateral,
                    "pure_longitudinal": g.longitudinal, "combined": g.combined,
                    "text": g.describe()} for g in sweeps.groups],
        "rows_between_levels": sweeps.transitional,
        "fits": [{"mode": s.mode, "supported": s.supported, "reason": s.reason}
                 for s in supports],
        "warnings": list(data.warnings),
    }


def run(args: argparse.Namespace) -> int:
    from models.measured import split_sweeps, supported_fits

    data = read(args, args.data)
    sweeps = split_sweeps(data, tolerances(args))
    supports = supported_fits(data, sweeps)
    info = summary(data, sweeps, supports)
    if args.json:
        json.dump(info, sys.stdout, indent=2, ensure_ascii=False)
        sys.stdout.write("\n")
        return 0
    out = sys.stdout
    out.write(f"{info['file']}: {info['rows']} rows"
              + (f" ({info['dropped_rows']} with missing values dropped)"
                 if info["dropped_rows"] else "")
              + f", convention {info['convention']}\n")
    out.write("channels (SI, ISO axes):\n")
    for key, c in info["channels"].items():
        scale, unit = (180 / math.pi, "deg") if CHANNELS[key].kind == "angle" else (1, c["unit"])
        out.write(f"  {key:<9} {c['description']:<26} from {c['source']:<26} "
                  f"{c['min'] * scale:>10.4g} … {c['max'] * scale:<10.4g} {unit}\n")
    out.write(f"steady-state groups: {len(sweeps.groups)}"
              + (f" ({sweeps.transitional} rows between levels)" if sweeps.transitional
                 else "") + "\n")
    for g in sweeps.groups[:_SHOWN_GROUPS]:
        out.write(f"  {g.index + 1:>3}. {g.describe()}\n")
    if len(sweeps.groups) > _SHOWN_GROUPS:
        out.write(f"  … and {len(sweeps.groups) - _SHOWN_GROUPS} more (--json lists all)\n")
    out.write("fits:\n")
    for s in supports:
        out.write(f"  {s.mode:<14} {'yes' if s.supported else 'no ':<4} {s.reason}\n")
    for w in info["warnings"]:
        out.write(f"warning: {w}\n")
    return 0
