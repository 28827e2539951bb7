"""What the subcommands share: their parser set-up, the arguments several of them take,
the parsing of numbers with units, and writing a result to a file or standard output.

Each ``add_*`` function adds one argument with one wording, so the same option reads the
same in every command's ``--help``.
"""

from __future__ import annotations

import argparse
import math
import os
import re
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from models import registry
from models.errors import TyreFileError
from models.files import atomic_open
from models.use_mode import parse_use_mode

_NUMBER = r"([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)"


# --- the parser of one command ---------------------------------------------------------
def add_command(
    subparsers: argparse._SubParsersAction, name: str, help: str, doc: str | None
) -> argparse.ArgumentParser:
    """The subcommand's parser; its description is the second paragraph of ``doc``."""
    return subparsers.add_parser(
        name, help=help, description=doc.split("\n\n")[1] if doc else None
    )


# --- arguments several commands take ---------------------------------------------------
def add_tyre(parser: argparse.ArgumentParser, help: str = "tyre property file") -> None:
    parser.add_argument("tyre", metavar="TYRE.tir", help=help)
    add_lenient(parser)


def add_lenient(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--lenient", action="store_true",
                        help="load a parameter set that would be refused (a value the model "
                             "uses that is not a number, an inverted range, ...) anyway, "
                             "each substitution listed as a warning")


