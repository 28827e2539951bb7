"""The one checker of a tyre's parameter set: what cannot be right is refused (or, with
``strict=False``, loaded with a warning that says what was substituted).

Each concern is a function ``(document, params, model) -> list[Finding]`` in
:data:`FILE_CHECKS` (on the file's values, before the model prepares them) or
``(tyre) -> list[Finding]`` for :func:`finite_outputs` (on an evaluation);
:func:`check_file` and :func:`check_outputs` run them all. ``load_tyre`` calls both, so
the API, ``check``, ``eval`` and a GUI upload refuse the same files with the same message
(docs/readings.md, "Parameter sets"); :func:`check_edit` holds a GUI edit to the same
checks.

The conditions a model states on its own data (MF-MCTyre 1.1: C_y + C_γ < 2 (129), …)
are warnings, never refusals: a :data:`Conditions` function here, ``(prepared, *,
source) -> warnings``, which the model's registry entry (``ModelSpec.check_parameters``)
names and the Tyre runs on load and after every edit.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from models import schema
from models.errors import TyreFileError
from models.result import OUTPUTS
from models.schema import ModelKind
from models.tir.reader import not_a_number_hint
from models.use_mode import parse_use_mode


@dataclass(frozen=True, slots=True)
class Finding:
    """A parameter set that cannot be right: ``message`` about ``key`` (None: the set)."""

    message: str
    key: str | None = None
    lenient: str = ""  # what loading anyway does (strict=False), said in the warning


Params = Mapping[str, Any]


def _used_keys(model: ModelKind) -> frozenset[str]:
    """The keys the equations (or the validity ranges) of ``model`` read."""
    return frozenset(key for (_, key), spec in schema.parameters_for(model).items()
                     if not spec.informational)


def unread_values(document: Any, params: Params, model: ModelKind) -> list[Finding]:
    """A value the model uses that could not be read as a number ("1,3", "nan", "0x10")
    would silently become the schema's default, one followed by more text ("1.3 1.4") is
    ambiguous: refused. (An empty value is absent: its
    default is used with a warning, as real fitting-tool exports have many.)"""
    used = _used_keys(model)
    found = []
    for entry in document.entries():
        if entry.key not in used or not (entry.unread or entry.trailing):
            continue
        if document.entry(entry.key) is not entry:
            continue  # not the effective one (a later line gives the key)
        if not entry.unread:
            found.append(Finding(
                f"text after the value {entry.raw!r}: {entry.trailing[:30]!r} (a $ or ! "
                f"starts a comment), and {model} uses {entry.key}", entry.key,
                f"{entry.raw} is used"))
            continue
        spec = schema.find(entry.key, entry.section) or schema.find(entry.key)
        default = spec.default if spec is not None else None
        found.append(Finding(
            f"{entry.raw!r} is not a number{not_a_number_hint(entry.raw)}, and {model} "
            f"uses {entry.key}",
            entry.key, f"the default {default!r} is used" if default is not None
            else "it is left out",
        ))
    return found


_RANGES = (("FZMIN", "FZMAX", "load"), ("KPUMIN", "KPUMAX", "longitudinal slip"),
           ("ALPMIN", "ALPMAX", "slip angle"), ("CAMMIN", "CAMMAX", "inclination angle"))


def inverted_ranges(document: Any, params: Params, model: ModelKind) -> list[Finding]:
    """A validity range whose minimum is above its maximum clips every input to nonsense."""
    found = []
    for low, high, what in _RANGES:
        lo, hi = params.get(low), params.get(high)
        if isinstance(lo, float) and isinstance(hi, float) and lo > hi:
            found.append(Finding(f"{low} = {lo:g} is above {high} = {hi:g}: the {what} "
                                 "range is inverted", low, "the range is used as written"))
    return found


def positive_dimensions(document: Any, params: Params, model: ModelKind) -> list[Finding]:
    """FNOMIN and UNLOADED_RADIUS divide the equations: they must be positive."""
    found = []
    for key, what in (("FNOMIN", "nominal load"), ("UNLOADED_RADIUS", "unloaded radius")):
        value = params.get(key)
        if isinstance(value, float) and not value > 0.0:
            found.append(Finding(f"the {what} must be positive (is {value:g})", key))
    return found


def use_mode(document: Any, params: Params, model: ModelKind) -> list[Finding]:
    """USE_MODE by the model's own definition (:func:`use_mode_error`): of the model the
    file is read as, or of the file's own (detected) model when another one was asked for
    (the Tyre then says which mode it uses)."""
    value = params.get("USE_MODE")
    if value is None:
        return []
    error = use_mode_error(value, model)
    if error is None:
        return []
    from models import registry
    from models.tir.detect import detect_model

    detected = registry.get(detect_model(document)[0]).tables  # the file's model's tables
    if detected != model and use_mode_error(value, detected) is None:
        return []  # the file's own model's mode (an MF 6.x file's 124 read as another model)
    return [Finding(error, "USE_MODE", "4 (combined slip) is used")]


def use_mode_error(value: float | int | str, model: ModelKind) -> str | None:
    """Why ``value`` is not a USE_MODE of ``model``, or None.

    The 2002 models: Table 18/40/52 (``models.use_mode``: 0–4, +10 transient, +20 SWIFT,
    negative mirrors). MF-Tyre 6.x files write three digits (docs/readings.md): units
    0–5 (5: combined with turn slip), tens 0–3 (steady, relaxation, non-linear
    relaxation, rigid ring), hundreds 0–5 (the road contact method), e.g. 124 or 14.
    """
    if model == ModelKind.MF6X:
        number = float(value) if not isinstance(value, str) else math.nan
        if not number.is_integer():
            return f"USE_MODE must be an integer, not {value!r}"
        mode = abs(int(number))
        if mode % 10 > 5 or mode // 10 % 10 > 3 or mode // 100 > 5:
            return (f"USE_MODE {int(number)} is not an MF-Tyre 6.x mode (three digits: "
                    "contact method 0-5, dynamics 0-3, slip 0-5)")
        return None
    try:
        parse_use_mode(value)
    except ValueError as err:
        return str(err)
    return None


FileCheck = Callable[[Any, Params, ModelKind], list[Finding]]
FILE_CHECKS: tuple[FileCheck, ...] = (unread_values, inverted_ranges, positive_dimensions,
                                      use_mode)


def finite_outputs(tyre: Any) -> list[Finding]:
    """Forces and moments finite over the validity range (a grid of loads, slips and
    cambers): FNOMIN = 1e308 or a coefficient of 1e300 makes them overflow."""
    p = tyre.params
    fnom = float(p.get("FNOMIN", 4000.0))
    fz_lo = float(p.get("FZMIN", 0.0) or 0.0)
    fz_hi = float(p.get("FZMAX", 0.0) or 0.0) or 2.0 * fnom
    fz = np.linspace(max(fz_lo, 0.05 * fz_hi), fz_hi, 4)
    kappa = np.array([-0.5, -0.05, 0.0, 0.05, 0.5])
    alpha = np.array([-0.3, -0.03, 0.0, 0.03, 0.3])
    gamma = np.array([-0.05, 0.0, 0.05])
    grid = np.meshgrid(fz, kappa, alpha, gamma, indexing="ij")
    try:
        with np.errstate(all="ignore"):
            result = tyre.evaluate(*[g.ravel() for g in grid], outputs=OUTPUTS)
    except TyreFileError:
        return []  # a model that is not evaluated (said elsewhere)

    try:
        outputs = {name: np.asarray(result[name], dtype=float) for name in OUTPUTS}
    except (TypeError, KeyError, ValueError):
        return []  # not an MFResult (a stand-in backend of a test)
    bad = [name for name, values in outputs.items() if not np.all(np.isfinite(values))]
    if not bad:
        return []
    huge = sorted((abs(v), k) for k, v in p.items()
                  if isinstance(v, float) and abs(v) > 1e100)
    cause = (" (parameters beyond 1e100: " + ", ".join(f"{k} = {p[k]:g}" for _, k in
                                                     reversed(huge[-4:])) + ")") if huge else ""
    key = huge[-1][1] if huge else None
    return [Finding(f"{', '.join(bad)} overflow to inf or NaN within the validity range"
                    f"{cause}", key, "the outputs hold NaN")]


def _raise_or_warn(findings: list[Finding], document: Any, strict: bool) -> list[str]:
    warnings = []
    for finding in findings:
        entry = document.entry(finding.key) if finding.key else None
        err = TyreFileError(finding.message, file=document.name,
                            line=entry.line if entry is not None else None,
                            section=entry.section if entry is not None else None,
                            key=finding.key)
        if strict or not finding.lenient:
            if strict and finding.lenient:
                err.message += " (strict=False or --lenient loads it anyway)"
            raise err
        warnings.append(f"{err}; loaded anyway (lenient): {finding.lenient}")
    return warnings


def check_file(document: Any, model: ModelKind, *, strict: bool = True) -> list[str]:
    """Run :data:`FILE_CHECKS` on ``document`` read as ``model``: raises
    :class:`TyreFileError` (FILE:LINE, section, key) for the first finding; with
    ``strict=False`` returns the warnings of what is loaded anyway instead."""
    params = {**schema.defaults(model), **document.numeric_params()}
    findings = [f for check in FILE_CHECKS for f in check(document, params, model)]
    return _raise_or_warn(findings, document, strict)


def check_outputs(tyre: Any, *, strict: bool = True) -> list[str]:
    """:func:`finite_outputs` of ``tyre``, refused or (``strict=False``) warned."""
    return _raise_or_warn(finite_outputs(tyre), tyre.document, strict)


# The checks an edit can fail: the values of the edited set (an edit is a number, so
# unread_values cannot newly apply), then the outputs.
EDIT_CHECKS: tuple[FileCheck, ...] = (inverted_ranges, positive_dimensions, use_mode)


def _findings(tyre: Any, checks: Sequence[FileCheck]) -> list[tuple[str, Finding]]:
    tables = tyre.spec.tables
    params = tyre.params  # the schema's defaults and the document's numbers, as check_file's
    return [(check.__name__, f) for check in checks for f in check(tyre.document, params, tables)]


def check_edit(before: Any, after: Any) -> None:
    """Refuse the edit that turns the Tyre ``before`` into ``after`` when it makes the set
    one that cannot be right (:data:`EDIT_CHECKS`, then :func:`finite_outputs`): raises
    :class:`TyreFileError` with the checker's message and key, as a load would. Only what
    the edit brought counts: a finding ``before`` already had (a file loaded with
    ``strict=False``) does not block further edits. The model's own conditions
    (:data:`Conditions`) stay warnings, in ``after.warnings``."""
    found = _findings(after, EDIT_CHECKS)
    if found:
        had = {(name, f.key) for name, f in _findings(before, EDIT_CHECKS)}
        found = [(name, f) for name, f in found if (name, f.key) not in had]
    if not found:
        outputs = finite_outputs(after)
        if outputs and not finite_outputs(before):
            found = [("finite_outputs", f) for f in outputs]
    if found:
        finding = found[0][1]
        key, message = finding.key, finding.message
        if key is None:  # the outputs: name what the edit changed
            changed = sorted(k for k, v in after.params.items() if before.params.get(k) != v)
            key = changed[0] if len(changed) == 1 else None
            message += f" after the edit of {', '.join(changed)}" if changed else ""
        entry = after.document.entry(key) if key else None
        raise TyreFileError(f"{message}: the edit is not applied",
                            file=after.document.name,
                            line=entry.line if entry is not None else None,
                            section=entry.section if entry is not None else None,
                            key=key)


def check_document(document: Any, model: str, *, strict: bool = True,
                   asked: bool = False, notes: Sequence[str] = ()) -> list[str]:
    """Both checks on a document without keeping the Tyre (``tyre-explorer check``);
    ``notes`` are the detection's. Returns the warnings beyond the reader's and ``notes``."""
    from models import registry
    from models.tyre import Tyre

    tables = registry.get(model).tables  # ``model``: a registry kind; the checks read tables
    warnings = check_file(document, tables, strict=strict)
    tyre = Tyre(document, model, asked=asked, notes=[*notes, *warnings])
    warnings += check_outputs(tyre, strict=strict)
    # and what the Tyre says beyond the reader (USE_MODE, LONGVL, the model's own checks)
    said = {str(w) for w in [*document.warnings, *document.default_warnings(tables)]}
    said.update(notes)
    return warnings + [w for w in tyre.warnings if w not in said and w not in warnings]


# -- the conditions a model states on its data (warnings; ModelSpec.check_parameters) ----
Conditions = Callable[..., list[str]]  # (prepared, *, source: str | None = None) -> warnings


def no_conditions(prepared: Any, *, source: str | None = None) -> list[str]:
    """A model that states no conditions on its data beyond the checks above."""
    return []


def mc11_conditions(prepared: Any, *, source: str | None = None) -> list[str]:
    """The conditions of the MF-MCTyre 1.1 chapter, as warnings (empty when all is well).

    ``prepared``: a :class:`models.mfmc.params.Prepared` or a flat SI mapping. Each
    warning starts with ``source: `` when a file name is given. (A missing LONGVL is the
    Tyre's warning for every model, so it is not repeated here.)
    """
    from models.mfmc.params import prepare

    p = prepare(prepared)
    warnings: list[str] = []
    Cy = p.PCY1 * p.LCY  # (131)
    Cgam = p.PCY2 * p.LCC  # (138)
    if not Cy + Cgam < 2.0:
        warnings.append(
            f"PCY1, PCY2: C_y + C_γ = PCY1·LCY + PCY2·LCC = {Cy:g} + {Cgam:g} = {Cy + Cgam:g}"
            " is not below 2 (129): the sine of (128) passes its peak, so at large slip"
            " angle and camber together the side force turns back and can change sign"
        )
    if Cgam == 0.0 and (p.PKY6 != 0.0 or p.PKY7 != 0.0):
        warnings.append(
            "PCY2: C_γ = PCY2·LCC = 0 (138) while the camber stiffness PKY6/PKY7 is not zero:"
            " the camber force of (128) vanishes"
        )
    if p.PEY5 * p.LEC > 1.0:
        warnings.append(
            f"PEY5: E_γ = PEY5·LEC = {p.PEY5 * p.LEC:g} exceeds 1 and is clipped to 1 (140)"
        )
    if not p.WIDTH > 0.0:
        warnings.append(
            "WIDTH: missing or not positive: the normal load from compression (99) needs"
            " the cross-section radius r_t = WIDTH/2"
        )
    return [f"{source}: {w}" for w in warnings] if source else warnings
