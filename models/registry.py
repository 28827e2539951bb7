"""The model registry: one :class:`ModelSpec` per tyre model, and nothing model-specific
anywhere else.

A spec says everything the rest of the code needs to know about a model:

- ``kind``: its name (``Tyre.model``, ``check``'s model column, the notes);
- ``label`` and ``cli_names``: how the GUI's model dropdown and ``--model`` call it;
- ``detect``: the indications a `.tir` file gives of being this model
  (:func:`models.tir.detect.detect_model` weighs every spec's);
- ``backend``: the module implementing the :class:`ModelBackend` protocol (imported on
  first use, so ``--help`` and the reader stay light);
- ``tables``: the schema's parameter tables it reads (``models.schema``: parameters,
  defaults, scaling factors and their GUI groups);
- ``inputs``: the inputs beyond (F_z, κ, α, γ, V_x) it takes: inflation pressure,
  turn slip;
- ``evaluated_as``: the other models a file of it may be evaluated as (the dropdown);
- ``check_parameters``: the conditions the model states on its data, a function of the one
  checker (:mod:`models.param_checks`);
- ``relaxation_lengths``: a per-model callable.

:func:`register` adds a model (a test registers a toy one and sees it in ``check``,
``eval --model``, the session's model list and the dropdown); :func:`get` finds one by
kind, label or CLI name.
"""

from __future__ import annotations

import importlib
import math
import re
from collections.abc import Callable, Collection, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import TYPE_CHECKING, Any, Protocol, cast

from models import param_checks
from models.errors import TyreFileError
from models.schema import ModelKind, ParamSpec, defaults, scaling_factors
from models.use_mode import parse_use_mode

if TYPE_CHECKING:
    from models.result import MFResult
    from models.tir.document import TirDocument

# The extra inputs a model may take (the names Tyre.evaluate and the eval CLI use).
PRESSURE = "pressure"  # inflation pressure p (Pa): Tyre.evaluate(p=...), eval column `p`
TURN_SLIP = "turn_slip"  # path curvature φ_t (1/m) and the turn-slip switch: phit=, turn_slip=
EXTRA_INPUTS = (PRESSURE, TURN_SLIP)


class ModelBackend(Protocol):
    """What a model package provides (see models/mf52/__init__.py)."""

    def prepare(self, params: Mapping[str, float], *, source: str = ...) -> Any:
        """The fast parameter set of ``evaluate``, built once from flat SI parameters;
        raises TyreFileError naming the key of a bad value."""

    def prepare_edit(self, prepared: Any, changed: Mapping[str, float]) -> Any | None:
        """``prepared`` with the values ``changed`` (SI), or None: build it anew."""

    def evaluate(self, prepared: Any, Fz: Any, kappa: Any, alpha: Any, gamma: Any,
                 Vx: Any = None, *, use_mode: int = 4, limits: bool = True,
                 outputs: Collection[str] | None = None, **inputs: Any) -> MFResult:
        """Steady state at the (broadcast) inputs; ``inputs`` only those of
        :attr:`ModelSpec.inputs` (p=, phit=, turn_slip=).

        ``outputs`` (None: all six and the intermediates; ``Tyre.evaluate`` passes it
        only when given, checked by ``models.result.asked_outputs``): compute only what
        the named outputs need (a pure-Fy fit: no Mz, no Mx/My, no radii) and return
        an ``MFResult(..., asked=outputs)`` holding just them, each equal bit for bit
        to its value in the full evaluation."""


@dataclass(frozen=True, slots=True)
class Indication:
    """One thing a file says about its model; ``rank`` orders them (strongest first)."""

    rank: int
    reason: str  # "FITTYP = 61", shown in the notes when indications disagree


# Ranks of the indications, strongest first (models.tir.detect describes them).
FORMAT, FITTYP, TYPE, STRUCTURE, VERSION, KEYS, WEAK_KEYS = range(1, 8)


def _result_relaxation_lengths(tyre: Any, result: MFResult) -> tuple[Any, Any, list[str]]:
    """σ_κ, σ_α as the steady-state evaluation reports them (no notes)."""
    return result["sigma_kappa"], result["sigma_alpha"], []


