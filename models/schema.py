"""The known `.tir` parameters of MF-Tyre 5.2, MF-MCTyre 1.1 and SWIFT-Tyre 1.0.

One :class:`ParamSpec` per ``(section, key)``: the manual's symbol and table text, a
default, the physical dimension (for [UNITS] conversion) and the models that use it.
Sources, by table of the Delft-Tyre users manual (2002):

- MF-Tyre 5.2: Tables 1, 3, 4, 6–17;  MF-MCTyre 1.1: Tables 24, 26–39;
- SWIFT-Tyre 1.0: Table 53 and the example property file that follows it;
- the standard [MDI_HEADER], [UNITS], [MODEL], [DIMENSION] and range keys of that file.

Readings of the tables (each one here, once):

- PDF typos in keys are fixed: Table 13/35 prints RBV1..RBV4 for r_By1..r_By4 → RBY1..RBY4.
- Table 7 repeats "alpha influence on Fx" for LYKA; Table 29 has the right text (kappa
  influence on Fy), which is used. Table 7 prints λ_yκ for LVYKA; it is λ_Vyκ.
- Where MF-MCTyre gives a key another meaning (PDY2 is an exponent in (133), PKY2/PKY3 and
  PTY2/PTY3 swap the roles of shape and load factor in (135), (190), …) the MF-MCTyre
  symbol, text and default are a :class:`Variant`; ``spec.for_model(ModelKind.MC11)``
  applies it. PARAMETERS itself holds the MF-Tyre 5.2 reading.
- Defaults: every λ is 1 (docs/readings.md: a missing λ is 1; files switch shifts off
  by writing 0 explicitly). MF coefficients are 0 (the term switched off, Table 1's
  convention) except where 0 would leave a model undefined or without its main effect
  (shape factors, peak friction, slip stiffness, …); those take the value of the manual's
  example tyre 205/60 R15 and say so in ``default_source``.
- All Magic Formula coefficients are dimensionless ("The parameters used in formulae are
  dimensionless", MF-Tyre history list): angles inside the formulas are radians whatever
  [UNITS] ANGLE says, so PDY3, PHY3, … are not converted.

The [UNITS] section's own keys are specs too (section "UNITS"), so ``find("MASS", "UNITS")``
is the mass unit and ``find("MASS", "INERTIA")`` the tyre mass.
"""

from __future__ import annotations

from collections.abc import Iterable
from enum import StrEnum
from typing import Literal

import pydantic

from models.units import (
    ACCELERATION,
    ANGLE,
    DAMPING,
    DIMENSIONLESS,
    FORCE,
    FREQUENCY,
    LENGTH,
    MASS,
    SPEED,
    STIFFNESS,
    TIME,
    Dimension,
)
from models.units import INERTIA as INERTIA_DIM


class ModelKind(StrEnum):
    MF52 = "MF-Tyre 5.2"
    MC11 = "MF-MCTyre 1.1"
    SWIFT10 = "SWIFT-Tyre 1.0"
    MF6X = "MF-Tyre 6.x"


Default = float | str | None


class Variant(pydantic.BaseModel):
    """How one model reads a key differently (None: same as the base spec)."""

    model_config = pydantic.ConfigDict(frozen=True)

    symbol: str | None = None
    explanation: str | None = None
    default: Default = None
    default_source: str | None = None
    has_default: bool = False  # distinguishes "default None" from "not overridden"


class ParamSpec(pydantic.BaseModel):
    """One known key of a `.tir` file (see the module docstring for the readings)."""

    model_config = pydantic.ConfigDict(frozen=True, arbitrary_types_allowed=True)

    key: str  # file key, upper case: "LMUY"
    section: str  # "SCALING_COEFFICIENTS"
    symbol: str  # the manual's symbol, e.g. "λ_μy"
    explanation: str  # the manual's table text
    default: Default  # SI; None: no default (absent means "not set")
    dimension: Dimension  # for [UNITS] conversion; DIMENSIONLESS for coefficients
    models: frozenset[ModelKind]  # which models use it
    group: str | None = None  # scaling factors: "pure slip" | "combined slip" | "transient"
    tables: tuple[int, ...] = ()  # the manual's tables that list it
    default_source: str | None = None  # where a non-obvious default comes from
    informational: bool = False  # describes the file; no model equation reads it
    value_type: Literal["number", "text"] = "number"  # what the file's value must be
    variants: tuple[tuple[ModelKind, Variant], ...] = ()

    @property
    def name(self) -> str:
        """``SECTION.KEY``, the qualified name used by the CLI."""
        return f"{self.section}.{self.key}"

    @property
    def is_scaling_factor(self) -> bool:
        return self.group is not None

    def for_model(self, model: ModelKind) -> ParamSpec:
        """This spec as ``model`` reads it (MF-MCTyre's own symbol/text/default)."""
        for kind, variant in self.variants:
            if kind == model:
                update: dict[str, object] = {
                    name: getattr(variant, name)
                    for name in ("symbol", "explanation", "default_source")
                    if getattr(variant, name) is not None
                }
                if variant.has_default:
                    update["default"] = variant.default
                return self.model_copy(update={**update, "variants": ()})
        return self


# --- building blocks ---------------------------------------------------------------
MF = ModelKind.MF52
MC = ModelKind.MC11
SWIFT = ModelKind.SWIFT10
MF6 = ModelKind.MF6X

# SWIFT-Tyre computes its slip forces with MF-Tyre 5.2 (Table 53: "MF-Tyre"), and MF 6.x
# files are evaluated with the MF-Tyre 5.2 equations when the user asks: every MF-Tyre 5.2
# coefficient is used by these models too.
_MF52 = frozenset({MF, SWIFT, MF6})
_MC11 = frozenset({MC})
_MF_AND_MC = _MF52 | _MC11
_SWIFT = frozenset({SWIFT})
_ALL = frozenset(ModelKind)

EXAMPLE = "the manual's example tyre 205/60 R15 (Tire Property File Example)"

_SPECS: list[ParamSpec] = []


_UNSET = object()  # "default not overridden" (None is a legitimate default)


def _mc(
    symbol: str | None = None,
    explanation: str | None = None,
    default: object = _UNSET,
    default_source: str | None = None,
) -> tuple[tuple[ModelKind, Variant], ...]:
    """The MF-MCTyre 1.1 reading of a key, where its tables differ from MF-Tyre 5.2."""
    variant = Variant(
        symbol=symbol,
        explanation=explanation,
        default=None if default is _UNSET else default,  # type: ignore[arg-type]
        default_source=default_source,
        has_default=default is not _UNSET,
    )
    return ((MC, variant),)


def _add(
    section: str,
    key: str,
    symbol: str,
    explanation: str,
    default: Default = 0.0,
    *,
    dim: Dimension = DIMENSIONLESS,
    models: Iterable[ModelKind] = _MF_AND_MC,
    group: str | None = None,
    tables: tuple[int, ...] = (),
    source: str | None = None,
    info: bool = False,
    text: bool | None = None,
    variants: tuple[tuple[ModelKind, Variant], ...] = (),
) -> None:
    """One spec; ``text`` defaults to "the default is a string"."""
    _SPECS.append(
        ParamSpec(
            key=key,
            section=section,
            symbol=symbol,
            explanation=explanation,
            default=default,
            dimension=dim,
            models=frozenset(models),
            group=group,
            tables=tables,
            default_source=source,
            informational=info,
            value_type="text" if (isinstance(default, str) if text is None else text)
            else "number",
            variants=variants,
        )
    )


# --- [MDI_HEADER] ------------------------------------------------------------------
_S = "MDI_HEADER"
_add(_S, "FILE_TYPE", "-", "Type of the property file ('tir')", "tir", models=_ALL, info=True)
_add(_S, "FILE_VERSION", "-", "Version of the file format", 3.0, models=_ALL, info=True)
_add(_S, "FILE_FORMAT", "-", "Storage format ('ASCII')", "ASCII", models=_ALL, info=True)

# --- [UNITS]: the names of the file's units (the values are unit names, not numbers) ---
_S = "UNITS"
for _key, _unit, _what in (
    ("LENGTH", "meter", "lengths"),
    ("FORCE", "newton", "forces"),
    ("ANGLE", "radians", "angles"),
    ("MASS", "kg", "masses"),
    ("TIME", "second", "times"),
):
    _add(_S, _key, "-", f"Unit of all {_what} in the file", _unit, models=_ALL, info=True)

# --- [MODEL] -----------------------------------------------------------------------
_S = "MODEL"
_add(
    _S, "PROPERTY_FILE_FORMAT", "-",
    "Property file format, e.g. 'MF_05', 'PAC2002', 'SWIFT-TYRE', 'MF-MCTYRE'",
    None, models=_ALL, info=True, text=True,
)
_add(
    _S, "FITTYP", "-",
    "Magic Formula version of the fit: 6 or 21 for MF-Tyre 5.2, 5 for 5.0, 61/62 for "
    "MF 6.x (the manual's example spells the key FITITYP)",
    None, models=_ALL, info=True,
)
_add(_S, "TYPE", "-", "Kind of tyre, e.g. 'CAR'", None, models=_ALL, info=True, text=True)
_add(
    _S, "USE_MODE", "-",
    "Type of calculation: 0 Fz only, 1 Fx/My, 2 Fy/Mx/Mz, 3 uncombined, 4 combined; "
    "+10 relaxation, +20 rigid ring (SWIFT); negative: mirrored tyre",
    4.0, models=_ALL, tables=(18, 40, 52),
    source="4 (steady-state combined slip, Table 18) when the file does not say",
)
for _i in (1, 2, 3):
    _add(
        _S, f"MFSAFE{_i}", "-",
        "Written by MF-Tool (the manual's example has it); not described in the manual "
        "and not read by the model equations",
        None, models=_ALL, info=True,
    )
