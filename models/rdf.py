"""2-D road property files (`.rdf`): the manual's polyline roads and parametric obstacles.

The manual ("Road Property File Example") gives the road height as a function of travelled
distance in a TeimOrbit file: [MDI_HEADER], [UNITS], [MODEL] with ``METHOD = '2D'`` and
``ROAD_TYPE = 'poly_line'``, [PARAMETERS] with OFFSET, ROTATION_ANGLE_XY_PLANE and MU, and an
``(XZ_DATA)`` block of rows ``x z_left z_right``. A road file holds left and right track
data; the tyre's role in the vehicle selects the track.

Besides 'poly_line' this module reads road types of its own, so that a test obstacle needs
no hand-written polyline (all lengths in the file's [UNITS] LENGTH):

=============  =========================================================================
ROAD_TYPE      [PARAMETERS]
=============  =========================================================================
'flat'         (none): height 0 everywhere
'cleat'        HEIGHT, LENGTH, START, BEVEL (optional, 0): a block across the road whose
               base runs from START to START + LENGTH; BEVEL is the horizontal length of
               each chamfered edge (0: vertical edges), so the top is LENGTH − 2·BEVEL long
'plank'        as 'cleat'; the name of the wider, flat-topped board (e.g. 100 mm wide)
'step'         HEIGHT, START, LENGTH (optional): up by HEIGHT at START and, with LENGTH,
               back down at START + LENGTH; a negative HEIGHT steps down first
=============  =========================================================================

OFFSET (a vertical shift of the whole road, as in the MSC ADAMS road files) is added to
every height; ROTATION_ANGLE_XY_PLANE (the road's heading) and MU (the friction scale) are
kept for the models that need them.

Heights between polyline points are interpolated linearly and held constant beyond the
first and last point. A vertical edge is two rows with the same x; at exactly that x the
road has the height *after* the edge (heights are right-continuous), so a cleat from
START to START + LENGTH is high on [START, START + LENGTH).
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

import numpy as np

from models.errors import TyreFileError
from models.tir.lexer import MAX_LINES, check_line_length, section_name, split_lines
from models.tir.numbers import is_number, to_si
from models.tir.unit_names import unit_factor

Value = float | str

ROAD_TYPES = ("poly_line", "flat", "cleat", "plank", "step")
_ALIASES = {"polyline": "poly_line", "poly-line": "poly_line"}

# Sanity bounds of a road for a tyre (SI): beyond them a value is a typo or an attack
# (a cleat of 1e300 mm; a START of 1e15 m would be sampled for ever).
MAX_DISTANCE = 1e5  # m: |x|, START, LENGTH, BEVEL (100 km of road)
MAX_HEIGHT = 10.0  # m: |z|, HEIGHT, OFFSET
_LIMITS = {
    "START": (MAX_DISTANCE, f"a road distance is at most {MAX_DISTANCE:g} m"),
    "LENGTH": (MAX_DISTANCE, f"a road distance is at most {MAX_DISTANCE:g} m"),
    "BEVEL": (MAX_DISTANCE, f"a road distance is at most {MAX_DISTANCE:g} m"),
    "HEIGHT": (MAX_HEIGHT, f"a road height is at most {MAX_HEIGHT:g} m"),
    "OFFSET": (MAX_HEIGHT, f"a road height is at most {MAX_HEIGHT:g} m"),
}

# [PARAMETERS] keys per road type that are lengths (converted with [UNITS] LENGTH).
_LENGTH_KEYS = {"OFFSET", "HEIGHT", "LENGTH", "START", "BEVEL"}
_ANGLE_KEYS = {"ROTATION_ANGLE_XY_PLANE"}
_REQUIRED = {
    "cleat": ("HEIGHT", "LENGTH", "START"),
    "plank": ("HEIGHT", "LENGTH", "START"),
    "step": ("HEIGHT", "START"),
}
_OPTIONAL = {"cleat": ("BEVEL",), "plank": ("BEVEL",), "step": ("LENGTH",)}
_COMMON = ("OFFSET", "ROTATION_ANGLE_XY_PLANE", "MU")

# [UNITS] key -> quantity of models.tir.unit_names (the one list of unit names).
_UNIT_QUANTITY = {"LENGTH": "length", "ANGLE": "angle", "FORCE": "force", "MASS": "mass",
                  "TIME": "time"}


@dataclass(frozen=True, eq=False)
class Road:
    """A 2-D road: height along travelled distance for the left and right track (SI)."""

    name: str
    road_type: str  # one of ROAD_TYPES
    x: np.ndarray  # travelled distance of the polyline points, non-decreasing [m]
    z_left: np.ndarray  # heights of the left track at x (without OFFSET) [m]
    z_right: np.ndarray  # heights of the right track at x (without OFFSET) [m]
    mu: float = 1.0  # [PARAMETERS] MU: road friction scale
    offset: float = 0.0  # [PARAMETERS] OFFSET: vertical shift added to every height [m]
    rotation: float = 0.0  # [PARAMETERS] ROTATION_ANGLE_XY_PLANE [rad]
    parameters: Mapping[str, Value] = field(default_factory=dict)  # [PARAMETERS], SI
    units: Mapping[str, str] = field(default_factory=dict)  # [UNITS] as written
    comments: tuple[str, ...] = ()  # the (COMMENTS) block's strings
    warnings: tuple[str, ...] = ()  # "FILE:LINE: message"
    text: str = ""  # the file's text, for display

    def __post_init__(self) -> None:
        for name in ("x", "z_left", "z_right"):
            array = np.array(getattr(self, name), dtype=float)
            array.setflags(write=False)
            object.__setattr__(self, name, array)
        if not (self.x.shape == self.z_left.shape == self.z_right.shape) or self.x.ndim != 1:
            raise ValueError("x, z_left and z_right must be 1-D arrays of one length")
        if self.x.size == 0:
            raise ValueError("a road needs at least one point")
        if np.any(np.diff(self.x) < 0):
            raise ValueError("road x must be non-decreasing")

    def height(self, s: np.ndarray | float, track: str = "left") -> np.ndarray:
        """Road height at travelled distance ``s`` (vectorised; OFFSET included) [m].

        Linear between points, held beyond the ends, right-continuous at vertical edges.
        """
        z = self._track(track)
        s = np.asarray(s, dtype=float)
        # Index of the last point at or before s: at a vertical edge (equal x) this is
        # the point after the edge, which makes the height right-continuous.
        i = np.searchsorted(self.x, s, side="right") - 1
        lo = np.clip(i, 0, self.x.size - 1)
        hi = np.clip(i + 1, 0, self.x.size - 1)
        # Before the first and after the last point lo == hi: dx = 0 holds the end value.
        dx = self.x[hi] - self.x[lo]
        t = np.where(dx > 0, (s - self.x[lo]) / np.where(dx > 0, dx, 1.0), 0.0)
        return np.asarray(z[lo] + t * (z[hi] - z[lo]) + self.offset)

    def _track(self, track: str) -> np.ndarray:
        if track == "left":
            return self.z_left
        if track == "right":
            return self.z_right
        raise ValueError(f"track must be 'left' or 'right', not {track!r}")

    @property
    def feature_range(self) -> tuple[float, float] | None:
        """Where the road is not level: (first, last) x of a height change, or None."""
        changes = np.flatnonzero(
            (np.diff(self.z_left) != 0) | (np.diff(self.z_right) != 0)
        )
        if changes.size == 0:
            return None
        return float(self.x[changes[0]]), float(self.x[changes[-1] + 1])


# --- Python constructors: each writes the .rdf text and reads it, so a constructed road
# and the same road in a file are one code path.
def flat(*, mu: float = 1.0, name: str = "flat") -> Road:
    """A level road at height 0."""
    return _parametric("flat", {}, mu, "a flat road", name)


def cleat(height: float, length: float, start: float = 1.0, bevel: float = 0.0, *,
          mu: float = 1.0, name: str | None = None) -> Road:
    """A cleat of ``height`` whose base runs from ``start`` to ``start + length`` [m]."""
    title = f"cleat {_mm(height)} mm high, {_mm(length)} mm long at {start:g} m"
    return _parametric("cleat", _raised(height, length, start, bevel), mu, title, name)


def plank(height: float, length: float, start: float = 1.0, bevel: float = 0.0, *,
          mu: float = 1.0, name: str | None = None) -> Road:
    """A plank (a wide cleat) of ``height``, ``length`` wide along the road [m]."""
    title = f"plank {_mm(length)} mm wide, {_mm(height)} mm high at {start:g} m"
    return _parametric("plank", _raised(height, length, start, bevel), mu, title, name)


def step(height: float, start: float = 1.0, length: float | None = None, *,
         mu: float = 1.0, name: str | None = None) -> Road:
    """A step of ``height`` at ``start``; with ``length``, back down at ``start + length``."""
    params: dict[str, float] = {"HEIGHT": height, "START": start}
    title = f"step {_mm(height)} mm at {start:g} m"
    if length is not None:
        params["LENGTH"] = length
        title += f", back at {start + length:g} m"
    return _parametric("step", params, mu, title, name)


def _raised(height: float, length: float, start: float, bevel: float) -> dict[str, float]:
    """The parameters of a cleat or a plank (the two share them)."""
    return {"HEIGHT": height, "LENGTH": length, "START": start, "BEVEL": bevel}


def _parametric(road_type: str, params: Mapping[str, float], mu: float, title: str,
                name: str | None) -> Road:
    """The road of this ROAD_TYPE, read back from its .rdf text (named ``title`` unless
    ``name`` is given)."""
    return read_rdf(_parametric_text(road_type, params, mu, title), name=name or title)


def _mm(value: float) -> str:
    return f"{value * 1000:g}"


def _parametric_text(road_type: str, params: Mapping[str, float], mu: float,
                     title: str) -> str:
    lines = [
        "[MDI_HEADER]",
        "FILE_TYPE = 'rdf'",
        "FILE_VERSION = 5.00",
        "FILE_FORMAT = 'ASCII'",
        "(COMMENTS)",
        "{comment_string}",
        f"'{title}'",
        "[UNITS]",
        "LENGTH = 'meter'",
        "ANGLE = 'radian'",
        "[MODEL]",
        "METHOD = '2D'",
        f"ROAD_TYPE = '{road_type}'",
        "[PARAMETERS]",
        "OFFSET = 0",
        "ROTATION_ANGLE_XY_PLANE = 0",
        f"MU = {float(mu)!r}",
        *(f"{key} = {float(value)!r}" for key, value in params.items()),
    ]
    return "\n".join(lines) + "\n"


# --- reading ---------------------------------------------------------------------
# Lines, section headers, numbers and the limits on them are the `.tir` reader's
# (models/tir/lexer.py, models/tir/numbers.py): one TeimOrbit reading, linear in the input.
_BLOCK_RE = re.compile(r"\(\s*([A-Za-z0-9_]+)\s*\)")
_KEY_RE = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)\s*=(.*)")


@dataclass
class _Entry:
    value: Value
    line: int
    text: str = ""  # a number's text, converted exactly with its unit factor


@dataclass
class _Parsed:
    sections: dict[str, dict[str, _Entry]] = field(default_factory=dict)
    section_lines: dict[str, int] = field(default_factory=dict)
    blocks: dict[str, list[tuple[int, list[str]]]] = field(default_factory=dict)
    block_lines: dict[str, int] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)


def read_rdf(path_or_text: str | Path | bytes, *, name: str | None = None) -> Road:
    """Read a 2-D road file; bad input raises :class:`TyreFileError` with file and line.

    ``path_or_text`` is a path, the file's bytes, or its text (a string with a newline).
    """
    text, file = _load(path_or_text, name)
    parsed = _parse(text, file)
    return _build(parsed, text, file)


def _load(source: str | Path | bytes, name: str | None) -> tuple[str, str]:
    if isinstance(source, bytes):
        return _decode(source), name or "<road>"
    if isinstance(source, str) and ("\n" in source or "\r" in source):
        return source, name or "<road>"
    path = Path(source)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise TyreFileError(f"cannot read road file: {exc.strerror}", file=str(path)) from None
    return _decode(data), name or path.name


def _decode(data: bytes) -> str:
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError:
        return data.decode("latin-1")


def _strip_comment(text: str) -> str:
    """``text`` without a trailing ``$``/``!`` comment (quotes protect their content)."""
    quote = ""
    for i, char in enumerate(text):
        if quote:
            if char == quote:
                quote = ""
        elif char in "'\"":
            quote = char
        elif char in "$!":
            return text[:i]
    return text


def _value(raw: str, file: str, line: int, section: str, key: str) -> Value:
    raw = raw.strip()
    if not raw:
        raise TyreFileError("has no value", file=file, line=line, section=section, key=key)
    if raw[0] in "'\"":
        if len(raw) < 2 or raw[-1] != raw[0]:
            raise TyreFileError(f"string value {raw!r} is not closed", file=file, line=line,
                                section=section, key=key)
        return raw[1:-1]
    if is_number(raw):
        return _si(raw, Fraction(1), file=file, line=line, section=section, key=key)
    return raw  # an unquoted word


def _si(number: str, factor: Fraction, *, file: str, line: int, section: str | None = None,
        key: str | None = None) -> float:
    """File text × unit factor, multiplied exactly and rounded once (1100 mm → 1.1 m)."""
    try:
        return to_si(number, factor)
    except OverflowError:
        raise TyreFileError(f"number {number[:30]!r} is out of range", file=file, line=line,
                            section=section, key=key) from None


def _parse(text: str, file: str) -> _Parsed:
    parsed = _Parsed()
    section: str | None = None
    block: str | None = None
    for number, (raw, _) in enumerate(split_lines(text), start=1):
        if number > MAX_LINES:
            raise TyreFileError(f"more than {MAX_LINES} lines: not a road property file",
                                file=file, line=number)
        stripped = raw.strip()
        if not stripped or stripped[0] in "$!":
            continue
        check_line_length(number, raw, file)
        content = _strip_comment(raw).strip()
        if (name := section_name(content)) is not None:
            section = name
            block = None
            if section in parsed.sections:
                parsed.warnings.append(
                    f"{file}:{number}: section [{section}] repeated; its keys are merged"
                )
            parsed.sections.setdefault(section, {})
            parsed.section_lines.setdefault(section, number)
            continue
        if (m := _BLOCK_RE.fullmatch(content)) is not None:
            block = m.group(1).upper()
            if block in parsed.blocks:
                raise TyreFileError(f"block ({block}) appears twice", file=file, line=number)
            parsed.blocks[block] = []
            parsed.block_lines[block] = number
            continue
        if (m := _KEY_RE.fullmatch(content)) is not None:
            if section is None:
                raise TyreFileError("key before any [SECTION]", file=file, line=number,
                                    key=m.group(1).upper())
            block = None
            key = m.group(1).upper()
            value = _value(m.group(2), file, number, section, key)
            if key in parsed.sections[section]:
                first = parsed.sections[section][key].line
                parsed.warnings.append(
                    f"{file}:{number}: [{section}] {key} repeated (first on line {first}); "
                    "the last one is used"
                )
            parsed.sections[section][key] = _Entry(value, number, m.group(2).strip())
            continue
        if content.startswith("{"):
            if block is None or not content.endswith("}"):
                raise TyreFileError(f"unexpected table header {content[:40]!r}", file=file,
                                    line=number)
            continue  # the column names of a block ({comment_string}, {x z_l z_r})
        if block is not None:
            parsed.blocks[block].append((number, content.split()))
            continue
        shown = content if len(content) <= 40 else content[:37] + "..."
        raise TyreFileError(
            f"not a line of a road property file: {shown!r} (expected [SECTION], "
            "KEY = value, (BLOCK), a data row or a $ comment)",
            file=file, line=number,
        )
    if not parsed.sections:
        raise TyreFileError("no [SECTION] found: not a road property file", file=file)
    return parsed


def _entry(parsed: _Parsed, section: str, key: str) -> _Entry | None:
    return parsed.sections.get(section, {}).get(key)


def _unit_factors(parsed: _Parsed, file: str) -> tuple[dict[str, Fraction], dict[str, str]]:
    factors = {"length": Fraction(1), "angle": Fraction(1)}
    written: dict[str, str] = {}
    for key, entry in parsed.sections.get("UNITS", {}).items():
        quantity = _UNIT_QUANTITY.get(key)
        if quantity is None:
            parsed.warnings.append(f"{file}:{entry.line}: [UNITS] {key} is not a unit key "
                                   "this reader knows; ignored")
            continue
        written[key] = str(entry.value)
        try:
            factor = unit_factor(quantity, str(entry.value))
        except KeyError:
            raise TyreFileError(
                f"unknown {quantity} unit {entry.value!r}", file=file, line=entry.line,
                section="UNITS", key=key,
            ) from None
        factors[quantity] = factor
    return factors, written


def _number(entry: _Entry, file: str, section: str, key: str) -> float:
    if not isinstance(entry.value, float):
        raise TyreFileError(f"needs a number, not {entry.value!r}", file=file,
                            line=entry.line, section=section, key=key)
    return entry.value


def _build(parsed: _Parsed, text: str, file: str) -> Road:
    header_type = _entry(parsed, "MDI_HEADER", "FILE_TYPE")
    if header_type is not None and str(header_type.value).lower() != "rdf":
        raise TyreFileError(f"FILE_TYPE is {header_type.value!r}, not 'rdf'", file=file,
                            line=header_type.line, section="MDI_HEADER", key="FILE_TYPE")
    factors, units = _unit_factors(parsed, file)

    model_line = parsed.section_lines.get("MODEL")
    method = _entry(parsed, "MODEL", "METHOD")
    if method is None:
        parsed.warnings.append(f"{file}:{model_line or 1}: [MODEL] METHOD missing; "
                               "read as '2D'")
    elif str(method.value).upper() != "2D":
        raise TyreFileError(f"METHOD {method.value!r} is not supported (only '2D' roads)",
                            file=file, line=method.line, section="MODEL", key="METHOD")
    type_entry = _entry(parsed, "MODEL", "ROAD_TYPE")
    if type_entry is None:
        raise TyreFileError("missing (one of: " + ", ".join(ROAD_TYPES) + ")", file=file,
                            line=model_line, section="MODEL", key="ROAD_TYPE")
    road_type = str(type_entry.value).strip().lower()
    road_type = _ALIASES.get(road_type, road_type)
    if road_type not in ROAD_TYPES:
        raise TyreFileError(
            f"unknown road type {type_entry.value!r} (known: {', '.join(ROAD_TYPES)})",
            file=file, line=type_entry.line, section="MODEL", key="ROAD_TYPE",
        )

    params = _parameters(parsed, road_type, factors, file)
    mu = float(params.get("MU", 1.0))
    if mu < 0:
        entry = _entry(parsed, "PARAMETERS", "MU")
        raise TyreFileError(f"must not be negative (is {mu:g})", file=file,
                            line=entry.line if entry else None, section="PARAMETERS",
                            key="MU")
    if road_type == "poly_line":
        x, z_left, z_right = _polyline(parsed, factors["length"], file)
    else:
        if "XZ_DATA" in parsed.blocks:
            parsed.warnings.append(
                f"{file}:{parsed.block_lines['XZ_DATA']}: (XZ_DATA) ignored for ROAD_TYPE "
                f"'{road_type}'"
            )
        x, z = _shape(road_type, params, parsed, file)
        z_left = z_right = z

    comments = tuple(" ".join(cells).strip("'\"") for _, cells in
                     parsed.blocks.get("COMMENTS", []))
    return Road(
        name=file,
        road_type=road_type,
        x=x,
        z_left=z_left,
        z_right=z_right,
        mu=mu,
        offset=float(params.get("OFFSET", 0.0)),
        rotation=float(params.get("ROTATION_ANGLE_XY_PLANE", 0.0)),
        parameters=params,
        units=units,
        comments=comments,
        warnings=tuple(parsed.warnings),
        text=text,
    )


def _parameters(parsed: _Parsed, road_type: str, factors: Mapping[str, Fraction],
                file: str) -> dict[str, Value]:
    known = set(_COMMON) | set(_REQUIRED.get(road_type, ())) | set(
        _OPTIONAL.get(road_type, ()))
    params: dict[str, Value] = {}
    for key, entry in parsed.sections.get("PARAMETERS", {}).items():
        if key not in known:
            parsed.warnings.append(
                f"{file}:{entry.line}: [PARAMETERS] {key} is not used by ROAD_TYPE "
                f"'{road_type}'; kept"
            )
            params[key] = entry.value
            continue
        value = _number(entry, file, "PARAMETERS", key)
        if key in _LENGTH_KEYS:
            value = _si(entry.text, factors["length"], file=file, line=entry.line,
                        section="PARAMETERS", key=key)
        elif key in _ANGLE_KEYS:
            value = _si(entry.text, factors["angle"], file=file, line=entry.line,
                        section="PARAMETERS", key=key)
        limit = _LIMITS.get(key)
        if limit is not None and not abs(value) <= limit[0]:
            raise TyreFileError(f"{entry.text!r} is {abs(value):.3g} m; {limit[1]}",
                                file=file, line=entry.line, section="PARAMETERS", key=key)
        params[key] = value
    line = parsed.section_lines.get("PARAMETERS") or parsed.section_lines.get("MODEL")
    for key in _REQUIRED.get(road_type, ()):
        if key not in params:
            raise TyreFileError(f"missing; ROAD_TYPE '{road_type}' needs "
                                + ", ".join(_REQUIRED[road_type]),
                                file=file, line=line, section="PARAMETERS", key=key)
    return params


def _polyline(parsed: _Parsed, length_factor: Fraction, file: str
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rows = parsed.blocks.get("XZ_DATA")
    if not rows:
        raise TyreFileError(
            "ROAD_TYPE 'poly_line' needs an (XZ_DATA) block of rows x z_left z_right",
            file=file, line=parsed.block_lines.get("XZ_DATA", parsed.section_lines.get("MODEL")),
            key="XZ_DATA",
        )
    data = np.empty((len(rows), 3))
    for i, (line, cells) in enumerate(rows):
        if len(cells) not in (2, 3) or not all(is_number(c) for c in cells):
            raise TyreFileError(
                f"(XZ_DATA) row {' '.join(cells)[:40]!r} is not 'x z_left z_right' "
                "(two or three numbers)", file=file, line=line, key="XZ_DATA",
            )
        values = [_si(c, length_factor, file=file, line=line, key="XZ_DATA") for c in cells]
        data[i] = values if len(values) == 3 else (values[0], values[1], values[1])
        if not (abs(data[i, 0]) <= MAX_DISTANCE and np.abs(data[i, 1:]).max() <= MAX_HEIGHT):
            raise TyreFileError(
                f"(XZ_DATA) row {' '.join(cells)[:40]!r} is beyond a road: |x| at most "
                f"{MAX_DISTANCE:g} m, heights at most {MAX_HEIGHT:g} m", file=file, line=line,
                key="XZ_DATA")
        if i and data[i, 0] < data[i - 1, 0]:
            raise TyreFileError(
                f"x = {cells[0]} is less than the previous row's; (XZ_DATA) must be "
                "sorted by travelled distance", file=file, line=line, key="XZ_DATA",
            )
    return data[:, 0], data[:, 1], data[:, 2]


def _shape(road_type: str, params: Mapping[str, Value], parsed: _Parsed, file: str
           ) -> tuple[np.ndarray, np.ndarray]:
    """Polyline of a parametric obstacle: vertical edges are repeated x values."""
    if road_type == "flat":
        return np.zeros(1), np.zeros(1)

    def fail(key: str, message: str) -> TyreFileError:
        entry = _entry(parsed, "PARAMETERS", key)
        return TyreFileError(message, file=file, line=entry.line if entry else None,
                             section="PARAMETERS", key=key)

    h = float(params["HEIGHT"])
    x0 = float(params["START"])
    if road_type == "step":
        if "LENGTH" not in params:
            return np.array([x0, x0]), np.array([0.0, h])
        length = float(params["LENGTH"])
        if length <= 0:
            raise fail("LENGTH", f"must be positive (is {length:g} m)")
        x1 = x0 + length
        return np.array([x0, x0, x1, x1]), np.array([0.0, h, h, 0.0])
    length = float(params["LENGTH"])
    bevel = float(params.get("BEVEL", 0.0))
    if length <= 0:
        raise fail("LENGTH", f"must be positive (is {length:g} m)")
    if bevel < 0 or 2 * bevel > length:
        raise fail("BEVEL", f"must be between 0 and LENGTH/2 = {length / 2:g} m "
                            f"(is {bevel:g} m)")
    x1 = x0 + length
    x = np.array([x0, x0 + bevel, x1 - bevel, x1])
    return x, np.array([0.0, h, h, 0.0])


__all__ = ["ROAD_TYPES", "Road", "cleat", "flat", "plank", "read_rdf", "step"]
