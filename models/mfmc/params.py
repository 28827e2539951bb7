"""The coefficients MF-MCTyre 1.1 reads, with the manual's defaults, ready for evaluation.

`Tyre.params` already carries every schema default; :func:`prepare` also accepts a bare
mapping (tests, scripts) and fills in what is missing the way the manual does: every
scaling factor λ of Tables 28–30 is 1 ("the default value of these factors is one"), every
other coefficient 0 (Table 24: the 1.1 additions default to 0, which keeps 1.0 behaviour).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from types import MappingProxyType

from models.errors import TyreFileError
from models.limits import ValidityRange
from models.magic import EPS
from models.mfmc._fields import MC11Fields

# Tables 28–30 (LVMX also in Table 24). LGYR is spelled "LGyr" in Table 30; keys are upper case.
SCALING_FACTORS = (
    # Table 28, pure slip
    "LFZO", "LCX", "LMUX", "LEX", "LKX", "LVX", "LGAX",
    "LCY", "LMUY", "LEY", "LKY", "LCC", "LKC", "LEC", "LHY", "LGAY",
    "LTR", "LRES", "LGAZ", "LMX", "LVMX", "LMY",
    # Table 29, combined slip
    "LXAL", "LYKA", "LKYKA", "LS",
    # Table 30, transient response
    "LSGKP", "LSGAL", "LGYR",
)  # fmt: skip

COEFFICIENTS = (
    # Table 31, longitudinal pure slip (no PHX: S_Hx follows from rolling resistance (125))
    "PCX1", "PDX1", "PDX2", "PDX3", "PEX1", "PEX2", "PEX3", "PEX4",
    "PKX1", "PKX2", "PKX3", "PVX1", "PVX2",
    # Table 32, lateral pure slip
    "PCY1", "PCY2", "PDY1", "PDY2", "PDY3", "PEY1", "PEY2", "PEY3", "PEY4", "PEY5",
    "PKY1", "PKY2", "PKY3", "PKY4", "PKY5", "PKY6", "PKY7", "PHY1",
    # Table 33, aligning pure slip
    "QBZ1", "QBZ2", "QBZ3", "QBZ4", "QBZ5", "QBZ9", "QCZ1",
    "QDZ1", "QDZ2", "QDZ3", "QDZ4", "QDZ6", "QDZ7", "QDZ8", "QDZ9", "QDZ10", "QDZ11",
    "QEZ1", "QEZ2", "QEZ3", "QEZ4", "QEZ5", "QHZ1", "QHZ2", "QHZ3", "QHZ4",
    # Tables 34–36, combined slip
    "RBX1", "RBX2", "RBX3", "RCX1", "REX1", "REX2", "RHX1",
    "RBY1", "RBY2", "RBY3", "RBY4", "RCY1", "REY1", "REY2", "RHY1", "RHY2",
    "RVY1", "RVY2", "RVY3", "RVY4", "RVY5", "RVY6",
    "SSZ1", "SSZ2", "SSZ3", "SSZ4",
    # Tables 37–38, overturning and rolling resistance
    "QSX1", "QSX2", "QSX3", "QSY1", "QSY2", "QSY3", "QSY4",
    # Table 39, transient response
    "PTX1", "PTX2", "PTX3", "PTY1", "PTY2", "PTY3", "QTZ1", "MBELT",
    # Table 26, normal load (WIDTH gives r_t (99)); Table 27, effective rolling radius
    "WIDTH", "VERTICAL_STIFFNESS", "VERTICAL_DAMPING", "BREFF", "DREFF", "FREFF",
)  # fmt: skip

# Without these the formulas have no scale: every force is measured against FNOMIN and
# every moment against UNLOADED_RADIUS. LONGVL (V_ref in (186)) "should be ... positive".
REQUIRED = ("FNOMIN", "UNLOADED_RADIUS")
OPTIONAL_POSITIVE = {"LONGVL": 16.7}  # a missing LONGVL falls back to the usual 16.7 m/s


# Keys whose edit goes through the full prepare(): checked there, or read into `valid`.
_REBUILD_KEYS = frozenset(REQUIRED) | frozenset(OPTIONAL_POSITIVE) | {
    "LFZO", "KPUMIN", "KPUMAX", "ALPMIN", "ALPMAX", "CAMMIN", "CAMMAX", "FZMIN", "FZMAX",
}


class Prepared(MC11Fields, Mapping[str, float]):
    """An immutable, complete MF-MCTyre coefficient set: ``p["PCY2"]`` or ``p.PCY2``, SI.

    Attribute access lets the MF-Tyre 5.2 helpers that read ``p.KEY`` (and the derived
    ``p.R0``, ``p.Fz0``, ``p.inv_Vref``) take this set too. ``valid`` is the validity range
    of the data set (models.limits), ``source`` the file name for messages.
    """

    # The coefficients sit in the instance __dict__, so ``p.PCY2`` is a plain attribute
    # read (the shared 5.2 functions read dozens per call; __getattr__ would cost more);
    # MC11Fields declares them for the type checker (generated: models.fields_gen).
    __slots__ = ("Fz0", "Fz0s", "Ky_over_muy", "R0", "__dict__", "_values", "inv_Vref",
                 "source", "valid")  # fmt: skip
    Fz0: float
    Fz0s: float
    Ky_over_muy: float
    R0: float
    _values: Mapping[str, float]
    inv_Vref: float
    source: str
    valid: ValidityRange

    def __init__(self, values: Mapping[str, float], *, source: str = "<parameters>") -> None:
        init = object.__setattr__
        init(self, "_values", MappingProxyType(dict(values)))
        self.__dict__.update(self._values)
        init(self, "source", source)
        init(self, "valid", ValidityRange.from_params(self._values))
        v = self._values
        init(self, "Fz0", v["FNOMIN"])  # unscaled F_z0 (note: (80), (83), (84))
        init(self, "Fz0s", _guard(v["FNOMIN"] * v.get("LFZO", 1.0)))  # F'_z0 (114)
        init(self, "Ky_over_muy", v.get("LKY", 1.0) / _guard(v.get("LMUY", 1.0)))  # (149), (154)
        init(self, "R0", v["UNLOADED_RADIUS"])
        init(self, "inv_Vref", 1.0 / v["LONGVL"])

    def edited(self, changed: Mapping[str, float]) -> Prepared | None:
        """A copy with the values ``changed`` (SI) set; None when an edit needs the full
        :func:`prepare` (a required or validity-range key, λFz0, LONGVL, not a number)."""
        if not changed.keys().isdisjoint(_REBUILD_KEYS):
            return None
        values = dict(self._values)
        for key, raw in changed.items():
            if isinstance(raw, str | bool) or not math.isfinite(value := float(raw)):
                return None
            values[key] = value
        return Prepared(values, source=self.source)

    def __getitem__(self, key: str) -> float:
        return self._values[key]

    def __setattr__(self, key: str, value: object) -> None:
        raise AttributeError("prepared parameters are immutable")

    def __iter__(self):
        return iter(self._values)

    def __len__(self) -> int:
        return len(self._values)

    def __repr__(self) -> str:
        return f"<MF-MCTyre parameters from {self.source}: FNOMIN={self.Fz0} R0={self.R0}>"


def prepare(
    params: Mapping[str, float] | Prepared, *, source: str = "<parameters>"
) -> Prepared:
    """Complete ``params`` with the manual's defaults; raise for a missing or bad value."""
    if isinstance(params, Prepared):
        return params
    upper = {str(k).upper(): v for k, v in params.items()}
    values: dict[str, float] = {}
    for key in REQUIRED:
        value = _number(upper, key, source)
        if value is None or not value > 0.0:
            raise TyreFileError(
                "must be given and positive for MF-MCTyre 1.1", file=source, key=key
            )
        values[key] = value
    for key, fallback in OPTIONAL_POSITIVE.items():
        value = _number(upper, key, source)
        values[key] = value if value is not None and value > 0.0 else fallback
    for key in SCALING_FACTORS:
        value = _number(upper, key, source)
        values[key] = 1.0 if value is None else value
    for key in COEFFICIENTS:
        value = _number(upper, key, source)
        values[key] = 0.0 if value is None else value
    if values["LFZO"] <= 0.0:  # (114): else df_z (113) runs away and exp(p_Kx3·df_z) overflows
        raise TyreFileError(
            "the nominal load must be positive: F'_z0 = FNOMIN·LFZO (114) needs LFZO > 0",
            file=source, key="LFZO",
        )
    # The validity ranges and any other numeric key ride along (models.limits reads them).
    for key, value in upper.items():
        if key not in values and isinstance(value, int | float) and not isinstance(value, bool):
            values[key] = float(value)
    return Prepared(values, source=source)


def _number(values: Mapping[str, object], key: str, source: str) -> float | None:
    """The value of ``key`` as a float; None when absent or not a number (a string)."""
    value = values.get(key)
    if value is None or isinstance(value, bool) or not isinstance(value, int | float):
        return None
    value = float(value)
    if not math.isfinite(value):
        raise TyreFileError(f"value {value} is not finite", file=source, key=key)
    return value


def load_increment(p: Prepared, Fz):
    """(113)–(114): df_z = (F_z − F'_z0)/F'_z0 with F'_z0 = F_z0·λ_Fz0."""
    return (Fz - p.Fz0s) / p.Fz0s


def _guard(value: float) -> float:
    """A constant denominator pushed to the note's signed epsilon when it is that small
    (λ_Fz0 or λ_μy set to 0 from a slider must not divide by zero)."""
    return value if abs(value) >= EPS else (EPS if value >= 0.0 else -EPS)