_add(
    _S, "LONGVL", "V_ref",
    "Measurement speed (Table 16/38 V_ref; SWIFT: reference speed V_0 of (200), derived "
    "from Test Trailer measurement conditions). Should be defined and positive (Table 1)",
    16.667, dim=SPEED, models=_ALL, tables=(16, 38, 53), source=EXAMPLE,
)
_add(
    _S, "VXLOW", "V_x,low",
    "Speed below which the slip quantities are faded out (low-speed treatment); in the "
    "manual's example file, not described in its tables",
    1.0, dim=SPEED, models=_ALL, source=EXAMPLE,
)
_add(
    _S, "TYRESIDE", "-",
    "Side of the vehicle the tyre was measured for ('LEFT'/'RIGHT'); informational",
    None, models=_ALL, info=True, text=True,
)
_add(
    _S, "ROAD_INCREMENT", "-",
    "Sample interval road data (typically 0.1–0.2 m; values below 0.01 m are ignored)",
    0.1, dim=LENGTH, models=_SWIFT, tables=(53,), source=EXAMPLE,
)
_add(
    _S, "ROAD_DIRECTION", "-",
    ">0 driving in positive x-direction, <0 driving in negative x-direction",
    1.0, models=_SWIFT, tables=(53,), source=EXAMPLE,
)

# --- [DIMENSION] -------------------------------------------------------------------
_S = "DIMENSION"
_add(
    _S, "UNLOADED_RADIUS", "R_0", "Free tire radius", 0.3135, dim=LENGTH, models=_ALL,
    tables=(3, 26, 53), source=EXAMPLE,
)
_add(
    _S, "WIDTH", "W", "Nominal section width of the tire (MF-MCTyre: r_t = 0.5·W, (99))",
    0.205, dim=LENGTH, models=_ALL, tables=(26,), source=EXAMPLE,
)
_add(
    _S, "ASPECT_RATIO", "-", "Nominal aspect ratio (section height / width)", 0.6,
    models=_ALL, source=EXAMPLE, info=True,
)
_add(
    _S, "RIM_RADIUS", "-", "Nominal rim radius (SWIFT: with BOTTOM_OFFST sets where "
    "bottoming can start)", 0.19, dim=LENGTH, models=_ALL, source=EXAMPLE,
)
_add(
    _S, "RIM_WIDTH", "-", "Rim width (0 in the manual's example: not given)", 0.0,
    dim=LENGTH, models=_ALL, source=EXAMPLE, info=True,
)

# --- [INERTIA] (SWIFT, Table 53; normalised per docs/readings.md "Masses and inertias") ---
_S = "INERTIA"
_add(_S, "MASS", "m_0", "Tire mass", 9.3, dim=MASS, models=_SWIFT, tables=(48, 53),
     source=EXAMPLE)
for _key, _text in (
    ("I_AY", "Value to be added to wheel rim (multiply with I_0 = m_0·R_0²)"),
    ("I_AXZ", "Value to be added to wheel rim (multiply with I_0 = m_0·R_0²)"),
    ("I_BY", "Tire belt moment of inertia about Y-axis (times I_0) / Belt wind-up "
             "frequency — gyroscopic effects"),
    ("I_BXZ", "Tire belt moment of inertia about X and Z-axis (times I_0) / Belt camber "
              "and yaw frequency — gyroscopic effects"),
    ("I_R", "Residual mass moment of inertia about Z-axis (times I_0), tuned value for "
            "optimal performance"),
    ("M_A", "Value to be added to wheel rim (multiply with m_0)"),
    ("M_B", "Normalized belt mass m_b (times m_0), Table 48 / Translation belt frequencies"),
    ("M_R", "Residual mass (times m_0), tuned value for optimal performance"),
):
    _defaults = {"I_AY": 0.109406207, "I_AXZ": 0.0711140344, "I_BY": 0.695823475,
                 "I_BXZ": 0.356664234, "I_R": 0.0547031034, "M_A": 0.23655914,
                 "M_B": 0.76344086, "M_R": 0.107526882}
    _symbol = "m_b" if _key == "M_B" else "-"
    _add(_S, _key, _symbol, _text, _defaults[_key], models=_SWIFT, tables=(53,),
         source=EXAMPLE)
_add(
    _S, "C_GRV", "c_grv",
    "Gravity constant in F_grv = c_grv·m_b·m_0 (207); an acceleration (m/s²), negative "
    "along the upward z-axis",
    -9.81, dim=ACCELERATION, models=_SWIFT, tables=(49, 53), source=EXAMPLE,
)

# --- [CONTACT_PATCH] (SWIFT, Table 53) ------------------------------------------------
_S = "CONTACT_PATCH"
_add(_S, "Q_A2", "q_a2", "Contact length coefficient of F_z/F_z0 in (231) / Relaxation "
     "length & enveloping behaviour", 0.0353429027, models=_SWIFT, tables=(53,),
     source=EXAMPLE)
_add(_S, "Q_A1", "q_a1", "Contact length coefficient of √(F_z/F_z0) in (231) / "
     "Relaxation length & enveloping behaviour", 0.135228475, models=_SWIFT,
     tables=(53,), source=EXAMPLE)
_add(_S, "Q_LBF", "q_λbf", "Length of the basic function over the rigid-wheel response "
     "(225) / Enveloping behaviour", 1.0, models=_SWIFT, tables=(53,), source=EXAMPLE)
_add(_S, "Q_LOS1", "q_λos1", "Height threshold (times R_0) for the basic-function offset "
     "(226) / Enveloping behaviour", 0.01, models=_SWIFT, tables=(53,), source=EXAMPLE)
_add(_S, "Q_LOS2", "q_λos2", "Basic-function offset factor (226) / Enveloping behaviour",
     0.4, models=_SWIFT, tables=(53,), source=EXAMPLE)
_add(_S, "Q_LIMP1", "q_λimp1", "Shift of the two-point follower per contact length a "
     "(227) / Enveloping behaviour", 0.8, models=_SWIFT, tables=(53,), source=EXAMPLE)
_add(_S, "Q_LIMP2", "q_λimp2", "Shift of the two-point follower per a² (227) / "
     "Enveloping behaviour; multiplies a², so its unit is 1/length (1/m)", 0.0,
     dim=Dimension(length=-1), models=_SWIFT, tables=(53,), source=EXAMPLE)
_add(_S, "Q_KC1", "q_kc1", "Tread damping k_cx/c_cx at standstill (235), tuned value for "
     "optimal performance / Tire damping for low speed; k/c is a time constant (s)",
     0.106328549, dim=TIME, models=_SWIFT, tables=(53,), source=EXAMPLE)
_add(_S, "Q_KC2", "q_kc2", "Speed decrease of k_cx/c_cx (235), tuned value for optimal "
     "performance / Tire damping for low speed; multiplies |V_x|, so its unit is s/m",
     6.6668, dim=Dimension(length=-1, time=1), models=_SWIFT, tables=(53,),
     source=EXAMPLE)
_add(_S, "Q_AMIN", "q_αmin", "Band of modified adhesion around zero slip (233), tuned "
     "value for optimal performance / Aligning moment for short wavelength around "
     "slip=0", 0.3, models=_SWIFT, tables=(53,), source=EXAMPLE)
_add(_S, "FLT_A", "-", "Contact length filter, tuned value for optimal performance / "
     "Contact length for load variations. The manual gives no unit; read as the cut-off "
     "(1/s) of a first-order filter on a (2000 in the example: far above the model's "
     "100 Hz range, so a light filter)", 2000.0, dim=FREQUENCY, models=_SWIFT,
     tables=(53,), source=EXAMPLE)

# --- [VERTICAL] ------------------------------------------------------------------
_S = "VERTICAL"
_add(_S, "VERTICAL_STIFFNESS", "C_z", "Tire vertical stiffness (SWIFT: at nominal load, "
     "(221) / Vertical stiffness + vertical belt frequency)", 196261.0, dim=STIFFNESS,
     models=_ALL, tables=(3, 26, 53), source=EXAMPLE)
_add(_S, "VERTICAL_DAMPING", "K_z", "Tire vertical damping", 50.0, dim=DAMPING,
     models=_ALL, tables=(3, 26, 53), source=EXAMPLE)
_add(_S, "BREFF", "B", "Low load stiffness eff. rolling radius", 8.4, models=_ALL,
     tables=(4, 27), source="the manual's Figure 6 passenger-car values B=8.4, D=0.27, "
     "F=0.045")
_add(_S, "DREFF", "D", "Peak value of effective rolling radius", 0.27, models=_ALL,
     tables=(4, 27), source="the manual's Figure 6 passenger-car values")
_add(_S, "FREFF", "F", "High load stiffness effective rolling radius", 0.045,
     models=_ALL, tables=(4, 27), source="the manual's Figure 6 passenger-car values")
_add(_S, "FNOMIN", "F_z0", "Nominal wheel load (SWIFT: (201), defined value for "
     "measurement programme / Tire load rating)", 4000.0, dim=FORCE, models=_ALL,
     tables=(4, 27, 53), source=EXAMPLE)
_add(_S, "Q_RE0", "q_re0", "Tire radius scaling coefficient (218) / Free tire and "
     "effective tire radius", 1.0, models=_SWIFT, tables=(49, 53),
     source="1: free radius R_Ω = R_0 at standstill (218)")
