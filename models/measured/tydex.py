"""TYDEX 1.3 (`.tdx`) measured tyre data: reader and writer.

A TYDEX file is a sequence of keyword blocks, each opened by a line ``**NAME``:
``**HEADER``, ``**COMMENTS``, ``**CONSTANTS``, ``**MEASURCHANNELS``, ``**MEASURDATA`` and
``**END``; ``**MODEL…`` blocks (model parameters) are read and kept, not used. Lines
starting with ``!`` are comments. Header, constant and channel lines have fixed columns:
name in columns 1–10, description in 11–40, unit in 41–50, then the values. A channel line
ends with its conversion factor and two offsets (defaults 1, 0, 0); the data block has one
row per point, one value per channel, in the order of the channel lines.

The conversion of a data value to the channel's unit (:func:`channel_value`) is
``value = (raw − measurement offset) · factor + physical offset``. This is the project's
reading, not a quotation: the TYDEX 1.3 text could not be consulted while this was
written. Why this order: a channel line describes a calibration chain, the way a
measured number is turned into a physical one — first the zero of the measuring device
is taken off (the measurement offset, in the units of the numbers as written: counts,
volts), then the difference is scaled to the channel's unit (the factor), then a
physical zero is added (the physical offset, in the channel's unit, e.g. a load cell's
preload). With the defaults (1, 0, 0) the values are taken as written, which is what the
files seen so far use. It is listed in docs/readings.md ("Measured data") and kept in
this one function, so confirming or changing it is one place.

``COORDSYS`` in the header names the axis system; the W-axis system is the project's ISO
axes. Another axis system is refused (its transformation needs the wheel's geometry).
Constants (``FZW``, ``INFLPRES``, …) stand in for channels the data block does not have.
"""

from __future__ import annotations

import io
import os
import re
from collections.abc import Mapping

import numpy as np

from models.errors import TyreFileError
from models.measured.channels import (
    CHANNELS,
    PROJECT_TO_TYDEX,
    TYDEX_NAMES,
    unit_factor,
)
from models.measured.chunks import Progress, load_block
from models.measured.data import MeasuredData, finalise, flipped_channels, read_source

# A number as a data file writes it (ASCII digits; nan and inf read, then dropped).
NUMBER = re.compile(r"[-+]?((\d+\.?\d*|\.\d+)([eE][-+]?\d+)?|inf|infinity|nan)",
                    re.IGNORECASE)
_BLOCK = re.compile(r"^\*\*\s*([A-Za-z][A-Za-z0-9_]*)")
_W_AXIS = re.compile(r"^\s*(iso[-_ ]?)?w([-_ ]?axis)?(\s+system)?\s*$", re.IGNORECASE)


def channel_value(raw: np.ndarray, factor: float, measurement_offset: float,
                  physical_offset: float) -> np.ndarray:
    """A TYDEX 1.3 channel's values in its unit from the numbers as written."""
    return (raw - measurement_offset) * factor + physical_offset


def _fixed(line: str) -> tuple[str, str, str, str]:
    """Name (1–10), description (11–40), unit (41–50) and the rest of a fixed-column line."""
    return line[:10].strip(), line[10:40].strip(), line[40:50].strip(), line[50:].strip()


def _numbers(text: str, count: int | None, what: str, name: str, line: int) -> list[float]:
    cells = text.split()
    if count is not None and len(cells) > count:
        raise TyreFileError(f"{what}: {len(cells)} numbers after column 50, at most {count} "
                            "expected (name 1–10, description 11–40, unit 41–50)",
                            file=name, line=line)
    out = []
    for cell in cells:
        try:
            out.append(float(cell))
        except ValueError:
            raise TyreFileError(f"{what}: {cell!r} is not a number (name 1–10, description "
                                "11–40, unit 41–50, then the values)", file=name,
                                line=line) from None
    return out


