"""`tyre-explorer eval TYRE --input IN.csv --output OUT.csv`: the steady-state model on a table.

The input is a CSV file with a header row naming at least the columns ``Fz``, ``kappa``,
``alpha`` and ``gamma`` (SI: N, -, rad, rad) and optionally ``Vx`` (m/s, default the file's
LONGVL), and, for models that take them (MF-Tyre 6.x), ``p`` (inflation pressure, Pa,
default INFLPRES) and ``phit`` (turn slip φ_t, 1/m; the turn-slip equations are used when
the column is there or with ``--turn-slip``). Names match case-insensitively; other
columns are passed through; blank lines and lines starting with ``#`` are skipped. The
output repeats the input columns as written and adds ``Fx, Fy, Fz, Mx, My, Mz`` (with
``--all`` also every intermediate by name and the validity-range flags ``clipped_*`` as
0/1). ``-`` is standard input or output. A bad cell or a missing column is reported as
``FILE:LINE: message`` (exit status 2).
"""

from __future__ import annotations

import argparse
import csv
import io
import math
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from typing import TextIO

import numpy as np

from explorer.commands.common import (
    add_command,
    add_model,
    add_no_limits,
    add_output,
    add_tyre,
    say,
    use_mode_arg,
    write_output,
)
from models.errors import TyreFileError
from models.result import OUTPUTS, MFResult

REQUIRED = ("Fz", "kappa", "alpha", "gamma")
OPTIONAL = ("Vx", "p", "phit")
POSITIVE = ("p",)  # an inflation pressure ≤ 0 is no pressure (dp_i would be ≤ −1)


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_command(subparsers, "eval",
                         "evaluate the steady-state model on a CSV table of operating points",
                         __doc__)
    add_tyre(parser)
    parser.add_argument("--input", "-i", required=True, metavar="IN.csv",
                        help="CSV with columns Fz,kappa,alpha,gamma[,Vx,p,phit] (SI, radians); "
                             "- for stdin")
    add_output(parser)
    parser.add_argument("--use-mode", type=use_mode_arg, default=None, metavar="N",
                        help="USE_MODE (Table 18: 0-4, negative mirrors; +10/+20 are "
                             "reduced to the steady part); default: the file's")
    add_no_limits(parser)
    parser.add_argument("--all", action="store_true",
                        help="also write every intermediate quantity and the clipped flags")
    add_model(parser)
    parser.add_argument("--turn-slip", action="store_true",
                        help="use the model's turn-slip equations (MF-Tyre 6.1 "
                             "[TURNSLIP_COEFFICIENTS]) at the phit column (default 0)")
    parser.set_defaults(func=run)


@contextmanager
def _open_in(path: str) -> Iterator[tuple[TextIO, str]]:
    if path == "-":
        yield sys.stdin, "<stdin>"
        return
    try:
        handle = open(path, newline="", encoding="utf-8-sig")  # noqa: SIM115
    except OSError as err:
        raise TyreFileError(f"cannot read the file: {err.strerror}", file=path) from None
    with handle:
        yield handle, path


Table = tuple[list[str], list[list[str]], dict[str, np.ndarray]]


def read_table(handle: TextIO, name: str) -> Table:
    """Header, rows as written, and the numeric input columns (SI) of a CSV table."""
    try:
        lines = [(number, text) for number, text in enumerate(handle.read().splitlines(), 1)]
    except UnicodeDecodeError as err:
        raise TyreFileError(f"not UTF-8 text ({err.reason})", file=name) from None
    lines = [(n, t) for n, t in lines if t.strip() and not t.lstrip().startswith("#")]
    if not lines:
        raise TyreFileError("no header row: expected columns " + ",".join(REQUIRED), file=name)
    numbers = [n for n, _ in lines]
    rows = list(csv.reader(t for _, t in lines))
    header_line, header = numbers[0], [cell.strip() for cell in rows[0]]
    lower = [cell.lower() for cell in header]
    columns: dict[str, int] = {}
    for wanted in REQUIRED + OPTIONAL:
        hits = [i for i, cell in enumerate(lower) if cell == wanted.lower()]
        if len(hits) > 1:
            raise TyreFileError(f"column {wanted!r} appears {len(hits)} times",
                                file=name, line=header_line)
        if hits:
            columns[wanted] = hits[0]
        elif wanted in REQUIRED:
            raise TyreFileError(
                f"missing column {wanted!r} (header has: {', '.join(header) or 'nothing'}; "
                f"needed: {', '.join(REQUIRED)}, optional: {', '.join(OPTIONAL)})",
                file=name, line=header_line,
            )
    body, body_lines = rows[1:], numbers[1:]
    values = {key: np.empty(len(body)) for key in columns}
    for row_index, (row, line) in enumerate(zip(body, body_lines, strict=True)):
        if len(row) != len(header):
            raise TyreFileError(
                f"{len(row)} cells, the header has {len(header)}", file=name, line=line
            )
        for key, column in columns.items():
            cell = row[column].strip()
            try:
                number = float(cell)
            except ValueError:
                raise TyreFileError(f"{cell!r} is not a number", file=name, line=line,
                                    key=header[column]) from None
            if not math.isfinite(number):
                raise TyreFileError(f"{cell!r} is not a finite number", file=name, line=line,
                                    key=header[column])
            if key in POSITIVE and not number > 0.0:
                raise TyreFileError(f"{cell!r} is not a positive pressure (Pa)", file=name,
                                    line=line, key=header[column])
            values[key][row_index] = number
    return header, body, values