def add_road(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--road", required=True, metavar="ROAD.rdf", help="road property file")


def add_swift_tyre_and_road(parser: argparse.ArgumentParser) -> None:
    """The SWIFT commands' inputs: the tyre file and ``--road`` (see :func:`read_tyre_and_road`)."""
    add_tyre(parser, "SWIFT-Tyre property file")
    add_road(parser)


def add_output(parser: argparse.ArgumentParser, metavar: str = "OUT.csv") -> None:
    """``--output/-o``, standard output by default, and ``--force``."""
    parser.add_argument("--output", "-o", default="-", metavar=metavar,
                        help="file to write (default: - for standard output)")
    add_force(parser)


def add_increment(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--increment", type=in_range(1e-4, 10.0, "m"), default=None,
                        metavar="M",
                        help="road sample interval [m] (default: the file's ROAD_INCREMENT, "
                             "0.01 m for roads with features shorter than twice that)")


def add_track(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--track", choices=("left", "right"), default="left",
                        help="road track (default left)")


def add_model(parser: argparse.ArgumentParser, verb: str = "evaluate") -> None:
    parser.add_argument("--model", type=model_arg, default=None,
                        help=f"{verb} as this model instead of the detected one "
                             f"({', '.join(registry.cli_choices())})")


def add_no_limits(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--no-limits", action="store_true",
                        help="do not clip inputs to the file's validity ranges")


# --- argument types --------------------------------------------------------------------
def model_arg(text: str) -> str:
    """A registered model (CLI short name, kind or label, any case) as its kind."""
    try:
        return registry.get(text).kind
    except TyreFileError:
        raise argparse.ArgumentTypeError(
            f"unknown model {text!r} (choose from {', '.join(registry.cli_choices())})"
        ) from None


def use_mode_arg(text: str) -> int:
    """A USE_MODE the models know (Table 18/40), or a clear message."""
    try:
        value = int(text)
        parse_use_mode(value)
    except ValueError as err:
        raise argparse.ArgumentTypeError(str(err)) from None
    return value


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


def force_arg(text: str) -> float:
    """A force in N from '4000' or '4kN'."""
    match = re.fullmatch(_NUMBER + r"\s*(n|kn)?", text.strip().lower())
    if not match:
        raise argparse.ArgumentTypeError(f"{text!r} is not a force (write e.g. 4000 or 4kN)")
    value = float(match.group(1))
    return value * 1000.0 if match.group(2) == "kn" else value


def positive_arg(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (value > 0.0 and math.isfinite(value)):
        raise argparse.ArgumentTypeError(f"{text!r} must be positive")
    return value


# --- ranges: every numeric option is checked before any work --------------------------
DEFAULT_MEMORY_BUDGET_GIB = 2.0


def in_range(low: float, high: float, unit: str = "", *, parse: Callable[[str], float] | None
             = None, low_open: bool = False, integer: bool = False
             ) -> Callable[[str], float]:
    """An argparse ``type``: the option's value (by ``parse``, default a plain number) must
    be finite and within [low, high] (``low_open``: above ``low``), else argparse refuses
    it (exit 2, the option named) before the command runs. Ranges are sanity bounds
    that no tyre test exceeds, so an absurd value (1e9, inf) never starts the work."""
    def number(text: str) -> float:
        if parse is not None:
            value = parse(text)
        else:
            try:
                value = int(text) if integer else float(text)
            except ValueError:
                raise argparse.ArgumentTypeError(f"{text!r} is not "
                                                 f"{'an integer' if integer else 'a number'}"
                                                 ) from None
        ok = math.isfinite(value) and (value > low if low_open else value >= low)
        if not (ok and value <= high):
            bracket = "(" if low_open else "["
            raise argparse.ArgumentTypeError(
                f"{text!r} is outside {bracket}{low:g}, {high:g}]{' ' + unit if unit else ''}")
        return value
    return number


def add_memory_budget(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--memory-budget", type=in_range(0.0, 1024.0, "GiB", low_open=True),
                        default=DEFAULT_MEMORY_BUDGET_GIB, metavar="GIB",
                        help="refuse work that would need more memory than this "
                             f"(default {DEFAULT_MEMORY_BUDGET_GIB:g} GiB)")


def check_memory(args: argparse.Namespace, rows: float, columns: int, what: str) -> None:
    """Refuse up front work whose ``rows`` × ``columns`` float64 table (times 4 for the
    arrays computed on the way) would pass ``--memory-budget``, saying what it needs."""
    budget = float(getattr(args, "memory_budget", DEFAULT_MEMORY_BUDGET_GIB))
    need = rows * columns * 8.0 * 4.0 / 2**30
    if not need <= budget:
        raise TyreFileError(
            f"{rows:.3g} rows would need about {need:.3g} GiB, more than the memory budget "
            f"of {budget:g} GiB (--memory-budget); use fewer rows", file=what)


def add_force(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--force", action="store_true",
                        help="write the output even where it is one of the inputs")


def check_output(target: str, inputs: list[object], force: bool = False) -> None:
    """Refuse, before any work, an output that cannot be written or that is one of the
    ``inputs`` (unless ``force``); ``-`` (standard output) is always fine."""
    if target == "-":
        return
    path = Path(target)
    if path.is_dir():
        raise TyreFileError("is a folder, not a file to write", file=target)
    for source in inputs:
        if source is None or str(source) == "-" or force:
            continue
        if _same_file(Path(str(source)), path):
            raise TyreFileError(
                f"is also the input {source}: writing would replace it (choose another "
                "output, or give --force)", file=target)
    folder = Path(os.path.realpath(path)).parent
    if not folder.is_dir():
        raise TyreFileError(f"cannot write: the folder {folder} does not exist", file=target)
    if not os.access(folder, os.W_OK | os.X_OK) or (
            path.exists() and not os.access(path, os.W_OK)):
        raise TyreFileError("cannot write: permission denied", file=target)


def _same_file(a: Path, b: Path) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:
        return os.path.realpath(a) == os.path.realpath(b)


# --- reading the inputs ---------------------------------------------------------------
def read_tyre_and_road(args: argparse.Namespace):
    """(Tyre, Road) from ``args.tyre`` and ``args.road``; bad files raise TyreFileError."""
    from models import load_tyre  # the models load when a command runs, not for --help
    from models.rdf import read_rdf

    return load_tyre(args.tyre, strict=not args.lenient), read_rdf(args.road)


# --- output ----------------------------------------------------------------------------
def write_output(target: str, writer: Callable[[Any], object]) -> None:
    """Let ``writer`` write text to ``target`` ('-' is standard output).

    A file is written only once the text is complete (no half file after an error); an
    unwritable one is a :class:`TyreFileError`. On standard output a closed pipe
    (``… | head``) ends the output quietly: the reader has what it wanted.
    """
    if target == "-":
        try:
            writer(sys.stdout)
            sys.stdout.flush()
        except BrokenPipeError:
            sys.stdout = open(os.devnull, "w")  # noqa: SIM115 - no flush error at exit
        return
    try:
        with atomic_open(target) as out:  # replaces the target only once it is complete
            writer(out)
    except OSError as err:
        raise TyreFileError(f"cannot write the file: {err.strerror}", file=target) from None


def say(text: str) -> None:
    """A message for the user: standard error, so standard output stays data."""
    print(text, file=sys.stderr)