def read_tydex(source: str | os.PathLike[str] | bytes, *, name: str | None = None,
               convention: str = "iso", progress: Progress | None = None) -> MeasuredData:
    """Read a TYDEX 1.3 file (path or bytes) into SI, ISO-axis :class:`MeasuredData`
    (``progress(fraction)`` is called as the rows are parsed, see ``chunks``)."""
    flipped_channels(convention)
    raw, name = read_source(source, name, "<tydex>")
    if b"\0" in raw[:4096]:
        raise TyreFileError("binary data, not a TYDEX text file", file=name)
    text = raw.decode("latin-1")  # TYDEX is ASCII; latin-1 never fails and keeps columns
    text = text.replace("\r\n", "\n").replace("\r", "\n")
    lines = text.split("\n")
    if lines and lines[-1] == "":
        lines.pop()

    # Where each block starts: a search of the text, not a Python pass over 10⁶ data lines.
    blocks: list[tuple[str, int]] = []
    counted, line_index = 0, 0
    for match in re.finditer(r"(?m)^[ \t]*\*\*", text):
        line_index += text.count("\n", counted, match.start())
        counted = match.start()
        line = lines[line_index]
        keyword = _BLOCK.match(line.strip())
        if not keyword:
            raise TyreFileError(f"{line.strip()!r} is not a block keyword (**NAME)",
                                file=name, line=line_index + 1)
        blocks.append((keyword.group(1).upper(), line_index))
    if not blocks:
        raise TyreFileError("no TYDEX blocks (**HEADER, **MEASURCHANNELS, **MEASURDATA)",
                            file=name, line=1)
    spans: dict[str, tuple[int, int]] = {}
    kept: dict[str, str] = {}
    for position, (block, start) in enumerate(blocks):
        end = blocks[position + 1][1] if position + 1 < len(blocks) else len(lines)
        if block == "END":
            break
        if block.startswith("MODEL"):
            kept[block] = "\n".join(lines[start + 1:end])
            continue
        if block in spans:
            raise TyreFileError(f"block **{block} appears twice (first at line "
                                f"{spans[block][0]})", file=name, line=start + 1)
        spans[block] = (start + 1, end)  # 1-based keyword line; body is lines[start+1:end]
    for needed in ("MEASURCHANNELS", "MEASURDATA"):
        if needed not in spans:
            raise TyreFileError(f"no **{needed} block", file=name)

    def body(block: str) -> list[tuple[int, str]]:
        first, end = spans.get(block, (0, 0))
        return [(n + 1, lines[n]) for n in range(first, end)
                if lines[n].strip() and not lines[n].lstrip().startswith("!")]

    notes: list[str] = []
    header: dict[str, str] = {}
    for _line_no, line in body("HEADER"):
        key, _desc, _unit, _rest = _fixed(line)
        header[key.upper()] = line[40:].strip()
    coordsys = header.get("COORDSYS")
    if coordsys is None:
        notes.append(f"{name}: no COORDSYS in **HEADER: the W-axis system is assumed")
    elif not _W_AXIS.match(coordsys):
        line_no = next(n for n, t in body("HEADER") if _fixed(t)[0].upper() == "COORDSYS")
        raise TyreFileError(
            f"COORDSYS {coordsys!r}: only the W-axis system (the ISO axes the models use) "
            "is read; transform the data to W-axis first", file=name, line=line_no,
            key="COORDSYS")

    comments = "\n".join(lines[n] for n in range(*spans.get("COMMENTS", (0, 0))))
    constants: dict[str, float] = {}
    source_units: dict[str, str] = {}
    for line_no, line in body("CONSTANTS"):
        key, _desc, unit, rest = _fixed(line)
        values = _numbers(rest, None, f"constant {key}", name, line_no)
        channel = TYDEX_NAMES.get(key.upper())
        if channel is None:
            header.setdefault(key.upper(), rest)  # FNOMIN, NOMPRES, …: kept as written
            continue
        if len(values) != 1:
            raise TyreFileError(f"constant {key}: one value expected after column 50",
                                file=name, line=line_no, key=key)
        try:
            constants[channel] = values[0] * unit_factor(unit, channel)
        except ValueError as err:
            raise TyreFileError(str(err), file=name, line=line_no, key=key) from None
        source_units[channel] = f"{key} [{unit}] (constant)"

    # Channel lines: name, description, unit, factor, offsets.
    columns: list[tuple[str | None, float, float, float, float, str]] = []
    seen: dict[str, int] = {}
    for line_no, line in body("MEASURCHANNELS"):
        key, _desc, unit, rest = _fixed(line)
        if not key or " " in line[:10].strip():
            raise TyreFileError("a channel name fills columns 1–10 (one word)",
                                file=name, line=line_no)
        numbers = _numbers(rest, 3, f"channel {key}", name, line_no)
        factor, m_off, p_off = [*numbers, *(1.0, 0.0, 0.0)[len(numbers):]]
        if factor == 0.0:
            raise TyreFileError(f"channel {key}: conversion factor 0", file=name,
                                line=line_no, key=key)
        upper = key.upper()
        if upper in seen:
            raise TyreFileError(f"channel {key} is listed twice (first at line "
                                f"{seen[upper]})", file=name, line=line_no, key=key)
        seen[upper] = line_no
        channel = TYDEX_NAMES.get(upper)
        si = 1.0
        if channel is not None:
            try:
                si = unit_factor(unit, channel)
            except ValueError as err:
                raise TyreFileError(str(err), file=name, line=line_no, key=key) from None
            source_units[channel] = f"{key} [{unit}]"
        columns.append((channel, factor, m_off, p_off, si, key))

    first, end = spans["MEASURDATA"]
    while end > first and not lines[end - 1].strip():
        end -= 1  # blank lines before the next block
    text_block = "\n".join(lines[first:end])
    if "!" in text_block or "\n\n" in text_block:  # comments or blank lines among rows
        kept_rows = body("MEASURDATA")
        line_numbers = np.array([n for n, _ in kept_rows], dtype=np.int64)
        text_block = "\n".join(t for _, t in kept_rows)
    else:
        line_numbers = np.arange(first + 1, end + 1, dtype=np.int64)
    if not line_numbers.size:
        raise TyreFileError("**MEASURDATA has no rows", file=name, line=spans["MEASURDATA"][0])
    table, line_numbers = _parse_rows(text_block, line_numbers, len(columns), name, progress)
    channels: dict[str, np.ndarray] = {}
    for index, (channel, factor, m_off, p_off, si, _key) in enumerate(columns):
        if channel is None:
            continue
        channels[channel] = channel_value(table[:, index], factor, m_off, p_off) * si
    return finalise(name, channels, convention=convention, source_units=source_units,
                    constants=constants, lines=line_numbers, warnings=notes, header=header,
                    comments=comments, blocks=kept)


