"""SWIFT-Tyre 1.0 parameters in SI: reference quantities (200)–(206), masses, stiffnesses,
dampings and the derived vertical coefficient Q_FZ1 (221).

The file's [INERTIA] and [STRUCTURAL] values are normalised; this module turns them into
physical ones once per parameter set, following docs/readings.md:
- masses and inertias are fractions of m0 and I0 ("Masses and inertias");
- every damping is k = 2·κ·√(m·c) with the mass (inertia) and stiffness of its own mode
  ("Damping"), see :func:`mode_damping`;
- the speed term of (220) for a SWIFT-Tyre 1.0 file is (Q_V2/Ω0)·|Ω̄| ("Vertical force",
  ruling on the speed term), see :data:`SPEED_TERM_READING` and :func:`effective_q_v2`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, fields, replace
from typing import Any

from models.errors import TyreFileError
from models.schema import ModelKind

# Keys with a neutral value when a file leaves them out (the manual's example has them all).
OPTIONAL_DEFAULTS = {
    "C_GRV": -9.81, "ROAD_INCREMENT": 0.1, "ROAD_DIRECTION": 1.0,
    "Q_LBF": 1.0, "Q_LOS1": 0.0, "Q_LOS2": 0.0, "Q_LIMP1": 1.0, "Q_LIMP2": 0.0,
    "Q_KC1": 0.0, "Q_KC2": 0.0, "Q_AMIN": 0.0, "FLT_A": 0.0,
    "VERTICAL_DAMPING": 0.0, "BREFF": 0.0, "DREFF": 0.0, "FREFF": 0.0,
    "Q_RE0": 1.0, "Q_V1": 0.0, "Q_V2": 0.0, "Q_FCX": 0.0, "Q_FCY": 0.0,
    "BOTTOM_OFFST": 0.0, "BOTTOM_TRNSF": 0.0, "BOTTOM_STIFF": 0.0, "RIM_RADIUS": 0.0,
    "Q_BVX": 0.0, "Q_BVT": 0.0, "LSGKP": 1.0, "LSGAL": 1.0,
}  # fmt: skip


def require(params: Mapping[str, float], key: str, source: str | None = None) -> float:
    """``params[key]`` as a float, or a :class:`TyreFileError` naming the file and key."""
    value = params.get(key)
    if value is None:
        if key in OPTIONAL_DEFAULTS:
            return OPTIONAL_DEFAULTS[key]
        raise TyreFileError(
            "SWIFT-Tyre parameter missing (this file has no rigid-ring data)",
            file=source, key=key,
        )
    try:
        return float(value)
    except (TypeError, ValueError):
        raise TyreFileError(f"not a number: {value!r}", file=source, key=key) from None


def as_params(tyre_or_params) -> tuple[Mapping[str, float], str | None]:
    """Accept a :class:`models.Tyre` or a flat SI mapping; return (mapping, source name)."""
    params = getattr(tyre_or_params, "params", None)
    if params is not None:
        document = getattr(tyre_or_params, "document", None)
        return params, getattr(document, "name", None)
    return tyre_or_params, None


# Ruling (docs/readings.md, "Vertical force"): (200) defines Ω̄ = Ω/Ω0, but a
# SWIFT-Tyre 1.0 (2002) file's Q_V2 already carries the factor Ω0 — the example's 2.4892 is
# Ω0·0.0468 (Ω0 = V0/R0 = 53.2 rad/s) and TNO's later data for the same tyre has 0.04667.
# So for a file *detected* as SWIFT-Tyre 1.0 the speed term of (220) is (Q_V2/Ω0)·|Ω̄|;
# an MF-Tyre 6.x file's Q_V2 is already normalised (e.g. 0.034) and is used as written,
# whatever model it is run as. The file's value is never edited: SwiftParameters keeps it
# as ``q_v2_file`` and uses ``q_v2`` = the coefficient of |Ω̄| below.
SPEED_TERM_READING = (
    "(220)'s speed term for a file detected as SWIFT-Tyre 1.0: (Q_V2/Ω0)·|Ω̄|, Ω0 = V0/R0 "
    "(the 2002 files' Q_V2 carries Ω0: 2.4892 = 53.3 × 0.04667 of TNO's later data); "
    "MF-Tyre 6.x files: Q_V2·|Ω̄| as written (parameters.effective_q_v2)")


def q_v2_carries_omega0(tyre_or_document) -> bool:
    """True when the speed term of (220) reads (Q_V2/Ω0)·|Ω̄|: the file (of a
    :class:`models.Tyre` or a :class:`models.tir.TirDocument`) is detected as SWIFT-Tyre
    1.0, whatever model it is run as. A plain parameter mapping (no file to detect) is
    taken as SWIFT-Tyre 1.0 data, the only format these parameters come from."""
    document = getattr(tyre_or_document, "document", tyre_or_document)
    if not hasattr(document, "numeric_params"):
        return True
    from models.tir import detect_model

    return detect_model(document)[0] is ModelKind.SWIFT10


def speed_coefficient(q_v2: float, Omega0: float, carries_omega0: bool) -> float:
    """The coefficient of |Ω̄| in (220): Q_V2/Ω0 under the ruling, else Q_V2 (see above)."""
    return q_v2 / Omega0 if carries_omega0 else q_v2


def effective_q_v2(tyre_or_document) -> float:
    """The coefficient of |Ω̄| = |Ω|/Ω0 in (220) that the SWIFT model uses for this file.

    ``tyre_or_document``: a :class:`models.Tyre` or a :class:`models.tir.TirDocument`
    (SI values). Needs only Q_V2, LONGVL and UNLOADED_RADIUS, so any file can be asked
    (Q_V2 absent: 0). The file's own Q_V2 is unchanged; this is what to show beside it.
    """
    if hasattr(tyre_or_document, "params"):
        params, source = as_params(tyre_or_document)
    else:
        params = tyre_or_document.numeric_params()
        source = getattr(tyre_or_document, "name", None)
    q_v2 = require(params, "Q_V2", source)
    R0, V0 = require(params, "UNLOADED_RADIUS", source), require(params, "LONGVL", source)
    if not (R0 > 0.0 and V0 > 0.0):
        return q_v2
    return speed_coefficient(q_v2, V0 / R0, q_v2_carries_omega0(tyre_or_document))


def mode_damping(ratio: float, inertia: float, stiffness: float) -> float:
    """k = 2·κ·√(m·c): (203) solved for k, with the mode's own m and c (note, "Damping")."""
    return 2.0 * ratio * math.sqrt(max(inertia * stiffness, 0.0))


