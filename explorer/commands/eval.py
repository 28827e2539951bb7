"""`tyre-explorer eval TYRE --input IN.csv --output OUT.csv`: the steady-state model on a table.

The input is a CSV file with a header row naming at least the columns ``Fz``, ``kappa``,
``alpha`` and ``gamma`` (SI: N, -, rad, rad) and optionally ``Vx`` (m/s, default the file's
LONGVL) and, for models that take them (MF-Tyre 6.x), ``p`` (inflation pressure, Pa,
default INFLPRES) and ``phit`` (turn slip φ_t, 1/m; used with ``--turn-slip`` only, which
switches the turn-slip equations on: they change the result even at φ_t = 0, so a
column of zeros does not switch them on; a non-zero φ_t without the switch is refused).
Names match case-insensitively; other columns are passed through; blank lines and lines
starting with ``#`` are skipped. The output repeats the input columns as written and adds
``Fx, Fy, Fz_out, Mx, My, Mz`` (an output whose name is an input column's gets ``_out``:
each column once; with ``--all`` also every intermediate by name and the validity-range
flags ``clipped_*`` as 0/1). ``-`` is standard input or output. A bad cell or a missing
column is reported as ``FILE:LINE: message`` (exit status 2).
"""

from __future__ import annotations

import argparse
import collections
import csv
import io
import itertools
import math
import re
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from fractions import Fraction
from typing import TextIO

import numpy as np

from explorer.commands.common import (
    add_command,
    add_model,
    add_no_limits,
    add_output,
    add_tyre,
    check_output,
    say,
    use_mode_arg,
    write_output,
)
from models.errors import TyreFileError
from models.result import LOW_LOAD_SCALED, OUTPUTS, MFResult
from models.tir.numbers import NUMBER, is_number, to_si
from models.tir.reader import not_a_number_hint

_ONE = Fraction(1)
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


# A column of a block that is all numbers (the .tir rule, blanks around them allowed):
# one linear match instead of a check per cell.
_COLUMN_RE = re.compile(rf"[ \t]*{NUMBER}[ \t]*(?:\n[ \t]*{NUMBER}[ \t]*)*")
_FORTRAN_EXPONENT = str.maketrans("dD", "ee")
# Rows evaluated and written at a time: memory stays bounded (a few MB) for any input.
BLOCK_ROWS = 5_000


class _Table:
    """A CSV table read block by block: the header, then (rows as written, the numeric
    input columns in SI, the line number of each row) per block."""

    def __init__(self, handle: TextIO, name: str) -> None:
        self.name = name
        self._lines = self._data_lines(handle)
        first = next(self._lines, None)
        if first is None:
            raise TyreFileError("no header row: expected columns " + ",".join(REQUIRED),
                                file=name)
        header_line, cells = first
        self.header = [cell.strip() for cell in cells]
        lower = [cell.lower() for cell in self.header]
        self.columns: dict[str, int] = {}
        for wanted in REQUIRED + OPTIONAL:
            hits = [i for i, cell in enumerate(lower) if cell == wanted.lower()]
            if len(hits) > 1:
                raise TyreFileError(f"column {wanted!r} appears {len(hits)} times",
                                    file=name, line=header_line)
            if hits:
                self.columns[wanted] = hits[0]
            elif wanted in REQUIRED:
                raise TyreFileError(
                    f"missing column {wanted!r} (header has: "
                    f"{', '.join(self.header) or 'nothing'}; needed: {', '.join(REQUIRED)}, "
                    f"optional: {', '.join(OPTIONAL)})", file=name, line=header_line,
                )

    def _data_lines(self, handle: TextIO) -> Iterator[tuple[int, list[str]]]:
        """(line number, cells) of the lines that are neither blank nor ``#`` comments."""
        numbers: collections.deque[int] = collections.deque()

        def texts() -> Iterator[str]:
            for number, text in enumerate(handle, 1):
                if text.strip() and not text.lstrip().startswith("#"):
                    numbers.append(number)
                    yield text

        try:
            for cells in csv.reader(texts()):
                yield numbers.popleft(), cells
        except UnicodeDecodeError as err:
            raise TyreFileError(f"not UTF-8 text ({err.reason})", file=self.name) from None
        except csv.Error as err:
            raise TyreFileError(f"not CSV: {err}", file=self.name) from None

    def blocks(self, size: int = BLOCK_ROWS
               ) -> Iterator[tuple[list[list[str]], dict[str, np.ndarray], list[int]]]:
        while True:
            chunk = list(itertools.islice(self._lines, size))
            if not chunk:
                return
            yield self._parse(chunk)

    def _parse(self, chunk: list[tuple[int, list[str]]]
               ) -> tuple[list[list[str]], dict[str, np.ndarray], list[int]]:
        name, header = self.name, self.header
        width = len(header)
        for line, row in chunk:
            if len(row) != width:
                raise TyreFileError(f"{len(row)} cells, the header has {width}", file=name,
                                    line=line)
        values = {}
        for key, column in self.columns.items():
            cells = [row[column] for _, row in chunk]
            joined = "\n".join(cells)
            if _COLUMN_RE.fullmatch(joined):  # all numbers: one conversion for the block
                with np.errstate(over="ignore"):
                    array = np.array(joined.translate(_FORTRAN_EXPONENT).split("\n"),
                                     dtype=float)
                if np.isfinite(array).all():
                    values[key] = array
                    continue
            values[key] = np.array([_cell_number(cell, name, line, header[column])
                                    for cell, (line, _) in zip(cells, chunk, strict=True)])
        for key in POSITIVE:
            if key in values and not (values[key] > 0.0).all():
                i = int(np.argmax(~(values[key] > 0.0)))
                raise TyreFileError(f"{chunk[i][1][self.columns[key]].strip()!r} is not a "
                                    "positive pressure (Pa)", file=name, line=chunk[i][0],
                                    key=header[self.columns[key]])
        return [row for _, row in chunk], values, [line for line, _ in chunk]