def _parse_rows(text: str, line_numbers: np.ndarray, width: int, name: str,
                progress: Progress | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The data block as an (n, width) float array: numpy's C parser on the whole text
    (it checks every row's width); only when that fails, a pass over the lines to name
    the first bad one. Non-ASCII text always takes the pass (Python's float() reads
    non-ASCII digits, which a TYDEX file has none of)."""
    rows = len(line_numbers)
    if "NOTAVAIL" in text.upper():
        text = re.sub(r"(?i)\bNOTAVAIL\b", "nan", text)
    if text.isascii():
        table = load_block(text, rows, width, None, progress)
        if table is not None:
            return table, line_numbers
    pairs = [(n, t) for n, t in zip(line_numbers.tolist(), text.split("\n"), strict=True)
             if t.strip()]  # slow path: find the row at fault (blank lines skipped)
    out = np.empty((len(pairs), width))
    for row, (line_no, line) in enumerate(pairs):
        cells = line.split()
        if len(cells) != width:
            raise TyreFileError(f"{len(cells)} values, **MEASURCHANNELS lists {width} "
                                "channels", file=name, line=line_no)
        for column, cell in enumerate(cells):
            if not NUMBER.fullmatch(cell):
                raise TyreFileError(f"{cell!r} is not a number", file=name, line=line_no)
            out[row, column] = float(cell)
    return out, np.array([n for n, _ in pairs], dtype=np.int64)


# --- writer ---------------------------------------------------------------------------
# Units written per channel (readable ones; read back through the same table).
_WRITE_UNITS = {"alpha": "deg", "gamma": "deg", "kappa": "-", "Fz": "N", "Fx": "N",
                "Fy": "N", "Mx": "Nm", "My": "Nm", "Mz": "Nm", "Vx": "km/h",
                "pressure": "kPa", "time": "s", "run": "-"}


_HEADER_TEXT = {"RELEASE": "Release of TYDEX-Format", "MEASID": "Measurement ID",
                "COORDSYS": "Coordinate system", "SUPPLIER": "Data supplier",
                "DATE": "Date of measurement", "CLCKTIME": "Clock time"}


def _line(name: str, description: str, unit: str, rest: str) -> str:
    return f"{name[:10]:<10}{description[:30]:<30}{unit[:10]:<10}{rest}"


def write_tydex(data: MeasuredData, *, convention: str = "iso",
                header: Mapping[str, str] | None = None, comments: str | None = None) -> str:
    """TYDEX 1.3 text of ``data`` (W-axis when ``convention`` is ``iso``; factor 1 and
    offsets 0; values with 17 significant digits, so it reads back equal)."""
    flipped_channels(convention)
    if convention != "iso":
        raise ValueError("TYDEX files are written in the W-axis system (convention 'iso')")
    out = io.StringIO()
    out.write("**HEADER\n")
    fields = {"RELEASE": "1.3", "MEASID": data.name, "COORDSYS": "W-axis",
              **{k: v for k, v in data.header.items() if k in ("SUPPLIER", "DATE",
                                                                 "CLCKTIME", "MEASID")},
              **(header or {})}
    fields["COORDSYS"] = "W-axis"
    for key, value in fields.items():
        out.write(_line(key, _HEADER_TEXT.get(key, key.title()), "", value).rstrip() + "\n")
    out.write("**COMMENTS\n")
    text = data.comments if comments is None else comments
    for line in text.splitlines():
        out.write(("" if line.startswith("!") else "! ") + line + "\n")
    columns = [c for c in CHANNELS if c in data.channels and c not in data.assumed
               and c not in data.constant]
    out.write("**CONSTANTS\n")
    for channel, value in data.constant.items():
        unit = _WRITE_UNITS[channel]
        out.write(_line(PROJECT_TO_TYDEX[channel], CHANNELS[channel].description, unit,
                        repr(float(value) / unit_factor(unit, channel))) + "\n")
    out.write("**MEASURCHANNELS\n")
    for channel in columns:
        out.write(_line(PROJECT_TO_TYDEX[channel], CHANNELS[channel].description,
                        _WRITE_UNITS[channel], "1 0 0") + "\n")
    out.write("**MEASURDATA\n")
    table = np.column_stack([data.channels[c] / unit_factor(_WRITE_UNITS[c], c)
                             for c in columns])
    np.savetxt(out, table, fmt="%.17g", delimiter=" ")
    for block, body in data.blocks.items():
        out.write(f"**{block}\n{body}\n" if body else f"**{block}\n")
    out.write("**END\n")
    return out.getvalue()