def _table18_use_mode(value: float) -> int:
    """The steady-state part of a Table 18 USE_MODE (24 → 4, −12 → −2); ValueError else."""
    return parse_use_mode(value).value


@dataclass(frozen=True, eq=False)  # one object per model: compared and hashed by identity
class ModelSpec:
    """Everything the explorer knows about one model (module docstring)."""

    kind: str  # Tyre.model: "MF-Tyre 5.2" (the ModelKind value for the schema's models)
    label: str  # the GUI's model dropdown
    cli_names: tuple[str, ...]  # --model short names, the first the one shown in --help
    backend_module: str  # "models.mf52": the ModelBackend
    tables: ModelKind  # the schema's tables this model reads (parameters, λ, defaults)
    detect: Callable[[TirDocument], list[Indication]] | None = None
    evaluated_as: tuple[str, ...] = ()  # kinds a file of this model may also be evaluated as
    yields_to: tuple[str, ...] = ()  # kinds whose indications take precedence over this one's
    inputs: frozenset[str] = frozenset()  # of EXTRA_INPUTS
    evaluated_note: str | None = None  # said about every tyre evaluated as this model
    # (prepared, *, source=) -> warnings: a models.param_checks function (Conditions)
    check_parameters: Callable[..., list[str]] = param_checks.no_conditions
    relaxation_lengths: Callable[[Any, MFResult], tuple[Any, Any, list[str]]] = (
        _result_relaxation_lengths)
    steady_use_mode: Callable[[float], int] = _table18_use_mode
    gyroscopic_cosine_always: bool = False  # (196): the cos factor of (95) in every mode
    scaling_tables: str = ""  # where the λ are listed ("manual Tables 6–8")
    pressure_keys: tuple[str, str, str, str] = ("PRESMIN", "PRESMAX", "INFLPRES", "NOMPRES")
    fixed: Mapping[str, float] = field(default_factory=dict)  # values the backend is
    # prepared with whatever the file says (FITTYP 62: MF-Tyre 6.2's loaded radius)

    # -- the backend ----------------------------------------------------------------
    def backend(self) -> ModelBackend:
        """The model's module (imported on first use; then a sys.modules look-up)."""
        try:
            module: Any = importlib.import_module(self.backend_module)
            return cast(ModelBackend, module)
        except ImportError as err:
            raise TyreFileError(f"the {self.kind} model is not available: {err}") from None

    def checks(self) -> Callable[..., list[str]]:
        """``check(prepared, source=) -> warnings``: the conditions the model states on
        its data: :attr:`check_parameters`, one of the checker's functions."""
        return self.check_parameters

    # -- its tables ------------------------------------------------------------------
    def defaults(self) -> dict[str, float | str]:
        """``KEY -> default`` (SI) of the keys its equations read."""
        return defaults(self.tables)

    def scaling_factors(self) -> list[ParamSpec]:
        """Its λ, each with the GUI group (``spec.group``) it is shown in."""
        return scaling_factors(self.tables)

    # -- its inputs ------------------------------------------------------------------
    @property
    def takes_pressure(self) -> bool:
        return PRESSURE in self.inputs

    @property
    def takes_turn_slip(self) -> bool:
        return TURN_SLIP in self.inputs

    def pressure_range(self, params: Mapping[str, float]) -> tuple[float, float, float]:
        """(lo, hi, default) inflation pressure in Pa: [PRESMIN, PRESMAX] and INFLPRES
        (NOMPRES where INFLPRES is missing); where the file gives no valid range, the span
        the GUI offers is ±PRESSURE_SPAN of the default (:meth:`pressure_range_note` says
        so). Raises ValueError for a model without pressure."""
        if not self.takes_pressure:
            raise ValueError(f"{self.kind} takes no inflation pressure")
        lo_key, hi_key, inflation_key, nominal_key = self.pressure_keys
        nominal = _positive(params, nominal_key) or FALLBACK_PRESSURE
        default = _positive(params, inflation_key) or nominal
        lo, hi = _positive(params, lo_key), _positive(params, hi_key)
        if lo is None or hi is None or not lo < hi:
            lo, hi = (1.0 - PRESSURE_SPAN) * default, (1.0 + PRESSURE_SPAN) * default
        return lo, hi, default

    def pressure_range_note(self, params: Mapping[str, float]) -> str | None:
        """What :meth:`pressure_range` made up, in words (None: all from the file)."""
        lo_key, hi_key, inflation_key, nominal_key = self.pressure_keys
        lo, hi = _positive(params, lo_key), _positive(params, hi_key)
        notes = []
        if lo is None or hi is None or not lo < hi:
            notes.append(f"no valid {lo_key}/{hi_key} in the file (the model sets no "
                         f"pressure limit): ±{PRESSURE_SPAN:.0%} of {inflation_key} offered")
        if _positive(params, inflation_key) is None and _positive(params, nominal_key) is None:
            notes.append(f"no {inflation_key} or {nominal_key}: "
                         f"{FALLBACK_PRESSURE / 1e3:g} kPa offered")
        return "; ".join(notes) or None

    def __str__(self) -> str:
        return self.kind


