"""The MF-Tyre 5.2 parameter set: built once from a flat SI mapping, read by attribute.

Every key the 5.2 steady-state equations use is an attribute named as in the file
(``p.PCX1``, ``p.LMUY``). A missing scaling factor λ is 1 (note, "Scaling factors"); a
missing coefficient is 0 (the manual's defaults, Table 1); FNOMIN and UNLOADED_RADIUS
are required. A few constants that only depend on parameters are precomputed here so
the vectorised pass does not redo them for every call.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from models.errors import TyreFileError
from models.limits import ValidityRange
from models.magic import EPS
from models.mf52._fields import MF52Fields

# Tables 6–8: user scaling factors, default 1.
SCALING = (
    "LFZO", "LCX", "LMUX", "LEX", "LKX", "LHX", "LVX", "LGAX",
    "LCY", "LMUY", "LEY", "LKY", "LHY", "LVY", "LGAY",
    "LTR", "LRES", "LGAZ", "LMX", "LVMX", "LMY",
    "LXAL", "LYKA", "LVYKA", "LS",
    "LSGKP", "LSGAL", "LGYR",
)  # fmt: skip

# Tables 9–17 and Table 1: model coefficients, default 0.
COEFFICIENTS = (
    # longitudinal, pure (Table 9) and combined (Table 12), relaxation (Table 17)
    "PCX1", "PDX1", "PDX2", "PDX3", "PEX1", "PEX2", "PEX3", "PEX4",
    "PKX1", "PKX2", "PKX3", "PHX1", "PHX2", "PVX1", "PVX2",
    "RBX1", "RBX2", "RCX1", "REX1", "REX2", "RHX1",
    "PTX1", "PTX2", "PTX3",
    # lateral, pure (Table 10) and combined (Table 13), relaxation (Table 17)
    "PCY1", "PDY1", "PDY2", "PDY3", "PEY1", "PEY2", "PEY3", "PEY4",
    "PKY1", "PKY2", "PKY3", "PHY1", "PHY2", "PHY3", "PVY1", "PVY2", "PVY3", "PVY4",
    "RBY1", "RBY2", "RBY3", "RCY1", "REY1", "REY2", "RHY1", "RHY2",
    "RVY1", "RVY2", "RVY3", "RVY4", "RVY5", "RVY6",
    "PTY1", "PTY2",
    # aligning, pure (Table 11) and combined (Table 14)
    "QBZ1", "QBZ2", "QBZ3", "QBZ4", "QBZ5", "QBZ9", "QBZ10", "QCZ1",
    "QDZ1", "QDZ2", "QDZ3", "QDZ4", "QDZ6", "QDZ7", "QDZ8", "QDZ9",
    "QEZ1", "QEZ2", "QEZ3", "QEZ4", "QEZ5", "QHZ1", "QHZ2", "QHZ3", "QHZ4",
    "SSZ1", "SSZ2", "SSZ3", "SSZ4",
    # overturning (Table 15), rolling resistance (Table 16), gyroscopic (Table 17)
    "QSX1", "QSX2", "QSX3", "QSY1", "QSY2", "QSY3", "QSY4", "QTZ1", "MBELT",
    # vertical (Tables 3, 4)
    "VERTICAL_STIFFNESS", "VERTICAL_DAMPING", "BREFF", "DREFF", "FREFF",
    # model, dimensions
    "LONGVL", "WIDTH",
)  # fmt: skip

REQUIRED = ("FNOMIN", "UNLOADED_RADIUS")

KEYS = REQUIRED + SCALING + COEFFICIENTS

# Constants derived once per parameter set (see from_mapping).
DERIVED = (
    "Fz0",        # F_z0 = FNOMIN (unscaled: (50), (80), (83), (84), (88))
    "Fz0s",       # F'_z0 = F_z0·λFz0 (15), used in df_z (14), K_y (36), σ_α (89)
    "R0",         # UNLOADED_RADIUS
    "Ky_load",    # p_Ky2·F_z0·λFz0 of (36), guarded
    "Ty_load",    # p_Ty2·F_z0·λFz0 of (89), guarded
    "Ky_over_muy",  # λKy/λμy of (48), (53), guarded
    "inv_Vref",   # 1/LONGVL of (84); 0 when LONGVL is not positive
)  # fmt: skip


_KEY_SET = frozenset(KEYS)
# Keys whose edit goes through the full build: checked there, or read into `valid`.
_REBUILD_KEYS = frozenset(REQUIRED) | {
    "LFZO", "KPUMIN", "KPUMAX", "ALPMIN", "ALPMAX", "CAMMIN", "CAMMAX", "FZMIN", "FZMAX",
}


def _guard(value: float) -> float:
    """A constant denominator pushed away from zero (the note's signed epsilon)."""
    return value + (EPS if value >= 0.0 else -EPS) if abs(value) < EPS else value


class MF52Parameters(MF52Fields):
    """Attribute access to every MF-Tyre 5.2 parameter, SI, plus a few derived constants."""

    __slots__ = KEYS + DERIVED + ("source", "valid")
    source: str
    valid: ValidityRange

    def __init__(self, values: Mapping[str, float], *, source: str = "<parameters>") -> None:
        upper = {str(k).upper(): v for k, v in values.items()}
        for key in KEYS:
            raw = upper.get(key)
            if raw is None or isinstance(raw, str):
                if key in REQUIRED:
                    raise TyreFileError("required parameter is missing", file=source, key=key)
                raw = 1.0 if key in SCALING else 0.0
            value = float(raw)
            if not math.isfinite(value):
                raise TyreFileError(f"value {value} is not finite", file=source, key=key)
            object.__setattr__(self, key, value)
        if self.FNOMIN <= 0.0:
            raise TyreFileError("the nominal load must be positive", file=source, key="FNOMIN")
        if self.LFZO <= 0.0:  # (15): else df_z (14) runs away and exp(p_Kx3·df_z) overflows
            raise TyreFileError(
                "the nominal load must be positive: F'_z0 = FNOMIN·LFZO (15) needs LFZO > 0",
                file=source, key="LFZO",
            )
        if self.UNLOADED_RADIUS <= 0.0:
            raise TyreFileError(
                "the unloaded radius must be positive", file=source, key="UNLOADED_RADIUS"
            )
        object.__setattr__(self, "source", source)
        # KPUMIN/MAX, ALPMIN/MAX, CAMMIN/MAX, FZMIN/MAX (models.limits)
        object.__setattr__(self, "valid", ValidityRange.from_params(upper))
        self._derive()

    def _derive(self) -> None:
        """The constants derived from the coefficients (see DERIVED)."""
        derived = {
            "Fz0": self.FNOMIN,
            "Fz0s": _guard(self.FNOMIN * self.LFZO),
            "R0": self.UNLOADED_RADIUS,
            "Ky_load": _guard(self.PKY2 * self.FNOMIN * self.LFZO),
            "Ty_load": _guard(self.PTY2 * self.FNOMIN * self.LFZO),
            "Ky_over_muy": self.LKY / _guard(self.LMUY),
            "inv_Vref": 1.0 / self.LONGVL if self.LONGVL > 0.0 else 0.0,
        }
        for key, value in derived.items():
            object.__setattr__(self, key, value)

    def edited(self, changed: Mapping[str, float]) -> MF52Parameters | None:
        """A copy with the coefficients ``changed`` (SI) set, without re-reading every
        key; None when an edit needs the full build (a required or validity-range key,
        λFz0, or a value that is not a finite number)."""
        if not changed.keys().isdisjoint(_REBUILD_KEYS):
            return None
        new = object.__new__(MF52Parameters)
        for key in MF52Parameters.__slots__:
            object.__setattr__(new, key, getattr(self, key))
        for key, raw in changed.items():
            if key not in _KEY_SET:
                continue  # not a 5.2 coefficient (e.g. a SWIFT one): nothing here uses it
            if isinstance(raw, str) or not math.isfinite(value := float(raw)):
                return None
            object.__setattr__(new, key, value)
        new._derive()
        return new

    @classmethod
    def from_mapping(
        cls, values: Mapping[str, float], *, source: str = "<parameters>"
    ) -> MF52Parameters:
        return cls(values, source=source)

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError("MF52Parameters is immutable; build a new one")

    def as_dict(self) -> dict[str, float]:
        """The file parameters (derived constants excluded)."""
        return {key: getattr(self, key) for key in KEYS}

    def __repr__(self) -> str:
        return f"<MF52Parameters from {self.source}: FNOMIN={self.FNOMIN} R0={self.R0}>"
