"""Measured data in the project's axes and units, and the sign conventions of test rigs.

Sign conventions (chosen by the user, never guessed silently):

- ``iso``: ISO 8855 / TYDEX W-axis, the project's own axes (x forward, y left, z up; a
  loaded tyre has Fz > 0). Nothing changes.
- ``sae``: SAE J670 tyre axes, which are the ISO axes turned half a turn about x (y right,
  z down). A half turn about x reverses y and z, so every quantity along or about y or z
  changes sign: Fy, Fz, My, Mz, and the slip angle α (an angle about z). Quantities along
  or about x keep theirs: Fx, Mx, the inclination γ (an angle about x) and κ (a ratio of
  speeds along x).
- ``adapted-sae``: SAE with the load kept positive (many rig exports): α, Fy, My, Mz
  change sign; Fz, κ, γ, Fx, Mx do not.

A data set read as ``iso`` whose Fz is mostly negative is flagged as probably SAE (a
suggestion in the warnings; the fit refuses it until the convention is given).
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from models.errors import TyreFileError
from models.measured.channels import CHANNELS, INPUTS, OUTPUTS

CONVENTIONS = ("iso", "sae", "adapted-sae")

# The channels whose sign a convention reverses on the way to ISO.
_FLIPPED: dict[str, frozenset[str]] = {
    "iso": frozenset(),
    "sae": frozenset({"alpha", "Fy", "Fz", "My", "Mz"}),
    "adapted-sae": frozenset({"alpha", "Fy", "My", "Mz"}),
}


def read_source(source: str | os.PathLike[str] | bytes, name: str | None,
                placeholder: str) -> tuple[bytes, str]:
    """The bytes of a data file given as a path or as its content, and the name used in
    messages (``placeholder`` for content without a name)."""
    if isinstance(source, bytes | bytearray | memoryview):
        return bytes(source), name or placeholder
    path = Path(os.fspath(source))
    name = name or str(path)
    try:
        return path.read_bytes(), name
    except OSError as err:
        raise TyreFileError(f"cannot read the file: {err.strerror}", file=name) from None


def flipped_channels(convention: str) -> frozenset[str]:
    """The channels whose sign ``convention`` reverses relative to ISO (ValueError if
    the convention is unknown)."""
    try:
        return _FLIPPED[convention]
    except KeyError:
        raise ValueError(f"unknown sign convention {convention!r}; "
                         f"one of {', '.join(CONVENTIONS)}") from None


def to_iso(channels: Mapping[str, np.ndarray], convention: str) -> dict[str, np.ndarray]:
    """``channels`` in ``convention`` turned into the ISO axes (a half turn is its own
    inverse, so the same function takes ISO data back to the convention)."""
    flip = flipped_channels(convention)
    return {name: (-values if name in flip else values) for name, values in channels.items()}


@dataclass(frozen=True)
class MeasuredData:
    """Channels in SI units, radians and ISO axes; one row per measured point.

    ``channels`` maps project names (``models.measured.channels.CHANNELS``) to float
    arrays of equal length. ``constant`` names the channels filled from a file constant,
    ``assumed`` those missing altogether and set to a stated value; ``source_units`` is
    the file's column and unit per channel; ``lines`` the file line of each row when the
    format has lines (for messages).
    """

    name: str
    channels: dict[str, np.ndarray]
    convention: str = "iso"
    source_units: dict[str, str] = field(default_factory=dict)
    constant: dict[str, float] = field(default_factory=dict)
    assumed: dict[str, float] = field(default_factory=dict)
    dropped_nan: int = 0
    warnings: tuple[str, ...] = ()
    header: dict[str, str] = field(default_factory=dict)
    comments: str = ""
    lines: np.ndarray | None = None
    blocks: dict[str, str] = field(default_factory=dict)  # e.g. TYDEX **MODEL…, kept

    def __len__(self) -> int:
        return len(self.channels["Fz"]) if "Fz" in self.channels else 0

    def __getitem__(self, name: str) -> np.ndarray:
        return self.channels[name]

    def __contains__(self, name: object) -> bool:
        return name in self.channels

    @property
    def outputs(self) -> list[str]:
        """The measured forces and moments this data set has."""
        return [name for name in OUTPUTS if name in self.channels]

    def subset(self, mask: np.ndarray) -> MeasuredData:
        """The rows where ``mask`` is true (or the given indices)."""
        lines = None if self.lines is None else self.lines[mask]
        return MeasuredData(
            self.name, {k: v[mask] for k, v in self.channels.items()}, self.convention,
            self.source_units, self.constant, self.assumed, self.dropped_nan, self.warnings,
            self.header, self.comments, lines, self.blocks)


# Inputs a data set may lack: the value a missing one takes, said in the warnings.
_ASSUMED_INPUTS = {"kappa": 0.0, "alpha": 0.0, "gamma": 0.0}


def finalise(
    name: str,
    channels: dict[str, np.ndarray],
    *,
    convention: str = "iso",
    source_units: Mapping[str, str] | None = None,
    constants: Mapping[str, float] | None = None,
    lines: np.ndarray | None = None,
    warnings: list[str] | None = None,
    header: Mapping[str, str] | None = None,
    comments: str = "",
    blocks: Mapping[str, str] | None = None,
) -> MeasuredData:
    """The shared end of every reader: constants for missing channels, NaN rows dropped
    with a count, missing inputs assumed with a warning, ISO axes, the SAE flag.

    ``channels`` are SI arrays in the file's convention; ``constants`` SI values of
    channels the file gives once (a TYDEX ``**CONSTANTS`` ``FZW``).
    """

    flipped_channels(convention)  # an unknown convention is refused before anything else
    notes = list(warnings or ())
    if "Fz" not in channels and not (constants and "Fz" in constants):
        raise TyreFileError("no vertical load: the data needs an Fz channel (TYDEX FZW, "
                            "column FZ) or an FZW constant", file=name)
    rows = len(next(iter(channels.values()))) if channels else 0
    if rows == 0:
        raise TyreFileError("no data rows", file=name)
    used_constants: dict[str, float] = {}
    for key, value in (constants or {}).items():
        if key in CHANNELS and key not in channels:
            channels[key] = np.full(rows, float(value))
            used_constants[key] = float(value)
    assumed: dict[str, float] = {}
    for key, value in _ASSUMED_INPUTS.items():
        if key not in channels:
            channels[key] = np.full(rows, value)
            assumed[key] = value
            notes.append(f"{name}: no {key} channel ({CHANNELS[key].description}) and no "
                         f"constant: {key} = {value:g} assumed")
    # Rows with NaN in any quantity a fit uses are dropped, and counted.
    used = [k for k in (*INPUTS, *OUTPUTS) if k in channels]
    bad = np.zeros(rows, dtype=bool)
    for key in used:
        bad |= ~np.isfinite(channels[key])
    dropped = int(np.count_nonzero(bad))
    if dropped:
        keep = ~bad
        channels = {k: v[keep] for k, v in channels.items()}
        lines = None if lines is None else lines[keep]
        notes.append(f"{name}: {dropped} row(s) with a missing or non-finite value dropped")
        if not len(channels["Fz"]):
            raise TyreFileError("every row has a missing or non-finite value", file=name)
    channels = to_iso(channels, convention)
    negative = float(np.mean(channels["Fz"] < 0.0))
    if negative > 0.5:
        hint = ("probably SAE axes (z down): read it with convention 'sae'"
                if convention != "sae" else
                "the load is negative after the SAE conversion: probably ISO or "
                "adapted-SAE data (convention 'iso' or 'adapted-sae')")
        notes.append(f"{name}: Fz is negative in {negative:.0%} of the rows as read with "
                     f"convention {convention!r}: {hint}; nothing was converted")
    return MeasuredData(
        name, channels, convention, dict(source_units or {}), used_constants, assumed,
        dropped, tuple(notes), dict(header or {}), comments, lines, dict(blocks or {}))


def mostly_negative_load(data: MeasuredData) -> bool:
    """True when more than half the rows have Fz < 0 (the SAE flag)."""
    return bool(np.mean(data["Fz"] < 0.0) > 0.5)
