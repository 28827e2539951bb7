"""Measured data as a text table (CSV, TSV) or a MATLAB ``.mat`` file of vectors.

Columns are recognised by name, case-insensitively: the project's names (``alpha``,
``kappa``, ``Fz``, … in SI units unless a unit is given), the TYDEX names (``SLIPANGL``, …)
and the names of common test-rig exports (``SA, SL, IA, FZ, FX, FY, MX, MY, MZ, V, P,
ET``). A text table may carry its units in the row below the header (``deg``, ``N``,
``N-m``, ``kph``, ``kPa``, …). A user mapping ``alpha=SA:deg,kappa=SL`` names any other
column and may set its unit. A rig or TYDEX name without a unit takes the rig exports'
customary unit (angles deg, forces N, moments N-m, speed kph, pressure kPa), said in the
warnings.
"""

from __future__ import annotations

import io
import os
from collections.abc import Mapping

import numpy as np

from models.errors import TyreFileError
from models.measured.channels import CHANNELS, RIG_NAMES, TYDEX_NAMES, unit_factor
from models.measured.chunks import Progress, load_block
from models.measured.data import MeasuredData, finalise, flipped_channels, read_source
from models.measured.tydex import NUMBER

# Customary units of rig exports, for a rig/TYDEX name written without a unit.
CUSTOMARY_UNITS = {"alpha": "deg", "gamma": "deg", "kappa": "-", "Fz": "N", "Fx": "N",
                   "Fy": "N", "Mx": "N-m", "My": "N-m", "Mz": "N-m", "Vx": "kph",
                   "pressure": "kPa", "time": "s", "run": "-"}

Mapping_ = Mapping[str, tuple[str, str | None]]


def _lookup(column: str) -> tuple[str, bool] | None:
    """(project channel, is_project_name) for a column name, or None."""
    key = column.strip()
    for name in CHANNELS:
        if key.lower() == name.lower():
            return name, True
    upper = key.upper()
    if upper in RIG_NAMES:
        return RIG_NAMES[upper], False
    if upper in TYDEX_NAMES:
        return TYDEX_NAMES[upper], False
    return None


def _assign(name: str, header: list[str], units: list[str] | None,
            mapping: Mapping_ | None, line: int | None
            ) -> tuple[dict[str, tuple[int, str]], list[str]]:
    """Column index and unit per project channel; notes on assumed units."""
    lower = [h.strip().lower() for h in header]
    chosen: dict[str, tuple[int, str]] = {}
    notes: list[str] = []
    for channel, (column, unit) in (mapping or {}).items():
        hits = [i for i, h in enumerate(lower) if h == column.lower()]
        if not hits:
            raise TyreFileError(f"mapping {channel}={column}: no column {column!r} (columns: "
                                f"{', '.join(header)})", file=name, line=line)
        index = hits[0]
        chosen[channel] = (index, unit if unit is not None
                           else (units[index] if units else CHANNELS[channel].si_unit))
    taken = {i for i, _ in chosen.values()}
    for index, column in enumerate(header):
        found = _lookup(column)
        if found is None or index in taken:
            continue
        channel, project = found
        if channel in chosen:
            if channel in (mapping or {}):
                continue  # the user's mapping names the column to use
            raise TyreFileError(f"columns {header[chosen[channel][0]]!r} and {column!r} "
                                f"both give {channel}; map one (e.g. {channel}={column})",
                                file=name, line=line)
        unit = units[index] if units else ""
        if not unit:
            if project:
                unit = CHANNELS[channel].si_unit
            else:
                unit = CUSTOMARY_UNITS[channel]
                notes.append(f"{name}: column {column} has no unit: {unit} assumed "
                             f"(give a units row or map it, e.g. {channel}={column}:{unit})")
        chosen[channel] = (index, unit)
    return chosen, notes


def _factors(name: str, chosen: dict[str, tuple[int, str]], header: list[str],
             line: int | None) -> dict[str, float]:
    out = {}
    for channel, (index, unit) in chosen.items():
        try:
            out[channel] = unit_factor(unit, channel)
        except ValueError as err:
            raise TyreFileError(str(err), file=name, line=line, key=header[index]) from None
    return out


def _is_number(cell: str) -> bool:
    try:
        float(cell)
    except ValueError:
        return False
    return True