def _cell_number(text: str, name: str, line: int, column: str) -> float:
    cell = text.strip()
    if cell.lower().lstrip("+-") in ("nan", "inf", "infinity"):
        raise TyreFileError(f"{cell!r} is not a finite number", file=name, line=line,
                            key=column)
    # The .tir number reader's rule: ASCII digits, a point, an exponent; no "4_000", no
    # Arabic-Indic digits, no "0x10" (float() would take some of them).
    if not is_number(cell):
        raise TyreFileError(f"{cell[:30]!r} is not a number{not_a_number_hint(cell)}",
                            file=name, line=line, key=column)
    try:
        number = to_si(cell, _ONE)
    except OverflowError:
        number = math.inf
    if not math.isfinite(number):
        raise TyreFileError(f"{cell!r} is not a finite number", file=name, line=line,
                            key=column)
    return number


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


def out_name(name: str, taken: set[str]) -> str:
    """An output column's name: ``NAME_out`` where the input has a column ``name`` (the
    output Fz is ``Fz_out`` beside the input Fz), so each column appears once and the
    output can be read back as an input."""
    return f"{name}_out" if name.lower() in taken else name


def output_names(header: list[str], result: MFResult, everything: bool
                 ) -> tuple[list[str], list[str]]:
    """(column names written, the result's names they hold)."""
    taken = {name.lower() for name in header}
    sources = list(OUTPUTS)
    if everything:
        sources += list(result.names())
        sources += [f"clipped_{flag}" for flag in result.clipped.as_dict()]
    return [out_name(name, taken) for name in sources], sources


def write_rows(out: TextIO, rows: list[list[str]], result: MFResult, sources: list[str]
               ) -> None:
    flags = result.clipped.as_dict()
    columns = [flags[name[len("clipped_"):]] if name.startswith("clipped_") else result[name]
               for name in sources]
    texts = [_format(np.broadcast_to(np.asarray(c), result.shape).reshape(-1))
             for c in columns]
    joined = "\x00".join(map("\x00".join, rows))
    plain = not any(c in joined for c in ',"\r\n')
    line = ",".join if plain else _csv_line
    out.writelines(line(row) + "," + ",".join(cells) + "\n"
                   for row, cells in zip(rows, zip(*texts, strict=True), strict=True))