def _format(values: np.ndarray) -> list[str]:
    """Shortest text that reads back as the same float (``repr``), 0/1 for flags."""
    if values.dtype == bool:
        return np.where(values, "1", "0").tolist()
    return list(map(repr, (values.astype(float) + 0.0).tolist()))  # + 0.0: no "-0.0"


def _csv_line(cells: list[str]) -> str:
    """One CSV line; quoting only where a cell needs it (pass-through text columns)."""
    if any(any(c in cell for c in ',"\r\n') for cell in cells):
        buffer = io.StringIO()
        csv.writer(buffer, lineterminator="").writerow(cells)
        return buffer.getvalue()
    return ",".join(cells)


def write_table(
    out: TextIO, header: list[str], rows: list[list[str]], result: MFResult, everything: bool
) -> None:
    names = list(OUTPUTS)
    columns = [result[name] for name in names]
    if everything:
        for name in result.names():
            names.append(name)
            columns.append(result[name])
        for flag, values in result.clipped.as_dict().items():
            names.append(f"clipped_{flag}")
            columns.append(values)
    texts = [_format(np.asarray(c).reshape(-1)) for c in columns]
    out.write(_csv_line([*header, *names]) + "\n")
    plain = not any(c in cell for row in rows for cell in row for c in ',"\r\n')
    line = ",".join if plain else _csv_line
    out.writelines(line(row) + "," + ",".join(cells) + "\n"
                   for row, cells in zip(rows, zip(*texts, strict=True), strict=True))


def run(args: argparse.Namespace) -> int:
    from models import load_tyre

    tyre = load_tyre(args.tyre, model=args.model)
    with _open_in(args.input) as (handle, name):
        header, rows, values = read_table(handle, name)
    turn_slip = args.turn_slip or "phit" in values
    for column, takes in (("p", tyre.spec.takes_pressure),
                          ("phit", tyre.spec.takes_turn_slip)):
        if column in values and not takes:
            raise TyreFileError(f"column {column!r}: {tyre.model} does not take it "
                                f"({'inflation pressure' if column == 'p' else 'turn slip'})",
                                file=name)
    if args.turn_slip and not tyre.spec.takes_turn_slip:
        raise TyreFileError(f"--turn-slip: {tyre.model} has no turn-slip equations",
                            file=args.tyre)
    result = tyre.evaluate(
        values["Fz"], values["kappa"], values["alpha"], values["gamma"], values.get("Vx"),
        use_mode=args.use_mode, limits=not args.no_limits,
        **({"p": values["p"]} if "p" in values else {}),
        **({"phit": values["phit"]} if "phit" in values else {}),
        **({"turn_slip": True} if turn_slip else {}),
    )
    write_output(args.output, lambda out: write_table(out, header, rows, result, args.all))
    if tyre.warnings:
        say(f"{args.tyre}: {len(tyre.warnings)} warning(s) reading the tyre "
            f"(tyre-explorer check -v {args.tyre} lists them)")
    _report_clipping(args.tyre, result)
    return 0


def _report_clipping(tyre_name: str, result: MFResult) -> None:
    """One line on stderr when points were clipped or lifted off (stdout stays data)."""
    counts = result.clipped.counts()
    lifted = counts.pop("lift_off")
    clipped = {k: v for k, v in counts.items() if v}
    notes = []
    if clipped:
        detail = ", ".join(f"{k}: {v}" for k, v in clipped.items())
        notes.append(f"inputs outside the validity range were clipped ({detail})")
    if lifted:
        notes.append(f"{lifted} point(s) with Fz <= 0 give zero force")
    if notes:
        say(f"{tyre_name}: " + "; ".join(notes))