_add(_S, "Q_V1", "q_V1", "Tire growth coefficient (217) / Tire growth due to speed", 0.0,
     models=_SWIFT, tables=(49, 53))
_add(_S, "Q_V2", "q_V2", "Vertical force speed coefficient (220) / Speed effect on "
     "vertical stiffness", 0.0, models=_SWIFT, tables=(49, 53))
_add(_S, "Q_FZ2", "q_Fz2", "Vertical force coefficient (220) / Progressiveness of "
     "vertical load for deflection (0: linear spring C_z)", 0.0, models=_SWIFT,
     tables=(49, 53))
_add(_S, "Q_FCX", "q_Fcx", "Brake force stiffness scaling coefficient (220) / Decrease "
     "in vertical stiffness due to brake slip force", 0.0, models=_SWIFT, tables=(49, 53))
_add(_S, "Q_FCY", "q_Fcy", "Side force stiffness scaling coefficient (220) / Decrease in "
     "vertical stiffness due to side slip force", 0.0, models=_SWIFT, tables=(49, 53))
_add(_S, "BOTTOM_OFFST", "-", "With RIM_RADIUS, the maximum radius where bottoming can "
     "start to occur (Figure 42)", 0.01, dim=LENGTH, models=_SWIFT, source=EXAMPLE)
_add(_S, "BOTTOM_TRNSF", "-", "Size of the transition range where the normal spring "
     "curve is smoothly changed into the bottoming spring curve; a force (Figure 42)",
     1000.0, dim=FORCE, models=_SWIFT, source=EXAMPLE)
_add(_S, "BOTTOM_STIFF", "-", "Linear vertical stiffness of the tyre-wheel assembly when "
     "the tyre is bottoming (first estimate: ten times the vertical stiffness)", 2.0e6,
     dim=STIFFNESS, models=_SWIFT, source=EXAMPLE)

# --- ranges: the validity range of the MF-Dataset ("Tire Model Output at Extreme Input
# Values"). FZMAX has no default: its value is specific to a tyre, absent means no limit.
_RANGE = "defines the validity range of the MF-Dataset"
_add("LONG_SLIP_RANGE", "KPUMIN", "κ_min", f"Minimum valid longitudinal slip; {_RANGE}",
     -1.5, models=_ALL, source=EXAMPLE)
_add("LONG_SLIP_RANGE", "KPUMAX", "κ_max", f"Maximum valid longitudinal slip; {_RANGE}",
     1.5, models=_ALL, source=EXAMPLE)
_add("SLIP_ANGLE_RANGE", "ALPMIN", "α_min", f"Minimum valid slip angle; {_RANGE}",
     -1.5708, dim=ANGLE, models=_ALL, source=EXAMPLE)
_add("SLIP_ANGLE_RANGE", "ALPMAX", "α_max", f"Maximum valid slip angle; {_RANGE}",
     1.5708, dim=ANGLE, models=_ALL, source=EXAMPLE)
_CAMBER_MC = ("±60° (1.0472 rad) for motorcycle tyres, which run to 50–55° camber; "
              "our choice, the manual gives no value")
_add("INCLINATION_ANGLE_RANGE", "CAMMIN", "γ_min", f"Minimum valid camber angle; {_RANGE}",
     -0.2619, dim=ANGLE, models=_ALL, source=EXAMPLE,
     variants=_mc(default=-1.0472, default_source=_CAMBER_MC))
_add("INCLINATION_ANGLE_RANGE", "CAMMAX", "γ_max", f"Maximum valid camber angle; {_RANGE}",
     0.2619, dim=ANGLE, models=_ALL, source=EXAMPLE,
     variants=_mc(default=1.0472, default_source=_CAMBER_MC))
_add("VERTICAL_FORCE_RANGE", "FZMIN", "F_zmin", f"Minimum valid wheel load; {_RANGE}",
     0.0, dim=FORCE, models=_ALL, source=EXAMPLE)
_add("VERTICAL_FORCE_RANGE", "FZMAX", "F_zmax", f"Maximum valid wheel load; {_RANGE}",
     None, dim=FORCE, models=_ALL,
     source="none: the example's 9000 N is specific to that tyre; absent means no limit")

# --- [SCALING_COEFFICIENTS]: Tables 6–8 (MF-Tyre 5.2) and 28–30 (MF-MCTyre 1.1) -------
_S = "SCALING_COEFFICIENTS"
_PURE, _COMBINED, _TRANSIENT = "pure slip", "combined slip", "transient"
_MF_ONLY = _MF52  # in Tables 6–8, not in 28–30
_MC_ONLY = _MC11  # in Tables 28–30, not in 6–8
for _key, _symbol, _text, _models, _group, _mc_text in (
    ("LFZO", "λ_Fz0", "Scale factor of nominal (rated) load", _MF_AND_MC, _PURE,
     "Scale factor of nominal load"),
    ("LCX", "λ_Cx", "Scale factor of Fx shape factor", _MF_AND_MC, _PURE, None),
    ("LMUX", "λ_μx", "Scale factor of Fx peak friction coefficient", _MF_AND_MC, _PURE,
     None),
    ("LEX", "λ_Ex", "Scale factor of Fx curvature factor", _MF_AND_MC, _PURE, None),
    ("LKX", "λ_Kx", "Scale factor of Fx slip stiffness", _MF_AND_MC, _PURE, None),
    ("LHX", "λ_Hx", "Scale factor of Fx horizontal shift", _MF_ONLY, _PURE, None),
    ("LVX", "λ_Vx", "Scale factor of Fx vertical shift", _MF_AND_MC, _PURE, None),
    ("LGAX", "λ_γx", "Scale factor of camber for Fx", _MF_AND_MC, _PURE, None),
    ("LCY", "λ_Cy", "Scale factor of Fy shape factor", _MF_AND_MC, _PURE, None),
    ("LMUY", "λ_μy", "Scale factor of Fy peak friction coefficient", _MF_AND_MC, _PURE,
     None),
    ("LEY", "λ_Ey", "Scale factor of Fy curvature factor", _MF_AND_MC, _PURE, None),
    ("LKY", "λ_Ky", "Scale factor of Fy cornering stiffness", _MF_AND_MC, _PURE, None),
    ("LCC", "λ_Cγ", "Scale factor of camber shape factor", _MC_ONLY, _PURE, None),
    ("LKC", "λ_Kγ", "Scale factor of camber stiffness (K-factor)", _MC_ONLY, _PURE, None),
    ("LEC", "λ_Eγ", "Scale factor of camber curvature factor", _MC_ONLY, _PURE, None),
    ("LHY", "λ_Hy", "Scale factor of Fy horizontal shift", _MF_AND_MC, _PURE, None),
    ("LVY", "λ_Vy", "Scale factor of Fy vertical shift", _MF_ONLY, _PURE, None),
    ("LGAY", "λ_γy", "Scale factor of camber for Fy", _MF_AND_MC, _PURE,
     "Scale factor of camber force stiffness"),
    ("LTR", "λ_t", "Scale factor of peak of pneumatic trail", _MF_AND_MC, _PURE, None),
    ("LRES", "λ_Mr", "Scale factor for offset of residual torque", _MF_AND_MC, _PURE,
     "Scale factor of peak of residual torque"),
    ("LGAZ", "λ_γz", "Scale factor of camber for Mz", _MF_AND_MC, _PURE,
     "Scale factor of camber torque stiffness"),
    ("LMX", "λ_Mx", "Scale factor of overturning couple", _MF_AND_MC, _PURE, None),
    ("LVMX", "λ_VMx", "Scale factor of Mx vertical shift", _MF_AND_MC, _PURE, None),
    ("LMY", "λ_My", "Scale factor of rolling resistance torque", _MF_AND_MC, _PURE, None),
    ("LXAL", "λ_xα", "Scale factor of alpha influence on Fx", _MF_AND_MC, _COMBINED, None),
    ("LYKA", "λ_yκ", "Scale factor of kappa influence on Fy", _MF_AND_MC, _COMBINED, None),
    ("LVYKA", "λ_Vyκ", "Scale factor of kappa induced Fy", _MF_ONLY, _COMBINED, None),
    ("LKYKA", "λ_Fyκ", "Scale factor of kappa induced Fy", _MC_ONLY, _COMBINED, None),
    ("LS", "λ_s", "Scale factor of moment arm of Fx", _MF_AND_MC, _COMBINED, None),
    ("LSGKP", "λ_σκ", "Scale factor of relaxation length of Fx", _MF_AND_MC, _TRANSIENT,
     None),
    ("LSGAL", "λ_σα", "Scale factor of relaxation length of Fy", _MF_AND_MC, _TRANSIENT,
     None),
    ("LGYR", "λ_gyr", "Scale factor of gyroscopic torque", _MF_AND_MC, _TRANSIENT, None),
):
    _in_mf = MF in _models
    _in_mc = MC in _models
    _tables = (
        ((6,) if _group == _PURE else (7,) if _group == _COMBINED else (8,)) if _in_mf else ()
    ) + (((28,) if _group == _PURE else (29,) if _group == _COMBINED else (30,))
         if _in_mc else ())
    _add(_S, _key, _symbol, _text, 1.0, models=_models, group=_group, tables=_tables,
         variants=_mc(explanation=_mc_text) if _mc_text else ())