PRESSURE_SPAN = 0.5  # ± of the default pressure offered where a file has no PRESMIN/PRESMAX
FALLBACK_PRESSURE = 2.0e5  # Pa, offered only where a file has neither INFLPRES nor NOMPRES


def _positive(params: Mapping[str, float], key: str) -> float | None:
    value = params.get(key)
    if isinstance(value, int | float) and math.isfinite(value) and value > 0:
        return float(value)
    return None


# --- the registry ------------------------------------------------------------------
_SPECS: dict[str, ModelSpec] = {}


def register(spec: ModelSpec) -> ModelSpec:
    """Add ``spec`` (a kind or CLI name already taken is a ValueError)."""
    taken = {name for s in _SPECS.values() for name in _names(s)}
    clash = [name for name in _names(spec) if name in taken]
    if clash:
        raise ValueError(f"model {spec.kind!r}: name(s) already registered: {clash}")
    unknown = [i for i in spec.inputs if i not in EXTRA_INPUTS]
    if unknown:
        raise ValueError(f"model {spec.kind!r}: unknown inputs {unknown}")
    _SPECS[spec.kind] = spec
    return spec


def unregister(kind: str) -> None:
    _SPECS.pop(str(kind), None)


@contextmanager
def registered(spec: ModelSpec) -> Iterator[ModelSpec]:
    """``spec`` registered for the duration of the block (tests)."""
    register(spec)
    try:
        yield spec
    finally:
        unregister(spec.kind)


def _names(spec: ModelSpec) -> list[str]:
    return [n.lower() for n in (spec.kind, spec.label, *spec.cli_names)]


def specs() -> tuple[ModelSpec, ...]:
    """Every registered model, in registration order."""
    return tuple(_SPECS.values())


def get(model: str | ModelSpec) -> ModelSpec:
    """The spec of ``model``: its kind, GUI label or a CLI name (any case)."""
    if isinstance(model, ModelSpec):
        return model
    text = str(model).strip()
    spec = _SPECS.get(text)
    if spec is not None:
        return spec
    lower = text.lower()
    for spec in _SPECS.values():
        if lower in _names(spec):
            return spec
    raise TyreFileError(f"unknown model {text!r}; one of {', '.join(cli_choices())}")


def cli_choices() -> list[str]:
    """The main CLI name of every model, for --help and messages."""
    return [s.cli_names[0] for s in _SPECS.values() if s.cli_names]


def choices(detected: str) -> tuple[ModelSpec, ...]:
    """The models a file detected as ``detected`` may be evaluated as (itself first)."""
    spec = get(detected)
    others = tuple(_SPECS[k] for k in map(str, spec.evaluated_as) if k in _SPECS)
    return (spec, *others)


DEFAULT_KIND = ModelKind.MF52  # a file that names no model


# --- detection helpers (what a file says; models.tir.detect weighs them) ------------
def _format_text(doc: TirDocument) -> str:
    value = doc.value("PROPERTY_FILE_FORMAT")
    return value.upper().replace(" ", "") if isinstance(value, str) else ""