def read_text_table(source: str | os.PathLike[str] | bytes, *, name: str | None = None,
                    mapping: Mapping_ | None = None, convention: str = "iso",
                    progress: Progress | None = None) -> MeasuredData:
    """Read a CSV / TSV table (header row, optional units row) into :class:`MeasuredData`
    (``progress(fraction)`` is called as the rows are parsed, see ``chunks``)."""
    flipped_channels(convention)
    raw, name = read_source(source, name, "<table>")
    if b"\0" in raw[:4096]:
        raise TyreFileError("binary data (NUL bytes), not a text table", file=name)
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as err:
        line = raw[:err.start].count(b"\n") + 1
        raise TyreFileError(f"not UTF-8 text ({err.reason})", file=name, line=line) from None
    lines = text.splitlines()
    # Skip leading blank lines and '#' comments; the first other line is the header.
    start = 0
    while start < len(lines) and (not lines[start].strip()
                                  or lines[start].lstrip().startswith("#")):
        start += 1
    if start == len(lines):
        raise TyreFileError("no header row", file=name, line=1)
    header_line = lines[start]
    delimiter = "\t" if "\t" in header_line else (";" if ";" in header_line
                                                  and "," not in header_line else ",")
    header = [cell.strip().strip('"').strip() for cell in header_line.split(delimiter)]
    if delimiter == "," and len(header) == 1 and len(header_line.split()) > 1:
        delimiter, header = None, header_line.split()  # whitespace-separated
    units: list[str] | None = None
    body_start = start + 1
    if body_start < len(lines):
        second = [c.strip().strip('"').strip() for c in _split(lines[body_start], delimiter)]
        if second and not any(_is_number(c) for c in second if c):
            units, body_start = second, body_start + 1
            if len(units) != len(header):
                raise TyreFileError(f"units row has {len(units)} cells, the header "
                                    f"{len(header)}", file=name, line=body_start)
    chosen, notes = _assign(name, header, units, mapping, start + 1)
    if not chosen:
        raise TyreFileError(
            "no known column (e.g. SA, SL, IA, FZ, FX, FY, MZ or alpha, kappa, gamma, Fz; "
            f"header has: {', '.join(header)}); map columns with e.g. alpha=SA:deg",
            file=name, line=start + 1)
    factors = _factors(name, chosen, header, body_start if units else start + 1)
    body = [(n + 1, lines[n]) for n in range(body_start, len(lines))
            if lines[n].strip() and not lines[n].lstrip().startswith("#")]
    if not body:
        raise TyreFileError("no data rows below the header", file=name, line=start + 1)
    table = _parse(body, delimiter, header, [i for i, _ in chosen.values()], name, progress)
    channels = {}
    for position, (channel, _) in enumerate(chosen.items()):
        channels[channel] = table[:, position] * factors[channel]
    source_units = {c: f"{header[i]} [{u or '-'}]" for c, (i, u) in chosen.items()}
    line_numbers = np.fromiter((n for n, _ in body), dtype=np.int64, count=len(body))
    return finalise(name, channels, convention=convention, source_units=source_units,
                    lines=line_numbers, warnings=notes)


def _split(line: str, delimiter: str | None) -> list[str]:
    return line.split(delimiter) if delimiter else line.split()


def _parse(body: list[tuple[int, str]], delimiter: str | None, header: list[str],
           wanted: list[int], name: str, progress: Progress | None = None) -> np.ndarray:
    """The wanted columns as floats: numpy's C parser on the whole body (it checks every
    row's width) when the text is plain ASCII; else, or when it fails, a pass over the
    lines (empty cells NaN) naming the first bad cell."""
    width = len(header)
    text = "\n".join(t for _, t in body)
    if text.isascii() and '"' not in text:
        # None for an empty or bad cell, or a row of another width: said below
        table = load_block(text, len(body), width, delimiter, progress)
        if table is not None:
            return table[:, wanted]
    out = np.empty((len(body), len(wanted)))
    for row, (line_no, line) in enumerate(body):
        cells = _split(line, delimiter)
        if len(cells) != width:
            raise TyreFileError(f"{len(cells)} cells, the header has {width}", file=name,
                                line=line_no)
        for position, index in enumerate(wanted):
            cell = cells[index].strip().strip('"').strip()
            if not cell or cell.lower() in ("nan", "na", "notavail"):
                out[row, position] = np.nan
                continue
            if not NUMBER.fullmatch(cell):
                raise TyreFileError(f"{cell!r} is not a number", file=name, line=line_no,
                                    key=header[index])
            out[row, position] = float(cell)
    return out


def read_mat(source: str | os.PathLike[str] | bytes, *, name: str | None = None,
             mapping: Mapping_ | None = None, convention: str = "iso",
             progress: Progress | None = None) -> MeasuredData:
    """A MATLAB v5/v7 ``.mat`` file holding the channels as vectors of one length
    (``progress`` hears only 1.0, once it is read: scipy reads it in one call)."""

    import scipy.io

    flipped_channels(convention)
    raw, name = read_source(source, name, "<mat>")
    if raw[:19] == b"MATLAB 7.3 MAT-file" or raw[512:516] == b"\x89HDF":
        raise TyreFileError("a MATLAB v7.3 (HDF5) file: not supported; save it with "
                            "save(..., '-v7') in MATLAB", file=name)
    try:
        content = scipy.io.loadmat(io.BytesIO(raw), squeeze_me=True)
    except NotImplementedError:
        raise TyreFileError("a MATLAB v7.3 (HDF5) file: not supported; save it with "
                            "save(..., '-v7') in MATLAB", file=name) from None
    except Exception as err:  # scipy raises several types for a damaged file
        raise TyreFileError(f"not a readable MATLAB v5/v7 file: {err}", file=name) from None
    variables = {k: v for k, v in content.items() if not k.startswith("__")}
    header = list(variables)
    chosen, notes = _assign(name, header, None, mapping, None)
    factors = _factors(name, chosen, header, None)
    channels: dict[str, np.ndarray] = {}
    length = None
    for channel, (index, _unit) in chosen.items():
        key = header[index]
        try:
            values = np.asarray(variables[key], dtype=float).reshape(-1)
        except (TypeError, ValueError):
            raise TyreFileError(f"variable {key} is not numeric", file=name, key=key) from None
        if length is not None and values.size != length:
            raise TyreFileError(f"variable {key} has {values.size} values, the others "
                                f"{length}", file=name, key=key)
        length = values.size
        channels[channel] = values * factors[channel]
    if not channels:
        raise TyreFileError(f"no known variable (e.g. SA, SL, IA, FZ, FX, FY, MZ); the file "
                            f"has: {', '.join(header) or 'none'}", file=name)
    if progress is not None:
        progress(1.0)
    source_units = {c: f"{header[i]} [{u or '-'}]" for c, (i, u) in chosen.items()}
    return finalise(name, channels, convention=convention, source_units=source_units,
                    warnings=notes)