# --- Magic Formula coefficients ------------------------------------------------------
def _coefficients(
    section: str,
    rows: Iterable[tuple],
) -> None:
    """Rows ``(key, symbol, text, models, tables[, default[, source[, mc variant]]])``."""
    for row in rows:
        key, symbol, text, models, tables, *rest = row
        default = rest[0] if len(rest) > 0 else 0.0
        source = rest[1] if len(rest) > 1 else (EXAMPLE if default else None)
        variants = rest[2] if len(rest) > 2 else ()
        _add(section, key, symbol, text, default, models=models, tables=tables,
             source=source, variants=variants)


_MUST = f"must not be 0 for a finite model; default from {EXAMPLE}"

_coefficients("LONGITUDINAL_COEFFICIENTS", [
    # Tables 9 / 31: pure slip
    ("PCX1", "p_Cx1", "Shape factor Cfx for longitudinal force", _MF_AND_MC, (9, 31),
     1.6846, _MUST),
    ("PDX1", "p_Dx1", "Longitudinal friction μx at Fznom", _MF_AND_MC, (9, 31), 1.2096,
     _MUST),
    ("PDX2", "p_Dx2", "Variation of friction μx with load", _MF_AND_MC, (9, 31)),
    ("PDX3", "p_Dx3", "Variation of friction μx with camber", _MF_AND_MC, (1, 9, 24, 31)),
    ("PEX1", "p_Ex1", "Longitudinal curvature Efx at Fznom", _MF_AND_MC, (9, 31)),
    ("PEX2", "p_Ex2", "Variation of curvature Efx with load", _MF_AND_MC, (9, 31)),
    ("PEX3", "p_Ex3", "Variation of curvature Efx with load squared", _MF_AND_MC, (9, 31)),
    ("PEX4", "p_Ex4", "Factor in curvature Efx while driving", _MF_AND_MC, (9, 31)),
    ("PKX1", "p_Kx1", "Longitudinal slip stiffness Kfx/Fz at Fznom", _MF_AND_MC, (9, 31),
     21.512, _MUST),
    ("PKX2", "p_Kx2", "Variation of slip stiffness Kfx/Fz with load", _MF_AND_MC, (9, 31)),
    ("PKX3", "p_Kx3", "Exponent in slip stiffness Kfx/Fz with load", _MF_AND_MC, (9, 31)),
    # MF-MCTyre has no PHX: S_Hx follows from the rolling resistance (125).
    ("PHX1", "p_Hx1", "Horizontal shift Shx at Fznom", _MF52, (9,)),
    ("PHX2", "p_Hx2", "Variation of shift Shx with load", _MF52, (9,)),
    ("PVX1", "p_Vx1", "Vertical shift Svx/Fz at Fznom", _MF_AND_MC, (9, 31)),
    ("PVX2", "p_Vx2", "Variation of shift Svx/Fz with load", _MF_AND_MC, (9, 31)),
    # Tables 12 / 34: combined slip
    ("RBX1", "r_Bx1", "Slope factor for combined slip Fx reduction", _MF_AND_MC, (12, 34),
     12.35, _MUST),
    ("RBX2", "r_Bx2", "Variation of slope Fx reduction with kappa", _MF_AND_MC, (12, 34)),
    ("RBX3", "r_Bx3", "Influence of camber on stiffness for Fx combined", _MC11, (34,)),
    ("RCX1", "r_Cx1", "Shape factor for combined slip Fx reduction", _MF_AND_MC, (12, 34),
     1.0918, _MUST),
    ("REX1", "r_Ex1", "Curvature factor of combined Fx", _MF_AND_MC, (1, 12, 24, 34)),
    ("REX2", "r_Ex2", "Curvature factor of combined Fx with load", _MF_AND_MC,
     (1, 12, 24, 34)),
    ("RHX1", "r_Hx1", "Shift factor for combined slip Fx reduction", _MF_AND_MC, (12, 34)),
    # Tables 17 / 39: transient
    ("PTX1", "p_Tx1", "Relaxation length SigKap0/Fz at Fznom", _MF_AND_MC, (17, 39), 1.0,
     _MUST),
    ("PTX2", "p_Tx2", "Variation of SigKap0/Fz with load", _MF_AND_MC, (17, 39)),
    ("PTX3", "p_Tx3", "Variation of SigKap0/Fz with exponent of load", _MF_AND_MC,
     (17, 39)),
])

_coefficients("OVERTURNING_COEFFICIENTS", [
    ("QSX1", "q_sx1", "Lateral force induced overturning couple", _MF_AND_MC, (15, 37)),
    ("QSX2", "q_sx2", "Camber induced overturning couple", _MF_AND_MC, (15, 37)),
    ("QSX3", "q_sx3", "Fy induced overturning couple", _MF_AND_MC, (15, 37)),
])

_MC_PKY3 = ("2.1297: makes (135) at γ = 0 the MF-Tyre 5.2 form of the manual's example "
            "(PKY2 = 2, PKY3 = the example's PKY2); must not be 0")
_coefficients("LATERAL_COEFFICIENTS", [
    # Tables 10 / 32: pure slip
    ("PCY1", "p_Cy1", "Shape factor Cfy for lateral forces", _MF_AND_MC, (10, 32), 1.1931,
     _MUST),
    ("PCY2", "p_Cy2", "Shape factor Cfc for camber forces", _MC11, (32,), 0.5,
     "0.5: a mid-range camber shape factor (C_y + C_γ < 2, (129)); our choice, the "
     "camber force itself is off while PKY6 = PKY7 = 0"),
    ("PDY1", "p_Dy1", "Lateral friction μy", _MF_AND_MC, (10, 32), -0.99006, _MUST),
    ("PDY2", "p_Dy2", "Variation of friction μy with load", _MF_AND_MC, (10, 32), 0.0, None,
     _mc(explanation="Exponent lateral friction μy (133)")),
    ("PDY3", "p_Dy3", "Variation of friction μy with squared camber", _MF_AND_MC, (10, 32)),
    ("PEY1", "p_Ey1", "Lateral curvature Efy at Fznom", _MF_AND_MC, (10, 32)),
    ("PEY2", "p_Ey2", "Variation of curvature Efy with load", _MF_AND_MC, (10, 32), 0.0,
     None, _mc(explanation="Variation of curvature Efy with camber squared (134)")),
    ("PEY3", "p_Ey3", "Zero order camber dependency of curvature Efy", _MF_AND_MC,
     (10, 32), 0.0, None, _mc(explanation="Asymmetric curvature Efy at Fznom")),
    ("PEY4", "p_Ey4", "Variation of curvature Efy with camber", _MF_AND_MC, (10, 32), 0.0,
     None, _mc(explanation="Asymmetric curvature Efy with camber")),
    ("PEY5", "p_Ey5", "Camber curvature Efc", _MC11, (32,)),
    ("PKY1", "p_Ky1", "Maximum value of stiffness Kfy/Fznom", _MF_AND_MC, (10, 32),
     -14.946, _MUST),
    ("PKY2", "p_Ky2", "Load at which Kfy reaches maximum value", _MF_AND_MC, (10, 32),
     2.1297, _MUST,
     _mc(explanation="Curvature of stiffness Kfy (135)", default=2.0,
         default_source="2: the sin(2·arctan) form of MF-Tyre 5.2 (36)")),
    ("PKY3", "p_Ky3", "Variation of Kfy/Fznom with camber", _MF_AND_MC, (10, 32), 0.0, None,
     _mc(explanation="Peak stiffness factor (135)", default=2.1297,
         default_source=_MC_PKY3)),
    ("PKY4", "p_Ky4", "Peak stiffness variation with camber squared", _MC11, (32,)),
    ("PKY5", "p_Ky5", "Lateral stiffness dependency with camber squared", _MC11, (32,)),
    ("PKY6", "p_Ky6", "Camber stiffness factor Kfc", _MC11, (32,)),
    ("PKY7", "p_Ky7", "Vertical load dependency of camber stiffness Kfc", _MC11, (32,)),
    ("PHY1", "p_Hy1", "Horizontal shift Shy at Fznom", _MF_AND_MC, (10, 32)),
    ("PHY2", "p_Hy2", "Variation of shift Shy with load", _MF52, (10,)),
    ("PHY3", "p_Hy3", "Variation of shift Shy with camber", _MF52, (10,)),
    ("PVY1", "p_Vy1", "Vertical shift in Svy/Fz at Fznom", _MF52, (10,)),
    ("PVY2", "p_Vy2", "Variation of shift Svy/Fz with load", _MF52, (10,)),
    ("PVY3", "p_Vy3", "Variation of shift Svy/Fz with camber", _MF52, (10,)),
    ("PVY4", "p_Vy4", "Variation of shift Svy/Fz with camber and load", _MF52, (10,)),
    # Tables 13 / 35: combined slip (printed RBV1..RBV4)
    ("RBY1", "r_By1", "Slope factor for combined Fy reduction", _MF_AND_MC, (13, 35),
     6.461, _MUST),
    ("RBY2", "r_By2", "Variation of slope Fy reduction with alpha", _MF_AND_MC, (13, 35)),
    ("RBY3", "r_By3", "Shift term for alpha in slope Fy reduction", _MF_AND_MC, (13, 35)),
    ("RBY4", "r_By4", "Influence of camber on stiffness of Fy combined", _MC11, (35,)),
    ("RCY1", "r_Cy1", "Shape factor for combined Fy reduction", _MF_AND_MC, (13, 35),
     1.0812, _MUST),
    ("REY1", "r_Ey1", "Curvature factor of combined Fy", _MF_AND_MC, (1, 13, 24, 35)),
    ("REY2", "r_Ey2", "Curvature factor of combined Fy with load", _MF_AND_MC,
     (1, 13, 24, 35)),
    ("RHY1", "r_Hy1", "Shift factor for combined Fy reduction", _MF_AND_MC, (13, 35)),
    ("RHY2", "r_Hy2", "Shift factor for combined Fy reduction with load", _MF_AND_MC,
     (1, 13, 24, 35)),
    ("RVY1", "r_Vy1", "Kappa induced side force Svyk/Muy*Fz at Fznom", _MF_AND_MC, (13, 35)),
    ("RVY2", "r_Vy2", "Variation of Svyk/Muy*Fz with load", _MF_AND_MC, (13, 35)),
    ("RVY3", "r_Vy3", "Variation of Svyk/Muy*Fz with camber", _MF_AND_MC, (13, 35)),
    ("RVY4", "r_Vy4", "Variation of Svyk/Muy*Fz with alpha", _MF_AND_MC, (13, 35)),
    ("RVY5", "r_Vy5", "Variation of Svyk/Muy*Fz with kappa", _MF_AND_MC, (13, 35)),
    ("RVY6", "r_Vy6", "Variation of Svyk/Muy*Fz with atan (kappa)", _MF_AND_MC, (13, 35)),
    # Tables 17 / 39: transient
    ("PTY1", "p_Ty1", "Peak value of relaxation length Sig_alpha", _MF_AND_MC, (17, 39),
     1.0, _MUST),
    ("PTY2", "p_Ty2", "Shape factor for Sig_alpha", _MF_AND_MC, (17, 39), 1.0, _MUST,
     _mc(explanation="Shape factor for Sig_alpha (190)", default=2.0,
         default_source="2: the sin(2·arctan) form of MF-Tyre 5.2 (89)")),
    ("PTY3", "p_Ty3", "Value of Fznom where Sig_alpha is max.", _MC11, (39,), 1.0,
     "1: σ_α peaks at F_z0 like the manual's example (PTY2 = 1 in (89)); must not be 0"),
])