def run(args: argparse.Namespace) -> int:
    from models import load_tyre

    check_output(args.output, [args.tyre, args.input], args.force)
    tyre = load_tyre(args.tyre, model=args.model, strict=not args.lenient)
    counts: dict[str, int] = {}
    low_load = LOW_LOAD_SCALED
    bad_lines: list[int] = []
    with _open_in(args.input) as (handle, name):
        table = _Table(handle, name)
        extra = _model_inputs(tyre, table.columns, args, name)

        def evaluate_and_write(out: TextIO) -> None:
            nonlocal low_load
            names: list[str] | None = None
            sources: list[str] = []
            for rows, values, lines in table.blocks():
                _check_phit(values, lines, bool(extra), name)
                columns: dict[str, np.ndarray] = {k: values[k] for k in ("p", "phit")
                                                  if k in values and (k == "p" or extra)}
                with np.errstate(all="ignore"):
                    result = tyre.evaluate(
                        values["Fz"], values["kappa"], values["alpha"], values["gamma"],
                        values.get("Vx"), use_mode=args.use_mode, limits=not args.no_limits,
                        p=columns.get("p"), phit=columns.get("phit"),
                        turn_slip=extra.get("turn_slip", False),
                    )
                if names is None:
                    names, sources = output_names(table.header, result, args.all)
                    out.write(_csv_line([*table.header, *names]) + "\n")
                finite = np.ones(result.shape, dtype=bool)
                for key in OUTPUTS:
                    finite &= np.isfinite(np.asarray(result[key], dtype=float))
                bad_lines.extend(np.asarray(lines)[~finite.reshape(-1)].tolist())
                for key, value in result.clipped.counts().items():
                    counts[key] = counts.get(key, 0) + value
                low_load = result.clipped.low_load
                write_rows(out, rows, result, sources)
            if names is None:  # a header and no rows: the header of the output alone
                taken = {n.lower() for n in table.header}
                out.write(_csv_line([*table.header,
                                     *(out_name(n, taken) for n in OUTPUTS)]) + "\n")

        write_output(args.output, evaluate_and_write)
    if tyre.warnings:
        flags = " --lenient" if args.lenient else ""
        flags += f" --model {str(args.model)!r}" if args.model is not None else ""
        say(f"{args.tyre}: {len(tyre.warnings)} warning(s) reading the tyre "
            f"(tyre-explorer check -v{flags} {args.tyre} lists them)")
    _report_clipping(args.tyre, counts, low_load)
    if bad_lines:
        shown = ", ".join(map(str, bad_lines[:10])) + (" ..." if len(bad_lines) > 10 else "")
        why = ("inputs outside the file's validity range with --no-limits" if args.no_limits
               else "the model overflows there")
        say(f"{args.input}: {len(bad_lines)} row(s) give NaN or inf outputs (lines {shown}): "
            f"{why}")
    return 0


def _model_inputs(tyre, columns, args: argparse.Namespace, name: str) -> dict[str, bool]:
    """The turn-slip switch for the model; a ``p``/``phit`` column or ``--turn-slip`` for a
    model that does not take it is refused (never ignored)."""
    for column, takes, what in (("p", tyre.spec.takes_pressure, "inflation pressure"),
                                ("phit", tyre.spec.takes_turn_slip, "turn slip")):
        if column in columns and not takes:
            raise TyreFileError(f"column {column!r}: {tyre.model} does not take it ({what})",
                                file=name)
    if args.turn_slip and not tyre.spec.takes_turn_slip:
        raise TyreFileError(f"--turn-slip: {tyre.model} has no turn-slip equations",
                            file=args.tyre)
    return {"turn_slip": True} if args.turn_slip else {}


def _check_phit(values: dict[str, np.ndarray], lines, turn_slip: bool, name: str) -> None:
    """A non-zero φ_t with the turn-slip equations off would be ignored: refused instead."""
    phit = values.get("phit")
    if turn_slip or phit is None:
        return
    nonzero = np.flatnonzero(np.asarray(phit) != 0.0)
    if nonzero.size:
        raise TyreFileError("column 'phit' is not zero here but the turn-slip equations are "
                            "off: add --turn-slip (or leave the column out)", file=name,
                            line=int(np.asarray(lines)[nonzero[0]]))


def _report_clipping(tyre_name: str, counts: dict[str, int],
                     low_load: str = LOW_LOAD_SCALED) -> None:
    """One line on stderr when points were clipped or lifted off (stdout stays data);
    ``low_load``: what the model does below FZMIN (``Clipped.low_load``)."""
    counts = dict(counts)
    lifted = counts.pop("lift_off", 0)
    low = counts.pop("Fz_low", 0)  # not a clip in every model: its own wording
    clipped = {k: v for k, v in counts.items() if v}
    notes = []
    if clipped:
        detail = ", ".join(f"{k}: {v}" for k, v in clipped.items())
        notes.append(f"inputs outside the validity range were clipped ({detail})")
    if low:
        notes.append(f"{low} point(s) with 0 < Fz < FZMIN: {low_load}")
    if lifted:
        notes.append(f"{lifted} point(s) with Fz <= 0 give zero force")
    if notes:
        say(f"{tyre_name}: " + "; ".join(notes))
