"""What the subcommands share: their parser set-up, the arguments several of them take,
the parsing of numbers with units, and writing a result to a file or standard output.

Each ``add_*`` function adds one argument with one wording, so the same option reads the
same in every command's ``--help``.
"""

from __future__ import annotations

import argparse
import io
import math
import os
import re
import sys
from collections.abc import Callable
from typing import TextIO

from models import registry
from models.errors import TyreFileError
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


def add_road(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--road", required=True, metavar="ROAD.rdf", help="road property file")


def add_swift_tyre_and_road(parser: argparse.ArgumentParser) -> None:
    """The SWIFT commands' inputs: the tyre file and ``--road`` (see :func:`read_tyre_and_road`)."""
    add_tyre(parser, "SWIFT-Tyre property file")
    add_road(parser)


def add_output(parser: argparse.ArgumentParser, metavar: str = "OUT.csv") -> None:
    """``--output/-o``, standard output by default."""
    parser.add_argument("--output", "-o", default="-", metavar=metavar,
                        help="file to write (default: - for standard output)")


def add_increment(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--increment", type=float, default=None, metavar="M",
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


# --- reading the inputs ---------------------------------------------------------------
def read_tyre_and_road(args: argparse.Namespace):
    """(Tyre, Road) from ``args.tyre`` and ``args.road``; bad files raise TyreFileError."""
    from models import load_tyre  # the models load when a command runs, not for --help
    from models.rdf import read_rdf

    return load_tyre(args.tyre), read_rdf(args.road)


# --- output ----------------------------------------------------------------------------
def write_output(target: str, writer: Callable[[TextIO], object]) -> None:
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
    buffer = io.StringIO()
    writer(buffer)
    try:
        with open(target, "w", newline="", encoding="utf-8") as out:
            out.write(buffer.getvalue())
    except OSError as err:
        raise TyreFileError(f"cannot write the file: {err.strerror}", file=target) from None


def say(text: str) -> None:
    """A message for the user: standard error, so standard output stays data."""
    print(text, file=sys.stderr)