_coefficients("ROLLING_COEFFICIENTS", [
    ("QSY1", "q_sy1", "Rolling resistance torque coefficient", _MF_AND_MC, (16, 38)),
    ("QSY2", "q_sy2", "Rolling resistance torque depending on Fx", _MF_AND_MC, (16, 38)),
    ("QSY3", "q_sy3", "Rolling resistance torque depending on speed", _MF_AND_MC,
     (1, 16, 24, 38)),
    ("QSY4", "q_sy4", "Rolling resistance torque depending on speed^4", _MF_AND_MC,
     (1, 16, 24, 38)),
])

_SHT = "Sht"  # MF-Tyre 5.2 (52): trail shift; MF-MCTyre (156): residual-torque shift Shr
_coefficients("ALIGNING_COEFFICIENTS", [
    # Tables 11 / 33: pure slip
    ("QBZ1", "q_Bz1", "Trail slope factor for trail Bpt at Fznom", _MF_AND_MC, (11, 33)),
    ("QBZ2", "q_Bz2", "Variation of slope Bpt with load", _MF_AND_MC, (11, 33)),
    ("QBZ3", "q_Bz3", "Variation of slope Bpt with load squared", _MF_AND_MC, (11, 33)),
    ("QBZ4", "q_Bz4", "Variation of slope Bpt with camber", _MF_AND_MC, (11, 33)),
    ("QBZ5", "q_Bz5", "Variation of slope Bpt with absolute camber", _MF_AND_MC, (11, 33)),
    ("QBZ9", "q_Bz9", "Slope factor Br of residual torque Mzr", _MF_AND_MC, (11, 33)),
    ("QBZ10", "q_Bz10", "Slope factor Br of residual torque Mzr", _MF52, (11,)),
    ("QCZ1", "q_Cz1", "Shape factor Cpt for pneumatic trail", _MF_AND_MC, (11, 33), 1.1805,
     _MUST),
    ("QDZ1", "q_Dz1", "Peak trail Dpt = Dpt*(Fz/Fznom*R0)", _MF_AND_MC, (11, 33)),
    ("QDZ2", "q_Dz2", "Variation of peak Dpt with load", _MF_AND_MC, (11, 33)),
    ("QDZ3", "q_Dz3", "Variation of peak Dpt with camber", _MF_AND_MC, (11, 33)),
    ("QDZ4", "q_Dz4", "Variation of peak Dpt with camber squared", _MF_AND_MC, (11, 33)),
    ("QDZ6", "q_Dz6", "Peak residual torque Dmr = Dmr/(Fz*R0)", _MF_AND_MC, (11, 33)),
    ("QDZ7", "q_Dz7", "Variation of peak factor Dmr with load", _MF_AND_MC, (11, 33)),
    ("QDZ8", "q_Dz8", "Variation of peak factor Dmr with camber", _MF_AND_MC, (11, 33)),
    ("QDZ9", "q_Dz9", "Variation of peak factor Dmr with camber and load", _MF_AND_MC,
     (11, 33)),
    ("QDZ10", "q_Dz10", "Variation of peak factor Dmr with camber squared", _MC11, (33,)),
    ("QDZ11", "q_Dz11", "Variation of Dmr with camber squared and load", _MC11, (33,)),
    ("QEZ1", "q_Ez1", "Trail curvature Ept at Fznom", _MF_AND_MC, (11, 33)),
    ("QEZ2", "q_Ez2", "Variation of curvature Ept with load", _MF_AND_MC, (11, 33)),
    ("QEZ3", "q_Ez3", "Variation of curvature Ept with load squared", _MF_AND_MC, (11, 33)),
    ("QEZ4", "q_Ez4", "Variation of curvature Ept with sign of Alpha-t", _MF_AND_MC,
     (11, 33)),
    ("QEZ5", "q_Ez5", "Variation of Ept with camber and sign Alpha-t", _MF_AND_MC,
     (11, 33)),
    ("QHZ1", "q_Hz1", f"Trail horizontal shift {_SHT} at Fznom", _MF_AND_MC, (11, 33), 0.0,
     None, _mc(explanation="Trail horizontal shift Shr at Fznom (156)")),
    ("QHZ2", "q_Hz2", f"Variation of shift {_SHT} with load", _MF_AND_MC, (11, 33), 0.0,
     None, _mc(explanation="Variation of shift Shr with load")),
    ("QHZ3", "q_Hz3", f"Variation of shift {_SHT} with camber", _MF_AND_MC, (11, 33), 0.0,
     None, _mc(explanation="Variation of shift Shr with camber")),
    ("QHZ4", "q_Hz4", f"Variation of shift {_SHT} with camber and load", _MF_AND_MC,
     (11, 33), 0.0, None, _mc(explanation="Variation of shift Shr with camber and load")),
    # Tables 14 / 36: combined slip
    ("SSZ1", "s_sz1", "Nominal value of s/R0 effect of Fx on Mz", _MF_AND_MC, (14, 36)),
    ("SSZ2", "s_sz2", "Variation of distance s/R0 with Fy/Fznom", _MF_AND_MC, (14, 36)),
    ("SSZ3", "s_sz3", "Variation of distance s/R0 with camber", _MF_AND_MC, (14, 36)),
    ("SSZ4", "s_sz4", "Variation of distance s/R0 with load and camber", _MF_AND_MC,
     (14, 36)),
    # Tables 17 / 39: transient
    ("QTZ1", "q_Tz1", "Gyroscopic torque constant", _MF_AND_MC, (17, 39)),
])
_add(
    "ALIGNING_COEFFICIENTS", "MBELT", "m_belt", "Belt mass of the wheel (95)", 0.0,
    dim=MASS, models=_MF_AND_MC, tables=(17, 39),
    source="0: no gyroscopic couple (95) when absent (QTZ1 also defaults to 0)",
)

# --- [STRUCTURAL] (SWIFT rigid ring, Table 53; normalised, docs/readings.md) -----------
_S = "STRUCTURAL"
_RING = f"a consistent rigid-ring set from {EXAMPLE}; 0 would make the ring singular"
for _key, _symbol, _text, _default in (
    ("C_BX0", "c̄_bx0", "Normalized nominal in-plane translation belt stiffness (times "
     "C_t0), (209) / In-plane translation belt frequency — longitudinal relaxation length",
     121.3872),
    ("C_RX", "c̄_rx", "Normalized longitudinal residual stiffness (times C_t0), (228), "
     "tuned value for optimal performance / Longitudinal relaxation length", 391.875),
    ("C_BT0", "c̄_bθ0", "Normalized in-plane rotation (wind-up) belt stiffness (times "
     "C_r0), (210) / Belt wind-up rotation frequency — longitudinal relaxation length",
     61.9617225),
    ("C_BY", "c̄_by", "Normalized out-of-plane translation belt stiffness (times C_t0), "
     "(214) / Out-of-plane translation belt frequency — lateral relaxation length",
     40.049625),
    ("C_RY", "c̄_ry", "Normalized lateral residual stiffness (times C_t0), (229) / "
     "Out-of-plane translation belt frequency — lateral relaxation length", 62.7),
    ("C_BGAM", "c̄_bγ", "Normalized out-of-plane rotation belt stiffness (times C_r0), "
     "(215) / Belt camber / yaw rotation frequency — lateral relaxation length",
     20.3349282),
    ("C_RP", "c̄_rψ", "Normalized yaw residual stiffness (times C_r0), (230), tuned value "
     "for optimal performance / Aligning moment at short wavelength", 55.8213716),
    ("K_BX", "κ_bx", "Damping ratio (203) of the in-plane belt translation, (211) / "
     "damping for in-plane translation belt frequency", 0.113761382),
    ("K_RX", "κ_rx", "Damping ratio (203) of the longitudinal residual spring, (228), "
     "tuned value for optimal performance", 0.45504553),
    ("K_BT", "κ_bθ", "Damping ratio (203) of the belt wind-up, (213) / damping for wind-up "
     "belt frequency", 0.0398641872),
    ("K_BY", "κ_by", "Damping ratio (203) of the lateral belt translation, (214) / damping "
     "for lateral belt frequency", 0.141974205),
    ("K_RY", "κ_ry", "Damping ratio (203) of the lateral residual spring, (229)",
     0.45504553),
    ("K_BGAM", "κ_bγ", "Damping ratio (203) of the belt camber / yaw rotation, (215)",
     0.0185199476),
    ("K_RP", "κ_rψ", "Damping ratio (203) of the yaw residual spring, (230), tuned value "
     "for optimal performance", 0.416698821),
    ("Q_BVX", "q_bVx", "Correction coefficient radial belt stiffness (209) / Change of "
     "in-plane belt translation frequency with speed", 3.9567458),
    ("Q_BVT", "q_bVθ", "Correction coefficient tangential belt stiffness (210) / Change of "
     "wind-up belt rotation frequency with speed", 3.9567458),
):
    _add(_S, _key, _symbol, _text, _default, models=_SWIFT, tables=(49, 51, 53),
         source=_RING)