def vertical_q_fz1(Cz: float, R0: float, Fz0: float, q_fz2: float) -> float:
    """Q_FZ1 from (221): Cz = (Fz0/R0)·√(q_Fz1² + 4·q_Fz2)  ⇒  q_Fz1 = √((Cz·R0/Fz0)² − 4·q_Fz2)."""
    radicand = (Cz * R0 / Fz0) ** 2 - 4.0 * q_fz2
    if radicand <= 0.0:
        raise ValueError(
            "VERTICAL_STIFFNESS too low for Q_FZ2: (Cz·R0/Fz0)² − 4·Q_FZ2 must be positive (221)"
        )
    return math.sqrt(radicand)


@dataclass(frozen=True)
class SwiftParameters:
    """Every SWIFT quantity in SI and physical (not normalised) units; see :meth:`from_params`."""

    source: str | None
    # reference quantities (200)–(206)
    R0: float  # UNLOADED_RADIUS [m]
    Fz0: float  # FNOMIN [N]
    V0: float  # LONGVL [m/s]
    Omega0: float  # (200) V0/R0 [rad/s]
    Ct0: float  # (201) Fz0/R0 [N/m]
    Cr0: float  # (202) Fz0·R0 [N·m/rad]
    m0: float  # [INERTIA] MASS [kg]
    I0: float  # (206) m0·R0² [kg·m²]
    kt0: float  # (204) √(m0·Fz0/R0) [N·s/m]
    kr0: float  # (205) √(m0·Fz0·R0³) [N·m·s]
    # masses and inertias (note, "Masses and inertias")
    m_b: float  # belt mass M_B·m0
    I_by: float  # belt spin inertia I_BY·I0
    I_bx: float  # belt camber/yaw inertia I_BXZ·I0 (I_bz = I_bx)
    m_a: float  # added to the rim M_A·m0
    I_ay: float  # added to the rim spin inertia I_AY·I0
    I_axz: float  # added to the rim camber/yaw inertia I_AXZ·I0
    m_r: float  # contact patch mass M_R·m0
    I_r: float  # contact patch yaw inertia I_R·I0
    c_grv: float  # C_GRV [m/s²], along global Z
    F_grv: float  # (207) c_grv·m_b [N]
    # belt and residual stiffnesses (note, "Reference quantities")
    c_bx0: float  # C_BX0·Ct0, in-plane translation (x and z) [N/m]
    c_bt0: float  # C_BT0·Cr0, wind-up [N·m/rad]
    c_by: float  # C_BY·Ct0, lateral [N/m]
    c_bg: float  # C_BGAM·Cr0, camber and yaw [N·m/rad]
    c_rx: float  # C_RX·Ct0, residual longitudinal [N/m]
    c_ry: float  # C_RY·Ct0, residual lateral [N/m]
    c_rp: float  # C_RP·Cr0, residual yaw [N·m/rad]
    q_bvx: float  # Q_BVX (209)
    q_bvt: float  # Q_BVT (210)
    # dampings k = 2κ√(mc)
    k_bx: float
    k_bt: float
    k_by: float
    k_bg: float
    k_rx: float
    k_ry: float
    k_rp: float
    # vertical (217)–(224) and bottoming
    Cz: float  # VERTICAL_STIFFNESS [N/m]
    Kz: float  # VERTICAL_DAMPING [N·s/m], on the residual vertical spring
    q_fz1: float  # from (221)
    q_fz2: float
    q_re0: float
    q_v1: float
    q_v2: float  # coefficient of |Ω̄| in (220): Q_V2/Ω0 for a SWIFT-Tyre 1.0 file (ruling)
    q_fcx: float
    q_fcy: float
    breff: float
    dreff: float
    freff: float
    rim_radius: float
    bottom_offst: float
    bottom_trnsf: float
    bottom_stiff: float
    # contact patch and enveloping
    q_a1: float
    q_a2: float
    q_lbf: float
    q_los1: float
    q_los2: float
    q_limp1: float
    q_limp2: float
    q_kc1: float
    q_kc2: float
    q_amin: float
    flt_a: float
    road_increment: float
    road_direction: float
    lsgkp: float  # λσκ (236)
    lsgal: float  # λσα (237)
    q_v2_file: float = math.nan  # Q_V2 as written in the file

    @classmethod
    def from_params(cls, tyre_or_params) -> SwiftParameters:
        """From a :class:`models.Tyre` or a flat SI mapping of `.tir` keys."""
        params, source = as_params(tyre_or_params)

        def g(key: str) -> float:
            return require(params, key, source)

        R0, Fz0, V0, m0 = g("UNLOADED_RADIUS"), g("FNOMIN"), g("LONGVL"), g("MASS")
        for key, value in (("UNLOADED_RADIUS", R0), ("FNOMIN", Fz0), ("MASS", m0)):
            if value <= 0.0:
                raise TyreFileError("must be positive", file=source, key=key)
        if V0 <= 0.0:
            raise TyreFileError("must be positive (reference speed V0 of (200))",
                                file=source, key="LONGVL")
        Ct0, Cr0, I0 = Fz0 / R0, Fz0 * R0, m0 * R0 * R0  # (201), (202), (206)
        m_b, I_by, I_bx = g("M_B") * m0, g("I_BY") * I0, g("I_BXZ") * I0
        m_r, I_r = g("M_R") * m0, g("I_R") * I0
        for key, value in (("M_B", m_b), ("I_BY", I_by), ("I_BXZ", I_bx), ("M_R", m_r),
                           ("I_R", I_r)):
            if value <= 0.0:
                raise TyreFileError("must be positive", file=source, key=key)
        c_bx0, c_bt0 = g("C_BX0") * Ct0, g("C_BT0") * Cr0
        c_by, c_bg = g("C_BY") * Ct0, g("C_BGAM") * Cr0
        c_rx, c_ry, c_rp = g("C_RX") * Ct0, g("C_RY") * Ct0, g("C_RP") * Cr0
        for key, value in (("C_BX0", c_bx0), ("C_BT0", c_bt0), ("C_BY", c_by),
                           ("C_BGAM", c_bg), ("C_RX", c_rx), ("C_RY", c_ry), ("C_RP", c_rp)):
            if value <= 0.0:
                raise TyreFileError("must be positive", file=source, key=key)
        Cz, q_fz2 = g("VERTICAL_STIFFNESS"), g("Q_FZ2")
        if Cz <= 0.0:
            raise TyreFileError("must be positive", file=source, key="VERTICAL_STIFFNESS")
        try:
            q_fz1 = vertical_q_fz1(Cz, R0, Fz0, q_fz2)
        except ValueError as err:
            raise TyreFileError(str(err), file=source, key="Q_FZ2") from None
        c_grv = g("C_GRV")
        q_v2_file = g("Q_V2")
        q_v2 = speed_coefficient(q_v2_file, V0 / R0, q_v2_carries_omega0(tyre_or_params))
        return cls(
            source=source,
            R0=R0, Fz0=Fz0, V0=V0, Omega0=V0 / R0, Ct0=Ct0, Cr0=Cr0, m0=m0, I0=I0,
            kt0=math.sqrt(m0 * Fz0 / R0), kr0=math.sqrt(m0 * Fz0 * R0**3),
            m_b=m_b, I_by=I_by, I_bx=I_bx,
            m_a=g("M_A") * m0, I_ay=g("I_AY") * I0, I_axz=g("I_AXZ") * I0,
            m_r=m_r, I_r=I_r, c_grv=c_grv, F_grv=c_grv * m_b,  # (207)
            c_bx0=c_bx0, c_bt0=c_bt0, c_by=c_by, c_bg=c_bg, c_rx=c_rx, c_ry=c_ry, c_rp=c_rp,
            q_bvx=g("Q_BVX"), q_bvt=g("Q_BVT"),
            k_bx=mode_damping(g("K_BX"), m_b, c_bx0),
            k_bt=mode_damping(g("K_BT"), I_by, c_bt0),
            k_by=mode_damping(g("K_BY"), m_b, c_by),
            k_bg=mode_damping(g("K_BGAM"), I_bx, c_bg),
            k_rx=mode_damping(g("K_RX"), m_r, c_rx),
            k_ry=mode_damping(g("K_RY"), m_r, c_ry),
            k_rp=mode_damping(g("K_RP"), I_r, c_rp),
            Cz=Cz, Kz=g("VERTICAL_DAMPING"), q_fz1=q_fz1, q_fz2=q_fz2,
            q_re0=g("Q_RE0"), q_v1=g("Q_V1"), q_v2=q_v2,
            q_fcx=g("Q_FCX"), q_fcy=g("Q_FCY"),
            breff=g("BREFF"), dreff=g("DREFF"), freff=g("FREFF"),
            rim_radius=g("RIM_RADIUS"), bottom_offst=g("BOTTOM_OFFST"),
            bottom_trnsf=g("BOTTOM_TRNSF"), bottom_stiff=g("BOTTOM_STIFF"),
            q_a1=g("Q_A1"), q_a2=g("Q_A2"), q_lbf=g("Q_LBF"),
            q_los1=g("Q_LOS1"), q_los2=g("Q_LOS2"),
            q_limp1=g("Q_LIMP1"), q_limp2=g("Q_LIMP2"),
            q_kc1=g("Q_KC1"), q_kc2=g("Q_KC2"), q_amin=g("Q_AMIN"), flt_a=g("FLT_A"),
            road_increment=g("ROAD_INCREMENT"), road_direction=g("ROAD_DIRECTION"),
            lsgkp=g("LSGKP"), lsgal=g("LSGAL"), q_v2_file=q_v2_file,
        )  # fmt: skip

    def undamped(self) -> SwiftParameters:
        """The same tyre with every belt, residual and vertical damping set to zero."""
        zero = {f.name: 0.0 for f in fields(self) if f.name.startswith("k_")}
        changes: dict[str, Any] = {"Kz": 0.0, **zero}
        return replace(self, **changes)

    # natural frequencies implied by the file, rim held fixed (note, "Checks")
    def belt_frequencies(self) -> dict[str, float]:
        """Uncoupled belt-on-rim frequencies [Hz]: √(c/m)/2π of each rigid-ring mode."""
        two_pi = 2.0 * math.pi
        return {
            "in-plane translation": math.sqrt(self.c_bx0 / self.m_b) / two_pi,
            "wind-up": math.sqrt(self.c_bt0 / self.I_by) / two_pi,
            "lateral": math.sqrt(self.c_by / self.m_b) / two_pi,
            "camber/yaw": math.sqrt(self.c_bg / self.I_bx) / two_pi,
        }
