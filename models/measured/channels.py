"""Channels of measured tyre data: the project's names, the names files use, units to SI.

Every reader turns a file into :class:`models.measured.data.MeasuredData` whose channels
carry the project's own names (the arguments and outputs of ``Tyre.evaluate``) in SI units
and radians: ``alpha, kappa, gamma, Fz, Fx, Fy, Mx, My, Mz, Vx, pressure, time, run``.

A unit the table below does not know is refused with its name: a wrong factor on a force
channel would silently spoil every fit made on it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

# What a channel is: the unit kinds it may be written in.
ANGLE, RATIO, FORCE, MOMENT, SPEED, PRESSURE, TIME, COUNT = (
    "angle", "ratio", "force", "moment", "speed", "pressure", "time", "count")


@dataclass(frozen=True, slots=True)
class Channel:
    """One quantity the project knows: its name, kind, SI unit and description."""

    name: str
    kind: str
    si_unit: str
    description: str


CHANNELS: dict[str, Channel] = {c.name: c for c in (
    Channel("alpha", ANGLE, "rad", "slip angle"),
    Channel("kappa", RATIO, "-", "longitudinal slip"),
    Channel("gamma", ANGLE, "rad", "inclination angle"),
    Channel("Fz", FORCE, "N", "vertical load"),
    Channel("Fx", FORCE, "N", "longitudinal force"),
    Channel("Fy", FORCE, "N", "lateral force"),
    Channel("Mx", MOMENT, "Nm", "overturning moment"),
    Channel("My", MOMENT, "Nm", "rolling resistance moment"),
    Channel("Mz", MOMENT, "Nm", "self-aligning moment"),
    Channel("Vx", SPEED, "m/s", "longitudinal speed"),
    Channel("pressure", PRESSURE, "Pa", "inflation pressure"),
    Channel("time", TIME, "s", "time"),
    Channel("run", COUNT, "-", "measurement number"),
)}

# The model's inputs and the outputs a fit compares.
INPUTS = ("Fz", "kappa", "alpha", "gamma", "Vx", "pressure")
OUTPUTS = ("Fx", "Fy", "Mx", "My", "Mz")

# TYDEX 1.3 standard channel names (W-axis system) → project names.
TYDEX_NAMES: dict[str, str] = {
    "SLIPANGL": "alpha", "LONGSLIP": "kappa", "INCLANGL": "gamma",
    "FZW": "Fz", "FXW": "Fx", "FYW": "Fy", "MXW": "Mx", "MYW": "My", "MZW": "Mz",
    "LONGVEL": "Vx", "INFLPRES": "pressure", "RUNTIME": "time", "MEASNUMB": "run",
}
PROJECT_TO_TYDEX = {v: k for k, v in TYDEX_NAMES.items()}

# Column names of common test-rig exports (CSV, MATLAB): SA, SL, IA, FZ, FX, FY, ...
RIG_NAMES: dict[str, str] = {
    "SA": "alpha", "SL": "kappa", "IA": "gamma", "FZ": "Fz", "FX": "Fx", "FY": "Fy",
    "MX": "Mx", "MY": "My", "MZ": "Mz", "V": "Vx", "P": "pressure", "ET": "time",
    "RUN": "run",
}

_DEG = math.pi / 180.0
# Unit (lower case, as written) → (kind, factor to SI).
UNITS: dict[str, tuple[str, float]] = {
    "rad": (ANGLE, 1.0), "deg": (ANGLE, _DEG), "degree": (ANGLE, _DEG),
    "degrees": (ANGLE, _DEG), "°": (ANGLE, _DEG),
    "-": (RATIO, 1.0), "1": (RATIO, 1.0), "%": (RATIO, 0.01),
    "n": (FORCE, 1.0), "kn": (FORCE, 1000.0), "lbf": (FORCE, 4.4482216152605),
    "nm": (MOMENT, 1.0), "n-m": (MOMENT, 1.0), "n.m": (MOMENT, 1.0), "n*m": (MOMENT, 1.0),
    "knm": (MOMENT, 1000.0), "kn-m": (MOMENT, 1000.0), "ft-lbf": (MOMENT, 1.3558179483314),
    "m/s": (SPEED, 1.0), "km/h": (SPEED, 1.0 / 3.6), "kph": (SPEED, 1.0 / 3.6),
    "kmh": (SPEED, 1.0 / 3.6), "mph": (SPEED, 0.44704),
    "pa": (PRESSURE, 1.0), "kpa": (PRESSURE, 1000.0), "bar": (PRESSURE, 1e5),
    "mbar": (PRESSURE, 100.0), "psi": (PRESSURE, 6894.757293168),
    "s": (TIME, 1.0), "ms": (TIME, 1e-3), "min": (TIME, 60.0),
}
# A count (measurement number) and a slip written without a unit read as they are.
_UNITLESS_OK = {COUNT, RATIO}


def unit_factor(unit: str, channel: str) -> float:
    """The factor from ``unit`` to the SI unit of ``channel``; ValueError naming the unit
    when it is unknown or of the wrong kind (``N`` for a slip angle)."""
    kind = CHANNELS[channel].kind
    text = unit.strip()
    if text in ("", "-") and kind in _UNITLESS_OK:
        return 1.0
    known = UNITS.get(text.lower())
    if known is None:
        raise ValueError(f"unknown unit {text!r} for {channel} "
                         f"({CHANNELS[channel].description}); known: {_known(kind)}")
    unit_kind, factor = known
    if kind == COUNT and unit_kind == RATIO:
        return factor
    if unit_kind != kind:
        raise ValueError(f"unit {text!r} is a unit of {unit_kind}, but {channel} "
                         f"({CHANNELS[channel].description}) is a {kind}; "
                         f"use one of {_known(kind)}")
    return factor


def _known(kind: str) -> str:
    return ", ".join(name for name, (k, _) in UNITS.items() if k == kind) or "-"


def parse_mapping(text: str) -> dict[str, tuple[str, str | None]]:
    """A user mapping ``alpha=SA:deg,kappa=SL`` → ``{"alpha": ("SA", "deg"), ...}``.

    Left of ``=`` a project channel name, right the file's column and optionally its unit
    (which overrides a units row). ValueError with the offending item otherwise.
    """
    out: dict[str, tuple[str, str | None]] = {}
    for item in (part.strip() for part in text.split(",")):
        if not item:
            continue
        name, sep, rest = item.partition("=")
        name, rest = name.strip(), rest.strip()
        if not sep or not name or not rest:
            raise ValueError(f"mapping item {item!r}: write CHANNEL=COLUMN[:UNIT], "
                             "e.g. alpha=SA:deg")
        if name not in CHANNELS:
            raise ValueError(f"mapping item {item!r}: unknown channel {name!r}; "
                             f"channels are {', '.join(CHANNELS)}")
        column, _, unit = rest.partition(":")
        out[name] = (column.strip(), unit.strip() or None)
    return out