# --- MF-Tyre 6.1 / 6.2: the keys the 5.2 tables do not have ----------------------------
# Sources: Pacejka, Tire and Vehicle Dynamics 3rd ed. (2012) §4.3 and Table 4.4 ("(4.E..)",
# "(4.xx)"), Besselink, Schmeitz & Pacejka (2010) ("paper (n)"), the MF-Tyre 6.x key names
# and texts of the standard property file. Pressures are in Pa. Defaults: coefficients 0
# (term off); λ 1 except λ_μV 0; turn-slip coefficients the book's example values (§4.3.3),
# used when a file has no [TURNSLIP_COEFFICIENTS] (models.mf6x.parameters).
_MF6_ONLY = frozenset({MF6})
PRESSURE = Dimension(force=1, length=-2)  # Pa
_BOOK = "Pacejka (2012) §4.3.3 example values"
_TURN_SLIP = "turn slip"
for _sec, _key, _symbol, _text, _default, _dim in (
    ("OPERATING_CONDITIONS", "INFLPRES", "p_i", "Tyre inflation pressure (the default "
     "operating pressure; absent: NOMPRES)", None, PRESSURE),
    ("OPERATING_CONDITIONS", "NOMPRES", "p_i0", "Nominal tyre inflation pressure, dp_i = "
     "(p − p_i0)/p_i0 (4.E2b); absent: INFLPRES", None, PRESSURE),
    ("INFLATION_PRESSURE_RANGE", "PRESMIN", "p_min", "Minimum valid tyre inflation "
     f"pressure; {_RANGE}", None, PRESSURE),
    ("INFLATION_PRESSURE_RANGE", "PRESMAX", "p_max", "Maximum valid tyre inflation "
     f"pressure; {_RANGE}", None, PRESSURE),
    ("LONGITUDINAL_COEFFICIENTS", "PPX1", "p_px1", "Linear influence of inflation pressure "
     "on longitudinal slip stiffness (4.E15)", 0.0, DIMENSIONLESS),
    ("LONGITUDINAL_COEFFICIENTS", "PPX2", "p_px2", "Quadratic influence of inflation "
     "pressure on longitudinal slip stiffness (4.E15)", 0.0, DIMENSIONLESS),
    ("LONGITUDINAL_COEFFICIENTS", "PPX3", "p_px3", "Linear influence of inflation pressure "
     "on peak longitudinal friction (4.E13)", 0.0, DIMENSIONLESS),
    ("LONGITUDINAL_COEFFICIENTS", "PPX4", "p_px4", "Quadratic influence of inflation "
     "pressure on peak longitudinal friction (4.E13)", 0.0, DIMENSIONLESS),
    ("LATERAL_COEFFICIENTS", "PPY1", "p_py1", "Pressure effect on cornering stiffness "
     "magnitude (4.E25)", 0.0, DIMENSIONLESS),
    ("LATERAL_COEFFICIENTS", "PPY2", "p_py2", "Pressure effect on location of cornering "
     "stiffness peak (4.E25)", 0.0, DIMENSIONLESS),
    ("LATERAL_COEFFICIENTS", "PPY3", "p_py3", "Linear pressure effect on lateral friction "
     "(4.E23)", 0.0, DIMENSIONLESS),
    ("LATERAL_COEFFICIENTS", "PPY4", "p_py4", "Quadratic pressure effect on lateral "
     "friction (4.E23)", 0.0, DIMENSIONLESS),
    ("LATERAL_COEFFICIENTS", "PPY5", "p_py5", "Influence of inflation pressure on camber "
     "stiffness (4.E30)", 0.0, DIMENSIONLESS),
    ("ALIGNING_COEFFICIENTS", "PPZ1", "p_pz1", "Effect of inflation pressure on length of "
     "pneumatic trail (A60)", 0.0, DIMENSIONLESS),
    ("ALIGNING_COEFFICIENTS", "PPZ2", "p_pz2", "Influence of inflation pressure on "
     "residual aligning torque (4.E47)", 0.0, DIMENSIONLESS),
    ("OVERTURNING_COEFFICIENTS", "QSX4", "q_sx4", "Mixed load, lateral force and camber on "
     "Mx (4.E69)", 0.0, DIMENSIONLESS),
    ("OVERTURNING_COEFFICIENTS", "QSX5", "q_sx5", "Load effect on Mx with lateral force and "
     "camber (4.E69)", 0.0, DIMENSIONLESS),
    ("OVERTURNING_COEFFICIENTS", "QSX6", "q_sx6", "B-factor of load with Mx (4.E69)", 0.0,
     DIMENSIONLESS),
    ("OVERTURNING_COEFFICIENTS", "QSX7", "q_sx7", "Camber with load on Mx (4.E69)", 0.0,
     DIMENSIONLESS),
    ("OVERTURNING_COEFFICIENTS", "QSX8", "q_sx8", "Lateral force with load on Mx (4.E69)",
     0.0, DIMENSIONLESS),
    ("OVERTURNING_COEFFICIENTS", "QSX9", "q_sx9", "B-factor of lateral force with load on Mx "
     "(4.E69)", 0.0, DIMENSIONLESS),
    ("OVERTURNING_COEFFICIENTS", "QSX10", "q_sx10", "Vertical force with camber on Mx "
     "(4.E69)", 0.0, DIMENSIONLESS),
    ("OVERTURNING_COEFFICIENTS", "QSX11", "q_sx11", "B-factor of vertical force with camber "
     "on Mx (4.E69)", 0.0, DIMENSIONLESS),
    ("OVERTURNING_COEFFICIENTS", "QSX12", "q_sx12", "Camber squared induced overturning "
     "moment (equation manual)", 0.0, DIMENSIONLESS),
    ("OVERTURNING_COEFFICIENTS", "QSX13", "q_sx13", "Lateral force induced overturning "
     "moment (equation manual)", 0.0, DIMENSIONLESS),
    ("OVERTURNING_COEFFICIENTS", "QSX14", "q_sx14", "Lateral force induced overturning "
     "moment with camber (equation manual)", 0.0, DIMENSIONLESS),
    ("OVERTURNING_COEFFICIENTS", "PPMX1", "p_pMx1", "Influence of inflation pressure on "
     "overturning moment (4.E69)", 0.0, DIMENSIONLESS),
    ("ROLLING_COEFFICIENTS", "QSY5", "q_sy5", "Rolling resistance torque depending on camber "
     "squared (A48)", 0.0, DIMENSIONLESS),
    ("ROLLING_COEFFICIENTS", "QSY6", "q_sy6", "Rolling resistance torque depending on load "
     "and camber squared (A48)", 0.0, DIMENSIONLESS),
    ("ROLLING_COEFFICIENTS", "QSY7", "q_sy7", "Rolling resistance torque coefficient load "
     "dependency (A48); 1 makes (A48) proportional to F_z as in 5.2", 0.0, DIMENSIONLESS),
    ("ROLLING_COEFFICIENTS", "QSY8", "q_sy8", "Rolling resistance torque coefficient "
     "pressure dependency (A48)", 0.0, DIMENSIONLESS),
    ("VERTICAL", "PFZ1", "p_Fz1", "Pressure effect on vertical stiffness, C_z = C_z0·(1 + "
     "p_Fz1·dp_i) (paper 5)", 0.0, DIMENSIONLESS),
    ("VERTICAL", "Q_FCY2", "q_Fcy2", "Explicit load dependency for including the lateral "
     "force influence on vertical stiffness (6.2)", 0.0, DIMENSIONLESS),
    ("VERTICAL", "Q_CAM1", "q_cam1", "Linear load dependent camber angle influence on "
     "vertical stiffness (6.2)", 0.0, DIMENSIONLESS),
    ("VERTICAL", "Q_CAM2", "q_cam2", "Quadratic load dependent camber angle influence on "
     "vertical stiffness (6.2)", 0.0, DIMENSIONLESS),
    ("VERTICAL", "Q_CAM3", "q_cam3", "Linear load and camber angle dependent reduction on "
     "vertical stiffness (6.2)", 0.0, DIMENSIONLESS),
    ("VERTICAL", "Q_FYS1", "q_Fys1", "Combined camber angle and side slip angle effect on "
     "vertical stiffness, constant (6.2)", 0.0, DIMENSIONLESS),
    ("VERTICAL", "Q_FYS2", "q_Fys2", "Combined camber angle and side slip angle linear "
     "effect on vertical stiffness (6.2)", 0.0, DIMENSIONLESS),
    ("VERTICAL", "Q_FYS3", "q_Fys3", "Combined camber angle and side slip angle quadratic "
     "effect on vertical stiffness (6.2)", 0.0, DIMENSIONLESS),
    ("STRUCTURAL", "LONGITUDINAL_STIFFNESS", "c_x0", "Tyre overall longitudinal stiffness "
     "(paper 17); 0: no relaxation length", 0.0, STIFFNESS),
    ("STRUCTURAL", "LATERAL_STIFFNESS", "c_y0", "Tyre overall lateral stiffness (paper 18); "
     "0: no relaxation length", 0.0, STIFFNESS),
    ("STRUCTURAL", "PCFX1", "p_cfx1", "Tyre overall longitudinal stiffness vertical "
     "deflection dependency, linear term (paper 17)", 0.0, DIMENSIONLESS),
    ("STRUCTURAL", "PCFX2", "p_cfx2", "Tyre overall longitudinal stiffness vertical "
     "deflection dependency, quadratic term (paper 17)", 0.0, DIMENSIONLESS),
    ("STRUCTURAL", "PCFX3", "p_cfx3", "Tyre overall longitudinal stiffness pressure "
     "dependency (paper 17)", 0.0, DIMENSIONLESS),
    ("STRUCTURAL", "PCFY1", "p_cfy1", "Tyre overall lateral stiffness vertical deflection "
     "dependency, linear term (paper 18)", 0.0, DIMENSIONLESS),
    ("STRUCTURAL", "PCFY2", "p_cfy2", "Tyre overall lateral stiffness vertical deflection "
     "dependency, quadratic term (paper 18)", 0.0, DIMENSIONLESS),
    ("STRUCTURAL", "PCFY3", "p_cfy3", "Tyre overall lateral stiffness pressure dependency "
     "(paper 18)", 0.0, DIMENSIONLESS),
    ("CONTACT_PATCH", "Q_RA1", "q_ra1", "Square root term in contact length equation "
     "(paper 9)", 0.0, DIMENSIONLESS),
    ("CONTACT_PATCH", "Q_RA2", "q_ra2", "Linear term in contact length equation (paper 9)",
     0.0, DIMENSIONLESS),
    ("CONTACT_PATCH", "Q_RB1", "q_rb1", "Root term in contact width equation (paper 10)",
     0.0, DIMENSIONLESS),
    ("CONTACT_PATCH", "Q_RB2", "q_rb2", "Linear term in contact width equation (paper 10)",
     0.0, DIMENSIONLESS),
):
    _add(_sec, _key, _symbol, _text, _default, dim=_dim, models=_MF6_ONLY,
         source=None)