def _fittyp(doc: TirDocument) -> tuple[str, float] | None:
    entry = doc.entry("FITTYP")  # falls back to the manual's misspelt FITITYP
    if entry is None or not isinstance(entry.value, float) or not math.isfinite(entry.value):
        return None
    return entry.key, entry.value


def _version_text(doc: TirDocument) -> str:
    from models.tir.detect import tire_version

    version = tire_version(doc)
    return version.upper().replace(" ", "") if version else ""


def _numeric_keys(doc: TirDocument, keys: tuple[str, ...], section: str | None = None
                  ) -> list[str]:
    return [k for k in keys if isinstance(doc.value(k, section), float)]


def _by_text(doc: TirDocument, matches: Callable[[str], bool]) -> list[Indication]:
    """FORMAT and VERSION indications of PROPERTY_FILE_FORMAT and TIRE_VERSION texts."""
    out = []
    fmt = _format_text(doc)
    if fmt and matches(fmt):
        written = doc.value("PROPERTY_FILE_FORMAT")
        out.append(Indication(FORMAT, f"PROPERTY_FILE_FORMAT {written!r}"))
    version = _version_text(doc)
    if version and matches(version):
        from models.tir.detect import tire_version

        out.append(Indication(VERSION, f"version {tire_version(doc)!r}"))
    return out


def _by_fittyp(doc: TirDocument, values: tuple[int, ...]) -> list[Indication]:
    fit = _fittyp(doc)
    if fit is None or fit[1] != int(fit[1]) or int(fit[1]) not in values:
        return []
    return [Indication(FITTYP, f"{fit[0]} = {fit[1]:g}")]


def _is_swift_text(t: str) -> bool:
    return "SWIFT" in t


def _is_mc_text(t: str) -> bool:
    return not _is_swift_text(t) and ("MC" in t or "MOTORCYCLE" in t)


def _is_mf6_text(t: str) -> bool:
    return (not _is_swift_text(t) and not _is_mc_text(t)
            and re.search(r"MF_?6|MF-?TYRE6|PAC_?MF6|MF6[12]", t) is not None)


def _is_mf5_text(t: str) -> bool:
    return (not (_is_swift_text(t) or _is_mc_text(t) or _is_mf6_text(t))
            and ("PAC2002" in t or re.search(r"MF_?0?5|MF-?TYRE5|MF5", t) is not None))


def _detect_mf52(doc: TirDocument) -> list[Indication]:
    return _by_text(doc, _is_mf5_text) + _by_fittyp(doc, (5, 6, 21))


MC_ONLY_KEYS = ("PCY2", "LCC", "LKC", "LEC", "LKYKA")
MC_SHARED_KEYS = ("PKY4", "PKY5", "PKY6", "PKY7", "PEY5", "QDZ10", "QDZ11", "RBX3", "RBY4",
                  "PTY3")


def _detect_mc11(doc: TirDocument) -> list[Indication]:
    out = _by_text(doc, _is_mc_text)
    tyre_type = doc.value("TYPE")
    if isinstance(tyre_type, str) and "MOTORCYCLE" in tyre_type.upper():
        out.append(Indication(TYPE, f"TYPE {tyre_type!r}"))
    mc_only = _numeric_keys(doc, MC_ONLY_KEYS)
    if mc_only:
        out.append(Indication(KEYS, f"MF-MCTyre keys {', '.join(mc_only)}"))
    mc_shared = _numeric_keys(doc, MC_SHARED_KEYS)
    if len(mc_shared) >= 3:  # only in a file that says nothing else (WEAK_KEYS)
        out.append(Indication(WEAK_KEYS, f"MF-MCTyre keys {', '.join(mc_shared[:4])}, ..."))
    return out


SWIFT_RING_KEYS = {
    "STRUCTURAL": ("C_BX0", "C_RX", "C_BT0", "C_BY", "C_RY", "C_BGAM", "C_RP", "K_BX",
                   "K_RX", "K_BT", "K_BY", "K_RY", "K_BGAM", "K_RP"),
    "CONTACT_PATCH": ("Q_A1", "Q_A2", "Q_LBF", "Q_LOS1", "Q_LOS2", "Q_LIMP1", "Q_LIMP2",
                      "Q_KC1", "Q_KC2", "Q_AMIN", "FLT_A"),
}


