"""`tyre-explorer fit TYRE.tir --data DATA --output FITTED.tir`: fit a tyre to measurements.

Least squares (scipy's trust-region reflective solver, robust soft-L1 loss, bounds that
keep the model meaningful) in one of the modes, in the order fitting tools use:
pure-fx, pure-fy, pure-mz, combined-fxfy, mx-my, combined-mz. ``--mode`` fits the mode's
default coefficients (narrowed with ``--params``) or, with ``--lambdas``, its scaling
factors only. ``--params`` without ``--mode`` fits those parameters jointly to every
measured channel they influence. The fitted `.tir` is the input file with only the fitted
values changed; the report (RMS per channel before and after, each value ± standard
error, unidentifiable or correlated parameters) goes to standard error and, with
``--report``, to a JSON file. Bad input prints ``FILE:LINE: message`` (exit status 2).
"""

from __future__ import annotations

import argparse
import json

from explorer.commands.common import add_command, add_model, add_tyre, say
from explorer.commands.data import add_data_options, read, tolerances
from models.errors import TyreFileError

MODES = ("pure-fx", "pure-fy", "pure-mz", "combined-fxfy", "mx-my", "combined-mz")


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_command(subparsers, "fit", "fit a tyre's coefficients or scaling factors "
                         "to measured data", __doc__)
    add_tyre(parser)
    parser.add_argument("--data", required=True, metavar="DATA",
                        help="measured data: .tdx, .csv/.tsv/.txt, .mat")
    parser.add_argument("--mode", choices=MODES, default=None, help="fit mode")
    which = parser.add_mutually_exclusive_group()
    which.add_argument("--params", default=None, metavar="KEY,...",
                       help="parameters to fit (default: the mode's set)")
    which.add_argument("--lambdas", action="store_true",
                       help="fit the mode's scaling factors λ only")
    parser.add_argument("--output", "-o", required=True, metavar="FITTED.tir",
                        help="the fitted tyre property file")
    parser.add_argument("--report", default=None, metavar="REPORT.json",
                        help="also write the report as JSON")
    parser.add_argument("--loss", choices=("soft_l1", "linear", "huber", "cauchy"),
                        default="soft_l1", help="robust loss (default soft_l1)")
    parser.add_argument("--all-data", action="store_true",
                        help="also fit rows outside the tyre's validity ranges")
    add_data_options(parser)
    add_model(parser, verb="fit")
    parser.set_defaults(func=run)


def _write(path: str, payload: bytes) -> None:
    try:
        with open(path, "wb") as out:
            out.write(payload)
    except OSError as err:
        raise TyreFileError(f"cannot write the file: {err.strerror}", file=path) from None


def run(args: argparse.Namespace) -> int:
    from models import load_tyre
    from models.fit import fit

    tyre = load_tyre(args.tyre, model=args.model)
    data = read(args, args.data)
    for warning in data.warnings:
        say(f"warning: {warning}")
    params = [k for k in args.params.split(",") if k.strip()] if args.params else None
    if args.mode is None and not params:
        raise TyreFileError("give --mode (e.g. --mode pure-fy) or --params KEY,...")
    result = fit(tyre, data, mode=args.mode, params=params, lambdas=args.lambdas,
                 tolerances=tolerances(args), loss=args.loss,
                 within_validity=not args.all_data)
    say(result.report.text())
    _write(args.output, result.to_tir())
    if args.report:
        text = json.dumps(result.report.as_dict(), indent=2, ensure_ascii=False)
        _write(args.report, (text + "\n").encode("utf-8"))
    say(f"wrote {args.output}" + (f" and {args.report}" if args.report else ""))
    return 0