for _key, _symbol, _text, _default in (
    ("PDXP1", "p_Dxφ1", "Peak Fx reduction due to spin parameter (4.106)", 0.4),
    ("PDXP2", "p_Dxφ2", "Peak Fx reduction due to spin with varying load parameter (4.106)",
     0.0),
    ("PDXP3", "p_Dxφ3", "Peak Fx reduction due to spin with kappa parameter (4.106)", 0.0),
    ("PKYP1", "p_Kyφ1", "Cornering stiffness reduction due to spin (4.79)", 1.0),
    ("PDYP1", "p_Dyφ1", "Peak Fy reduction due to spin parameter (4.78)", 0.4),
    ("PDYP2", "p_Dyφ2", "Peak Fy reduction due to spin with varying load parameter (4.78)",
     0.0),
    ("PDYP3", "p_Dyφ3", "Peak Fy reduction due to spin with alpha parameter (4.78)", 0.0),
    ("PDYP4", "p_Dyφ4", "Peak Fy reduction due to square root of spin parameter (4.77)", 0.0),
    ("PHYP1", "p_Hyφ1", "Fy-alpha curve lateral shift limitation (4.85)", 1.0),
    ("PHYP2", "p_Hyφ2", "Fy-alpha curve maximum lateral shift parameter (4.86)", 0.15),
    ("PHYP3", "p_Hyφ3", "Fy-alpha curve maximum lateral shift varying with load (4.86)", 0.0),
    ("PHYP4", "p_Hyφ4", "Fy-alpha curve maximum lateral shift curvature (4.87)", -4.0),
    ("PECP1", "p_εγφ1", "Camber w.r.t. spin reduction factor parameter in camber stiffness "
     "(4.90)", 0.5),
    ("PECP2", "p_εγφ2", "Camber w.r.t. spin reduction factor varying with load (4.90)", 0.0),
    ("QDTP1", "q_Dtφ1", "Pneumatic trail reduction factor due to turn slip (4.91)", 10.0),
    ("QCRP1", "q_Crφ1", "Turning moment at constant turning and zero forward speed (4.95)",
     0.2),
    ("QCRP2", "q_Crφ2", "Turn slip moment (at alpha = 90 deg) parameter for increase with "
     "spin (4.103)", 0.1),
    ("QBRP1", "q_Brφ1", "Residual (spin) torque reduction factor parameter due to side slip "
     "(4.102)", 0.1),
    ("QDRP1", "q_Drφ1", "Turn slip moment peak magnitude parameter (4.96)", 1.0),
):
    _add("TURNSLIP_COEFFICIENTS", _key, _symbol, _text, _default, models=_MF6_ONLY,
         source=_BOOK)
for _key, _symbol, _text, _group, _default in (
    ("LKYC", "λ_Kyγ", "Scale factor of camber force stiffness (4.E28), (4.E30)", _PURE, 1.0),
    ("LKZC", "λ_Kzγ", "Scale factor of camber torque stiffness (4.E47)", _PURE, 1.0),
    ("LMUV", "λ_μV", "Scale factor with slip speed V_s decaying friction (4.E7); 0: none",
     _PURE, 0.0),
    ("LMP", "λ_Mφ", "Scale factor of parking (turn slip) moment (4.95)", _TURN_SLIP, 1.0),
):
    _add("SCALING_COEFFICIENTS", _key, _symbol, _text, _default, models=_MF6_ONLY, group=_group,
         source="λ_μV = 0 is the neutral value (Pacejka 2012 Table 4.4)"
         if _key == "LMUV" else None)

# Keys of the 6.x files that the steady state does not read (dynamics, contact model,
# solver settings): known, so the reader neither warns about them nor loses them.
_DYN = "MF-Tyre/MF-Swift 6.x dynamics or contact model; not read by the steady state"
for _sec, _key, _symbol, _text, _dim in (
    ("MODEL", "USER_SUB_ID", "-", "Solver subroutine id of the simulation package",
     DIMENSIONLESS),
    ("MODEL", "N_TIRE_STATES", "-", "Number of tyre states of the solver", DIMENSIONLESS),
    ("MODEL", "HMAX_LOCAL", "-", "Local integration time step of the solver", TIME),
    ("MODEL", "TIME_SWITCH_INTEG", "-", "Time after which the integration switches on",
     TIME),
    ("INERTIA", "IXX", "I_xx", "Tyre diametral moment of inertia", INERTIA_DIM),
    ("INERTIA", "IYY", "I_yy", "Tyre polar moment of inertia", INERTIA_DIM),
    ("INERTIA", "BELT_MASS", "m_b", "Belt mass (rigid ring)", MASS),
    ("INERTIA", "BELT_IXX", "I_bxx", "Belt diametral moment of inertia", INERTIA_DIM),
    ("INERTIA", "BELT_IYY", "I_byy", "Belt polar moment of inertia", INERTIA_DIM),
    ("INERTIA", "GRAVITY", "g", "Gravity acting on belt in z direction", ACCELERATION),
    ("VERTICAL", "MC_CONTOUR_A", "-", "Motorcycle contour ellipse A", DIMENSIONLESS),
    ("VERTICAL", "MC_CONTOUR_B", "-", "Motorcycle contour ellipse B", DIMENSIONLESS),
    ("VERTICAL", "Q_CAM", "q_cam", "Camber effect on vertical stiffness (6.1, not in the "
     "steady-state equations)", DIMENSIONLESS),
    ("STRUCTURAL", "YAW_STIFFNESS", "c_ψ", "Tyre overall yaw stiffness", DIMENSIONLESS),
    ("STRUCTURAL", "FREQ_LONG", "-", "Undamped frequency fore/aft and vertical mode",
     FREQUENCY),
    ("STRUCTURAL", "FREQ_LAT", "-", "Undamped frequency lateral mode", FREQUENCY),
    ("STRUCTURAL", "FREQ_YAW", "-", "Undamped frequency yaw and camber mode", FREQUENCY),
    ("STRUCTURAL", "FREQ_WINDUP", "-", "Undamped frequency wind-up mode", FREQUENCY),
    ("STRUCTURAL", "DAMP_LONG", "-", "Dimensionless damping fore/aft and vertical mode",
     DIMENSIONLESS),
    ("STRUCTURAL", "DAMP_LAT", "-", "Dimensionless damping lateral mode", DIMENSIONLESS),
    ("STRUCTURAL", "DAMP_YAW", "-", "Dimensionless damping yaw and camber mode",
     DIMENSIONLESS),
    ("STRUCTURAL", "DAMP_WINDUP", "-", "Dimensionless damping wind-up mode", DIMENSIONLESS),
    ("STRUCTURAL", "DAMP_RESIDUAL", "-", "Residual damping (proportional to stiffness)",
     DIMENSIONLESS),
    ("STRUCTURAL", "DAMP_VLOW", "-", "Additional low speed damping (proportional to "
     "stiffness)", DIMENSIONLESS),
    ("STRUCTURAL", "PCMZ1", "p_cmz1", "Tyre overall yaw stiffness pressure dependency",
     DIMENSIONLESS),
    ("CONTACT_PATCH", "ELLIPS_SHIFT", "-", "Scaling of distance between front and rear "
     "ellipsoid", DIMENSIONLESS),
    ("CONTACT_PATCH", "ELLIPS_LENGTH", "-", "Semi major axis of ellipsoid", DIMENSIONLESS),
    ("CONTACT_PATCH", "ELLIPS_HEIGHT", "-", "Semi minor axis of ellipsoid", DIMENSIONLESS),
    ("CONTACT_PATCH", "ELLIPS_ORDER", "-", "Order of ellipsoid", DIMENSIONLESS),
    ("CONTACT_PATCH", "ELLIPS_MAX_STEP", "-", "Maximum height of road step", LENGTH),
    ("CONTACT_PATCH", "ELLIPS_NWIDTH", "-", "Number of parallel ellipsoids", DIMENSIONLESS),
    ("CONTACT_PATCH", "ELLIPS_NLENGTH", "-", "Number of ellipsoids at sides of contact "
     "patch", DIMENSIONLESS),
    ("CONTACT_PATCH", "ENV_C1", "-", "Effective height attenuation coefficient (6.2 "
     "enveloping)", DIMENSIONLESS),
    ("CONTACT_PATCH", "ENV_C2", "-", "Effective length attenuation coefficient (6.2 "
     "enveloping)", DIMENSIONLESS),
):
    if (_sec, _key) not in {(s.section, s.key) for s in _SPECS}:
        _add(_sec, _key, _symbol, f"{_text} ({_DYN})", None, dim=_dim, models=_MF6_ONLY,
             info=True)

