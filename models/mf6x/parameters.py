"""The MF-Tyre 6.1/6.2 parameter set: built once from a flat SI mapping, read by attribute.

Every key the 6.x steady-state equations use is an attribute named as in the file
(``p.PPX1``, ``p.LKYC``). Defaults: a missing scaling factor λ is 1 except λ_μV (LMUV),
whose neutral value is 0 (:data:`models.mf6x.readings.LMUV_DEFAULT`); a missing
coefficient is 0; a missing turn-slip coefficient takes the default of
:data:`TURN_SLIP_DEFAULTS`. FNOMIN, UNLOADED_RADIUS and a positive nominal pressure
(NOMPRES, else INFLPRES) are required. Constants that depend on parameters only are
derived here once.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from models.errors import TyreFileError
from models.mf6x._fields import MF6Fields
from models.mf6x.readings import LMUV_DEFAULT

# Scaling factors (Pacejka 2012 Table 4.4 and the 6.x files), default 1 (LMUV: 0).
SCALING = (
    "LFZO", "LCX", "LMUX", "LEX", "LKX", "LHX", "LVX",
    "LCY", "LMUY", "LEY", "LKY", "LKYC", "LKZC", "LHY", "LVY",
    "LTR", "LRES", "LXAL", "LYKA", "LVYKA", "LS",
    "LMX", "LVMX", "LMY", "LMP", "LMUV",
)  # fmt: skip

# [TURNSLIP_COEFFICIENTS] with the defaults of Pacejka (2012) §4.3.3 where a file has none
# (the values of the book's example tyre, as the 6.1 example file also has them).
TURN_SLIP_DEFAULTS: dict[str, float] = {
    "PDXP1": 0.4, "PDXP2": 0.0, "PDXP3": 0.0,
    "PKYP1": 1.0, "PDYP1": 0.4, "PDYP2": 0.0, "PDYP3": 0.0, "PDYP4": 0.0,
    "PHYP1": 1.0, "PHYP2": 0.15, "PHYP3": 0.0, "PHYP4": -4.0,
    "PECP1": 0.5, "PECP2": 0.0,
    "QDTP1": 10.0, "QCRP1": 0.2, "QCRP2": 0.1, "QBRP1": 0.1, "QDRP1": 1.0,
}  # fmt: skip

# Model coefficients, default 0.
COEFFICIENTS = (
    # longitudinal, pure and combined, pressure
    "PCX1", "PDX1", "PDX2", "PDX3", "PEX1", "PEX2", "PEX3", "PEX4",
    "PKX1", "PKX2", "PKX3", "PHX1", "PHX2", "PVX1", "PVX2",
    "PPX1", "PPX2", "PPX3", "PPX4",
    "RBX1", "RBX2", "RBX3", "RCX1", "REX1", "REX2", "RHX1",
    # lateral, pure and combined, pressure
    "PCY1", "PDY1", "PDY2", "PDY3", "PEY1", "PEY2", "PEY3", "PEY4", "PEY5",
    "PKY1", "PKY2", "PKY3", "PKY4", "PKY5", "PKY6", "PKY7",
    "PHY1", "PHY2", "PVY1", "PVY2", "PVY3", "PVY4",
    "PPY1", "PPY2", "PPY3", "PPY4", "PPY5",
    "RBY1", "RBY2", "RBY3", "RBY4", "RCY1", "REY1", "REY2", "RHY1", "RHY2",
    "RVY1", "RVY2", "RVY3", "RVY4", "RVY5", "RVY6",
    # aligning
    "QBZ1", "QBZ2", "QBZ3", "QBZ4", "QBZ5", "QBZ9", "QBZ10", "QCZ1",
    "QDZ1", "QDZ2", "QDZ3", "QDZ4", "QDZ6", "QDZ7", "QDZ8", "QDZ9", "QDZ10", "QDZ11",
    "QEZ1", "QEZ2", "QEZ3", "QEZ4", "QEZ5", "QHZ1", "QHZ2", "QHZ3", "QHZ4",
    "PPZ1", "PPZ2", "SSZ1", "SSZ2", "SSZ3", "SSZ4",
    # overturning, rolling resistance
    "QSX1", "QSX2", "QSX3", "QSX4", "QSX5", "QSX6", "QSX7", "QSX8", "QSX9",
    "QSX10", "QSX11", "QSX12", "QSX13", "QSX14", "PPMX1",
    "QSY1", "QSY2", "QSY3", "QSY4", "QSY5", "QSY6", "QSY7", "QSY8",
    # vertical, radius, 6.2 loaded radius
    "VERTICAL_STIFFNESS", "BREFF", "DREFF", "FREFF", "Q_V1", "Q_V2", "Q_FZ2",
    "Q_FCX", "Q_FCY", "PFZ1", "Q_FCY2", "Q_CAM1", "Q_CAM2", "Q_CAM3",
    "Q_FYS1", "Q_FYS2", "Q_FYS3", "BOTTOM_OFFST",
    # structural (relaxation lengths), contact patch
    "LONGITUDINAL_STIFFNESS", "LATERAL_STIFFNESS",
    "PCFX1", "PCFX2", "PCFX3", "PCFY1", "PCFY2", "PCFY3",
    "Q_RA1", "Q_RA2", "Q_RB1", "Q_RB2",
    # dimensions
    "WIDTH", "ASPECT_RATIO", "RIM_RADIUS",
)  # fmt: skip

# Keys with a default other than 0 or 1.
OTHER_DEFAULTS: dict[str, float] = {"LONGVL": 16.7, "VXLOW": 1.0, "Q_RE0": 1.0, "FITTYP": 61.0}

# Validity ranges: absent means no bound (FZMIN absent: 0).
RANGES = ("FZMIN", "FZMAX", "KPUMIN", "KPUMAX", "ALPMIN", "ALPMAX", "CAMMIN", "CAMMAX",
          "PRESMIN", "PRESMAX")  # fmt: skip

REQUIRED = ("FNOMIN", "UNLOADED_RADIUS")
PRESSURES = ("NOMPRES", "INFLPRES")

KEYS = (REQUIRED + PRESSURES + SCALING + tuple(TURN_SLIP_DEFAULTS) + COEFFICIENTS
        + tuple(OTHER_DEFAULTS) + RANGES)

DERIVED = (
    "Fz0",        # F_z0 = FNOMIN (unscaled: Mx, My, s of Mz, the vertical model)
    "Fz0s",       # F'_z0 = F_z0·λFz0 (4.E1)
    "R0",         # UNLOADED_RADIUS
    "p0",         # p_i0 = NOMPRES
    "Q_FZ1",      # q_Fz1 from C_z0, R0, F_z0, q_Fz2 (paper eq. 4)
    "is_62",      # FITTYP 62: the loaded radius with camber (6.2)
)  # fmt: skip

_KEY_SET = frozenset(KEYS)
_REBUILD_KEYS = frozenset(REQUIRED + PRESSURES + RANGES) | {
    "LFZO", "VERTICAL_STIFFNESS", "Q_FZ2", "FITTYP",
}


def _number(raw: object, *, source: str, key: str) -> float | None:
    if raw is None or isinstance(raw, str):
        return None
    value = float(raw)  # type: ignore[arg-type]
    if not math.isfinite(value):
        raise TyreFileError(f"value {value} is not finite", file=source, key=key)
    return value


class MF6Parameters(MF6Fields):
    """Attribute access to every MF-Tyre 6.1/6.2 parameter, SI, plus derived constants."""

    __slots__ = KEYS + DERIVED + ("source",)
    source: str

    def __init__(self, values: Mapping[str, float], *, source: str = "<parameters>") -> None:
        upper = {str(k).upper(): v for k, v in values.items()}
        for key in KEYS:
            value = _number(upper.get(key), source=source, key=key)
            if value is None:
                if key in REQUIRED:
                    raise TyreFileError("required parameter is missing", file=source, key=key)
                if key in SCALING:
                    value = LMUV_DEFAULT if key == "LMUV" else 1.0
                elif key in TURN_SLIP_DEFAULTS:
                    value = TURN_SLIP_DEFAULTS[key]
                elif key in OTHER_DEFAULTS:
                    value = OTHER_DEFAULTS[key]
                elif key in RANGES:
                    value = 0.0 if key == "FZMIN" else (-math.inf if key.endswith("MIN")
                                                        else math.inf)
                elif key in PRESSURES:
                    value = math.nan  # resolved below
                else:
                    value = 0.0
            object.__setattr__(self, key, value)
        object.__setattr__(self, "source", source)
        self._check()
        self._derive()

    def _check(self) -> None:
        source = self.source
        if math.isnan(self.NOMPRES):
            object.__setattr__(self, "NOMPRES", self.INFLPRES)
        if math.isnan(self.INFLPRES):
            object.__setattr__(self, "INFLPRES", self.NOMPRES)
        if not self.NOMPRES > 0.0:  # (4.E2b) divides by it; NaN: both absent
            raise TyreFileError("MF-Tyre 6.x needs a positive nominal pressure "
                                "(NOMPRES, or INFLPRES)", file=source, key="NOMPRES")
        if not self.INFLPRES > 0.0:
            raise TyreFileError("the inflation pressure must be positive", file=source,
                                key="INFLPRES")
        for key, what in (("FNOMIN", "the nominal load"), ("UNLOADED_RADIUS",
                          "the unloaded radius"), ("LFZO", "λFz0 (F'_z0 = FNOMIN·LFZO, (4.E1))"),
                          ("VERTICAL_STIFFNESS", "the vertical stiffness"),
                          ("LONGVL", "the reference speed LONGVL")):
            if not getattr(self, key) > 0.0:
                raise TyreFileError(f"{what} must be positive", file=source, key=key)
        if self.VXLOW <= 0.0:
            raise TyreFileError("VXLOW must be positive", file=source, key="VXLOW")
        root = (self.VERTICAL_STIFFNESS * self.UNLOADED_RADIUS / self.FNOMIN) ** 2 \
            - 4.0 * self.Q_FZ2
        if root < 0.0:
            raise TyreFileError(
                "Q_FZ2 is too large for VERTICAL_STIFFNESS: q_Fz1 = √((C_z0·R0/F_z0)² − 4·q_Fz2)"
                " has no real value", file=source, key="Q_FZ2")

    def _derive(self) -> None:
        root = (self.VERTICAL_STIFFNESS * self.UNLOADED_RADIUS / self.FNOMIN) ** 2 \
            - 4.0 * self.Q_FZ2
        derived = {
            "Fz0": self.FNOMIN,
            "Fz0s": self.FNOMIN * self.LFZO,                                 # (4.E1)
            "R0": self.UNLOADED_RADIUS,
            "p0": self.NOMPRES,
            "Q_FZ1": math.sqrt(root),                                        # paper (4)
            "is_62": round(self.FITTYP) == 62,
        }
        for key, value in derived.items():
            object.__setattr__(self, key, value)

    def edited(self, changed: Mapping[str, float]) -> MF6Parameters | None:
        """A copy with the coefficients ``changed`` (SI) set; None when the edit needs the
        full build (a required, pressure, range or vertical key, λFz0, or a non-number)."""
        if not changed.keys().isdisjoint(_REBUILD_KEYS):
            return None
        new = object.__new__(MF6Parameters)
        for key in MF6Parameters.__slots__:
            object.__setattr__(new, key, getattr(self, key))
        for key, raw in changed.items():
            if key not in _KEY_SET:
                continue  # not a 6.x key: nothing here reads it
            if isinstance(raw, str) or not math.isfinite(value := float(raw)):
                return None
            object.__setattr__(new, key, value)
        new._derive()
        return new

    @classmethod
    def from_mapping(cls, values: Mapping[str, float], *, source: str = "<parameters>"
                     ) -> MF6Parameters:
        return cls(values, source=source)

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError("MF6Parameters is immutable; build a new one")

    def as_dict(self) -> dict[str, float]:
        """The file parameters (derived constants excluded)."""
        return {key: getattr(self, key) for key in KEYS}

    def __repr__(self) -> str:
        return (f"<MF6Parameters from {self.source}: FITTYP={self.FITTYP:g} "
                f"FNOMIN={self.FNOMIN} NOMPRES={self.NOMPRES}>")