def _detect_swift10(doc: TirDocument) -> list[Indication]:
    out = _by_text(doc, _is_swift_text)
    ring = [k for section, keys in SWIFT_RING_KEYS.items()
            for k in _numeric_keys(doc, keys, section)]
    use_mode = doc.value("USE_MODE")
    if ring:
        out.append(Indication(STRUCTURE,
                              f"SWIFT rigid-ring parameters ({', '.join(ring[:3])}, ...)"))
    elif (isinstance(use_mode, float) and use_mode.is_integer()
          and abs(int(use_mode)) // 10 == 2):
        # Table 18's rigid-ring digit (20–24); a three-digit MF 6.x USE_MODE (124) is not.
        out.append(Indication(STRUCTURE, f"USE_MODE = {use_mode:g} (rigid ring)"))
    return out


def _mf6_format_version(t: str) -> int | None:
    """61 or 62 for a PROPERTY_FILE_FORMAT / TIRE_VERSION naming MF 6.1 or 6.2, 0 for
    one naming MF 6.x without the minor version ('PAC_MF6'), None otherwise."""
    if not _is_mf6_text(t):
        return None
    match = re.search(r"6\.?([12])", t)
    return int("6" + match.group(1)) if match else 0


def _detect_mf6(version: int) -> Callable[[TirDocument], list[Indication]]:
    """Detection of MF-Tyre 6.1 (``version`` 61) or 6.2 (62): FITTYP, and format or
    version texts naming it; a text naming only "MF 6" counts for the one FITTYP names
    (6.1 where it names neither)."""

    def detect(doc: TirDocument) -> list[Indication]:
        fit = _fittyp(doc)
        fittyp_62 = fit is not None and fit[1] == 62

        def matches(t: str) -> bool:
            v = _mf6_format_version(t)
            return v == version or (v == 0 and fittyp_62 == (version == 62))

        return _by_text(doc, matches) + _by_fittyp(doc, (version,))

    return detect


def _mf6_use_mode(value: float) -> int:
    """The steady part of an MF-Tyre 6.x USE_MODE (models.mf6x: 124 → 4, 5 combined slip
    with turn slip is kept as 5 for the backend; the sign mirrors); ValueError else."""
    from models.mf6x import parse_use_mode as parse_mf6

    parse_mf6(value)  # validates: units 0–5, tens 0–3, hundreds 0–5
    units = abs(int(value)) % 10
    return -units if value < 0 else units


def _swift_relaxation_lengths(tyre: Any, result: MFResult) -> tuple[Any, Any, list[str]]:
    """SWIFT-Tyre in USE_MODE 1x (no rigid ring): (236)–(237) from the SWIFT stiffnesses
    with K_x, K_y and R_e of the MF-Tyre 5.2 evaluation."""
    from models.swift.contact import relaxation_lengths
    from models.swift.parameters import SwiftParameters

    p = SwiftParameters.from_params(tyre)
    sigma_kappa, sigma_alpha = relaxation_lengths(p, result["Fz_eval"], result["Kx"],
                                                  result["Ky"], result["Re"])
    return sigma_kappa, sigma_alpha, [
        "SWIFT-Tyre in USE_MODE 1x: relaxation lengths from the SWIFT stiffnesses "
        "(236)–(237), with K_x, K_y and R_e of MF-Tyre 5.2"]


MF52 = register(ModelSpec(
    kind=ModelKind.MF52, label="MF-Tyre 5.2", cli_names=("mf52",),
    backend_module="models.mf52", tables=ModelKind.MF52, detect=_detect_mf52,
    evaluated_as=(ModelKind.MC11,), yields_to=(ModelKind.SWIFT10,),
    scaling_tables="manual Tables 6–8",
))
MC11 = register(ModelSpec(
    kind=ModelKind.MC11, label="MF-MCTyre 1.1", cli_names=("mc11",),
    backend_module="models.mfmc", tables=ModelKind.MC11, detect=_detect_mc11,
    evaluated_as=(ModelKind.MF52,), gyroscopic_cosine_always=True,
    scaling_tables="manual Tables 28–30", check_parameters=param_checks.mc11_conditions,
))
# SWIFT-Tyre's steady state is MF-Tyre 5.2 (Table 53: "MF-Tyre"), so an MF-Tyre 5.2
# indication agrees with it (MF52.yields_to).
SWIFT10 = register(ModelSpec(
    kind=ModelKind.SWIFT10, label="SWIFT-Tyre 1.0", cli_names=("swift", "swift10"),
    backend_module="models.mf52", tables=ModelKind.SWIFT10, detect=_detect_swift10,
    evaluated_as=(ModelKind.MF52, ModelKind.MC11),
    relaxation_lengths=_swift_relaxation_lengths, scaling_tables="manual Tables 6–8",
))
# MF-Tyre 6.1 and 6.2 (models.mf6x): the same equations, 6.2 with the loaded radius with
# camber; FITTYP in ``fixed`` tells the backend which, so a file may be evaluated as the
# other one. Their tables are the schema's MF 6.x keys.
_MF6_COMMON: dict[str, Any] = dict(
    backend_module="models.mf6x", tables=ModelKind.MF6X,
    inputs=frozenset({PRESSURE, TURN_SLIP}), steady_use_mode=_mf6_use_mode,
    scaling_tables="MF 6.x [SCALING_COEFFICIENTS]",
)
MF61 = register(ModelSpec(
    kind="MF-Tyre 6.1", label="MF-Tyre 6.1", cli_names=("mf61",), detect=_detect_mf6(61),
    evaluated_as=("MF-Tyre 6.2", ModelKind.MF52), fixed=MappingProxyType({"FITTYP": 61.0}),
    **_MF6_COMMON,
))
MF62 = register(ModelSpec(
    kind="MF-Tyre 6.2", label="MF-Tyre 6.2", cli_names=("mf62",), detect=_detect_mf6(62),
    evaluated_as=("MF-Tyre 6.1", ModelKind.MF52), fixed=MappingProxyType({"FITTYP": 62.0}),
    **_MF6_COMMON,
))
# What `--model mf6x` did before MF 6.x was implemented: a 6.x file through the MF-Tyre
# 5.2 equations (the same as `--model mf52`, said in the tyre's notes); never detected.
MF6X_AS_MF52 = register(ModelSpec(
    kind="MF-Tyre 6.x as 5.2", label="MF-Tyre 5.2 equations (6.x file)", cli_names=("mf6x",),
    backend_module="models.mf52", tables=ModelKind.MF52,
    evaluated_note=("evaluated with the MF-Tyre 5.2 equations as asked (--model mf6x); "
                    "MF-Tyre 6.x-only parameters are ignored"),
    scaling_tables="manual Tables 6–8",
))


def evaluation_inputs(spec: ModelSpec, p: Any = None, phit: Any = None,
                      turn_slip: bool = False, *, source: str | None = None
                      ) -> dict[str, Any]:
    """The keyword inputs of ``spec``'s backend: pressure and turn slip where it takes
    them; asking a model for an input it does not take is an error (never ignored)."""
    out: dict[str, Any] = {}
    if spec.takes_pressure:
        out["p"] = p
    elif p is not None:
        raise TyreFileError(f"{spec.kind} takes no inflation pressure (p)", file=source)
    if spec.takes_turn_slip:
        out["phit"] = phit
        out["turn_slip"] = bool(turn_slip)
    elif phit is not None or turn_slip:
        raise TyreFileError(f"{spec.kind} has no turn slip (phit)", file=source)
    return out


__all__ = [
    "EXTRA_INPUTS",
    "PRESSURE",
    "TURN_SLIP",
    "Indication",
    "ModelBackend",
    "ModelSpec",
    "choices",
    "cli_choices",
    "evaluation_inputs",
    "get",
    "register",
    "registered",
    "specs",
    "unregister",
]