# Keys of MF-MCTyre or SWIFT-Tyre that MF-Tyre 6.x reads too: the model is added, and
# where 6.x gives the key its own meaning (PKY4–7, PEY5, QDZ10–11 …) a variant says it.
_MF6_READS = {
    ("LATERAL_COEFFICIENTS", "PKY4"): ("p_Ky4", "Curvature of stiffness Kfy (4.E25); 2 is "
                                       "the 5.2 form sin(2·arctan(·))", 2.0),
    ("LATERAL_COEFFICIENTS", "PKY5"): ("p_Ky5", "Peak stiffness variation with camber "
                                       "squared (4.E25)", 0.0),
    ("LATERAL_COEFFICIENTS", "PKY6"): ("p_Ky6", "Fy camber stiffness factor (4.E30)", 0.0),
    ("LATERAL_COEFFICIENTS", "PKY7"): ("p_Ky7", "Vertical load dependency of camber "
                                       "stiffness (4.E30)", 0.0),
    ("LATERAL_COEFFICIENTS", "PEY5"): ("p_Ey5", "Variation of curvature Efy with camber "
                                       "squared (4.E24)", 0.0),
    ("LATERAL_COEFFICIENTS", "RBY4"): ("r_By4", "Influence of camber on stiffness of Fy "
                                       "combined (4.E62)", 0.0),
    ("LONGITUDINAL_COEFFICIENTS", "RBX3"): ("r_Bx3", "Influence of camber on stiffness for "
                                            "Fx combined (4.E54)", 0.0),
    ("ALIGNING_COEFFICIENTS", "QDZ10"): ("q_Dz10", "Variation of peak factor Dmr with "
                                         "camber squared (4.E47)", 0.0),
    ("ALIGNING_COEFFICIENTS", "QDZ11"): ("q_Dz11", "Variation of Dmr with camber squared "
                                         "and load (4.E47)", 0.0),
    ("VERTICAL", "Q_RE0"): ("q_re0", "Ratio of free tyre radius with nominal tyre radius "
                            "(paper 1)", 1.0),
    ("VERTICAL", "Q_V1"): ("q_V1", "Tyre radius increase with speed (paper 1)", 0.0),
    ("VERTICAL", "Q_V2"): ("q_V2", "Vertical stiffness increase with speed (A3.3)", 0.0),
    ("VERTICAL", "Q_FZ2"): ("q_Fz2", "Quadratic term in load vs. deflection (A3.3)", 0.0),
    ("VERTICAL", "Q_FCX"): ("q_Fcx", "Longitudinal force influence on vertical stiffness "
                            "(A3.3)", 0.0),
    ("VERTICAL", "Q_FCY"): ("q_Fcy", "Lateral force influence on vertical stiffness (A3.3)",
                            0.0),
    ("VERTICAL", "BOTTOM_OFFST"): ("-", "Distance to rim when bottoming starts to occur "
                                   "(limits the load of the contact patch)", 0.01),
}
for _index, _spec in enumerate(_SPECS):
    _reading = _MF6_READS.get((_spec.section, _spec.key))
    if _reading is not None:
        _symbol, _text, _default = _reading
        _variant = Variant(symbol=_symbol, explanation=_text, default=_default,
                           has_default=True)
        _SPECS[_index] = _spec.model_copy(update={
            "models": _spec.models | {MF6},
            "variants": (*_spec.variants, (MF6, _variant)),
        })

# 5.2 keys the 6.x equations do not have (camber scalings λγ, the 5.2 relaxation lengths
# PTX/PTY — 6.x takes them from the structural stiffnesses —, PHY3, the gyroscopic torque):
# not MF-Tyre 6.x parameters, so its tables and Scaling λ panel do not offer them.
_NOT_IN_6X = {"LGAX", "LGAY", "LGAZ", "LSGKP", "LSGAL", "LGYR", "PTX1", "PTX2", "PTX3",
              "PHY3", "PTY1", "PTY2", "QTZ1", "MBELT"}
for _index, _spec in enumerate(_SPECS):
    if _spec.key in _NOT_IN_6X and MF6 in _spec.models:
        _SPECS[_index] = _spec.model_copy(update={"models": _spec.models - {MF6}})


# --- the registry ----------------------------------------------------------------
def _normalise_section(section: str) -> str:
    """``"[ inertia ]"`` → ``"INERTIA"`` (the file's spelling varies)."""
    return section.strip().strip("[]").strip().upper()


PARAMETERS: dict[tuple[str, str], ParamSpec] = {}
for _spec in _SPECS:
    _id = (_spec.section, _spec.key)
    if _id in PARAMETERS:  # a table typo repeated here would silently drop a key
        raise RuntimeError(f"duplicate schema entry {_spec.name}")
    PARAMETERS[_id] = _spec

_BY_KEY: dict[str, list[ParamSpec]] = {}
for _spec in _SPECS:
    _BY_KEY.setdefault(_spec.key, []).append(_spec)

# Misspellings seen in real files, mapped to the key they stand for. The reader accepts
# them with a warning; find() does not resolve them, so a caller always knows.
ALIASES: dict[str, str] = {
    "FITITYP": "FITTYP",  # the manual's own example (Tire Property File Example)
}


def find(key: str, section: str | None = None) -> ParamSpec | None:
    """The spec of ``key`` (case-insensitive), in ``section`` if given.

    Without a section a key that exists in two sections (MASS: a unit in [UNITS], the tyre
    mass in [INERTIA]) resolves to the parameter, not to the [UNITS] entry: a bare
    ``MASS=…`` on the command line means the mass.
    """
    key = key.strip().upper()
    if section is not None:
        return PARAMETERS.get((_normalise_section(section), key))
    candidates = _BY_KEY.get(key, [])
    for spec in candidates:
        if spec.section != "UNITS":
            return spec
    return candidates[0] if candidates else None


def lookup(key: str) -> list[ParamSpec]:
    """Every spec with this key, in any section (case-insensitive)."""
    return list(_BY_KEY.get(key.strip().upper(), []))


def parameters_for(model: ModelKind) -> dict[tuple[str, str], ParamSpec]:
    """The specs ``model`` uses, as that model reads them (see :meth:`ParamSpec.for_model`)."""
    return {
        ident: spec.for_model(model)
        for ident, spec in PARAMETERS.items()
        if model in spec.models
    }


def needed(model: ModelKind) -> list[ParamSpec]:
    """The keys the equations of ``model`` read, with their defaults for ``model``.

    A file missing one of these loads with the default and a warning. Informational keys
    ([MDI_HEADER], [UNITS], FITTYP, …) and keys without a default (FZMAX) are left out.
    """
    return [
        spec
        for spec in parameters_for(model).values()
        if not spec.informational and spec.default is not None
    ]


def defaults(model: ModelKind) -> dict[str, float | str]:
    """Flat ``KEY -> default`` (SI) of :func:`needed`; keys are unique within a model."""
    return {spec.key: spec.default for spec in needed(model) if spec.default is not None}


def scaling_factors(model: ModelKind) -> list[ParamSpec]:
    """The λ of Tables 6–8 (MF-Tyre 5.2, SWIFT, MF 6.x) or 28–30 (MF-MCTyre 1.1)."""
    return [
        spec.for_model(model)
        for spec in PARAMETERS.values()
        if spec.group is not None and model in spec.models
    ]


__all__ = [
    "ALIASES",
    "PARAMETERS",
    "ModelKind",
    "ParamSpec",
    "Variant",
    "defaults",
    "find",
    "lookup",
    "needed",
    "parameters_for",
    "scaling_factors",
]
