"""The tyre: a `.tir` document, its model, its SI parameters and a fast ``evaluate``.

A :class:`Tyre` is immutable. ``with_params`` edits the document (through the `.tir`
writer) and takes the parameters from the edited document, so the values the model
evaluates are exactly the values ``to_tir`` exports. An edit that only changes values
the file has keeps the rest of the tyre as it was (parameter defaults, the notes on the
file) and updates just those values: a slider's edit costs a fraction of a millisecond.
The parameter set of the model is built once per Tyre; ``evaluate`` is one vectorised
pass.

The model is a :class:`models.registry.ModelSpec` (``Tyre.spec``): its backend prepares
(with the spec's ``fixed`` values: FITTYP 62 for MF-Tyre 6.2) and evaluates, its tables
give the defaults, its USE_MODE reading and parameter checks apply.
"""

from __future__ import annotations

import functools
import math
import os
from collections.abc import Collection, Mapping
from pathlib import Path
from types import MappingProxyType
from typing import Any

from models import registry
from models.errors import TyreFileError
from models.registry import ModelSpec
from models.result import MFResult, asked_outputs
from models.schema import find


def _located(err: TyreFileError, document: Any) -> TyreFileError:
    """``err`` with the line and section of its key in ``document`` when it lacks them."""
    if err.line is not None or not err.key:
        return err
    entry = document.entry(err.key)
    if entry is None:
        return err
    return TyreFileError(err.message, file=err.file or document.name, line=entry.line,
                         section=entry.section, key=err.key)


def _default_params(spec: ModelSpec) -> dict[str, float]:
    return dict(_schema_defaults(spec.tables))


@functools.cache
def _schema_defaults(tables) -> MappingProxyType:
    """The schema's numeric defaults of a model's tables (computed once per table set)."""
    from models.schema import defaults

    return MappingProxyType(
        {k: float(v) for k, v in defaults(tables).items() if not isinstance(v, str)})


@functools.cache
def _takes_outputs(backend: Any) -> bool:
    """True when the backend's ``evaluate`` has the ``outputs=`` path (registry protocol);
    a backend without it is asked for everything, which holds the same values."""
    import inspect

    try:
        return "outputs" in inspect.signature(backend.evaluate).parameters
    except (TypeError, ValueError):  # pragma: no cover - not introspectable
        return False


class Tyre:
    """An immutable tyre: document, model, SI parameters, warnings and ``evaluate``."""

    __slots__ = (
        "_asked",
        "_backend",
        "_edits",
        "_file_notes",
        "_loaded",
        "_notes",
        "_numeric_keys",
        "_prepared",
        "_warnings",
        "document",
        "model",
        "params",
        "spec",
        "use_mode",
    )
    _asked: bool
    _backend: Any
    _edits: Any
    _file_notes: tuple[str, ...]
    _loaded: Mapping[str, float]
    _notes: tuple[str, ...]
    _numeric_keys: frozenset[str]
    _prepared: Any
    _warnings: tuple[str, ...]
    document: Any
    model: str  # the registry kind
    params: Mapping[str, float]
    spec: ModelSpec
    use_mode: int

    def __init__(
        self,
        document: Any,
        model: str | ModelSpec,
        *,
        asked: bool = False,
        notes: list[str] | tuple[str, ...] = (),
        loaded: Mapping[str, float] | None = None,
        _edited_from: Tyre | None = None,
        _changed: Mapping[str, float] | None = None,
    ) -> None:
        spec = registry.get(model)
        model = spec.kind
        base = _edited_from
        changed = _changed_values(base, document, model, _changed)
        prepared = None
        if changed is not None:
            assert base is not None  # (_changed_values gives None without a base)
            # Values of keys the file has changed, nothing else: the base tyre's
            # parameters, notes and numeric keys with those values, and its prepared
            # coefficients edited rather than rebuilt (the GUI's λ sliders land here).
            params = {**base.params, **changed}
            file_notes = base._file_notes
            numeric_keys = base._numeric_keys
            edit = getattr(base._backend, "prepare_edit", None)
            if edit is not None and base._prepared is not None:
                # (a value the model fixes, FITTYP of MF-Tyre 6.2, stays fixed)
                prepared = edit(base._prepared, {k: v for k, v in changed.items()
                                                 if k not in spec.fixed})
        else:
            numeric = document.numeric_params()
            if (base is not None and base.model == model
                    and numeric.keys() == base._numeric_keys
                    and document.warnings == base.document.warnings):
                # Only values changed: the keys that take defaults and the notes on the
                # file are the base tyre's (the same numeric keys, reader warnings).
                params = dict(base.params)
                file_notes = base._file_notes
            else:
                params = _default_params(spec)
                file_notes = tuple(
                    [str(w) for w in document.warnings]
                    + [str(w) for w in document.default_warnings(spec.tables)])
            params.update(numeric)
            numeric_keys = frozenset(numeric)
        warnings = [*file_notes, *notes]

        use_mode_value = params.get("USE_MODE", 4.0)
        try:
            spec.steady_use_mode(use_mode_value)  # the model's reading (Table 18: 24, −12)
            use_mode = int(use_mode_value)
        except ValueError as err:
            warnings.append(f"{document.name}: USE_MODE: {err}; using 4 (combined slip)")
            use_mode = 4
        if params.get("LONGVL", 0.0) <= 0.0:
            warnings.append(
                f"{document.name}: LONGVL: should be positive (manual, Table 1); the speed "
                "terms of the rolling resistance (84) are left out"
            )

        set_ = object.__setattr__
        set_(self, "document", document)
        set_(self, "model", model)
        set_(self, "spec", spec)
        set_(self, "params", MappingProxyType(params))
        set_(self, "use_mode", use_mode)
        set_(self, "_asked", asked)
        set_(self, "_notes", tuple(notes))
        set_(self, "_file_notes", file_notes)
        set_(self, "_numeric_keys", numeric_keys)
        set_(self, "_loaded", MappingProxyType(dict(loaded) if loaded is not None else params))
        set_(self, "_backend", base._backend if prepared is not None and base else None)
        set_(self, "_edits", None)
        set_(self, "_prepared", prepared)
        # Built once, here, so a bad parameter fails at load with file and key.
        try:
            _backend, prepared = self._prepare()
        except TyreFileError as err:
            raise _located(err, document) from None
        # The conditions a model states on its data (MF-MCTyre 1.1: C_y + C_γ < 2 (129),
        # …), on load and after every with_params.
        warnings += spec.checks()(prepared, source=document.name)
        if spec.evaluated_note:
            warnings.append(f"{document.name}: {spec.evaluated_note}")
        set_(self, "_warnings", tuple(warnings))

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError("Tyre is immutable; use with_params()")

    def __repr__(self) -> str:
        return f"<Tyre {self.document.name!r} {self.model} USE_MODE={self.use_mode}>"

    # -- the model ---------------------------------------------------------------------
    def _prepare(self):
        if self._prepared is None:
            backend = self.spec.backend()
            prepare = getattr(backend, "prepare", None)
            params = {**self.params, **self.spec.fixed} if self.spec.fixed else self.params
            prepared = prepare(params, source=self.document.name) if prepare else params
            object.__setattr__(self, "_backend", backend)
            object.__setattr__(self, "_prepared", prepared)
        return self._backend, self._prepared

    @property
    def warnings(self) -> list[str]:
        """Reader warnings, keys that took schema defaults, and model notes."""
        return list(self._warnings)

    @property
    def mirrored(self) -> bool:
        """True when the file's USE_MODE is negative (mirrored tyre characteristics)."""
        return self.use_mode < 0

    def evaluate(
        self,
        Fz,
        kappa,
        alpha,
        gamma,
        Vx=None,
        use_mode: int | None = None,
        limits: bool = True,
        *,
        p=None,
        phit=None,
        turn_slip: bool = False,
        outputs: Collection[str] | None = None,
    ) -> MFResult:
        """Steady-state forces, moments and intermediates (SI, radians, broadcasting).

        ``Vx=None`` is LONGVL; ``use_mode=None`` is the file's USE_MODE reduced to its
        steady-state part (24 → 4, −12 → −2); ``limits=False`` switches the validity
        ranges off (a lifted-off tyre still carries no force). For models that take them
        (``spec.inputs``): ``p`` the inflation pressure (Pa, None: INFLPRES), ``phit`` the
        turn slip φ_t (1/m, None: 0) and ``turn_slip`` the switch of its equations; a
        model without them refuses them. ``outputs`` (None: all) names the outputs
        wanted (of Fx, Fy, Fz, Mx, My, Mz): the model computes only what they need and
        the result holds just those, each equal to the full evaluation's, and no
        intermediates (a fit comparing Fy skips Mz, the moments and the radii).
        """
        spec = self.spec
        extra = registry.evaluation_inputs(spec, p, phit, turn_slip, source=self.document.name)
        # The model's reading of USE_MODE, reduced to its steady-state part (Table 18:
        # 24 → 4, −12 → −2; MF 6.x: 124 → 4).
        mode = spec.steady_use_mode(self.use_mode if use_mode is None else use_mode)
        backend, prepared = self._prepare()
        if outputs is not None:
            asked = asked_outputs(outputs)  # checked names (ValueError)
            if _takes_outputs(backend):  # else: everything (the same values)
                extra["outputs"] = asked
        return backend.evaluate(
            prepared, Fz, kappa, alpha, gamma, Vx, use_mode=mode, limits=limits, **extra
        )

    # -- editing and writing ---------------------------------------------------------------
    def with_params(self, *, check: bool = True, **edits: float) -> Tyre:
        """A copy with parameters changed (SI values, keys as in the file, any case).

        The edit goes through the document, so :meth:`to_tir` exports what is evaluated.
        It is checked as a load is (``models.param_checks.check_edit``, the one checker of
        ``check``, ``eval`` and the GUI): an edit that makes the set one that cannot be right
        (FZMIN > FZMAX, FNOMIN ≤ 0, outputs that overflow …) raises :class:`TyreFileError`.
        ``check=False`` skips that (it costs one small evaluation) for trial sets that are
        never handed to a user, such as a fit's steps.
        """
        if not edits:
            return self
        clean: dict[str, float] = {}
        for key, value in edits.items():
            name = key.strip().upper()
            if name not in self.params and find(name) is None:
                raise TyreFileError("unknown parameter", file=self.document.name, key=name)
            try:
                number = float(value)
            except (TypeError, ValueError):
                raise TyreFileError(
                    f"value {value!r} is not a number", file=self.document.name, key=name
                ) from None
            if not math.isfinite(number):
                raise TyreFileError(
                    f"value {number} is not finite", file=self.document.name, key=name
                )
            if name == "USE_MODE":
                try:
                    self.spec.steady_use_mode(number)  # the model's reading
                except ValueError as err:
                    raise TyreFileError(str(err), file=self.document.name, key=name) from None
            clean[name] = number
        document = self.document.with_values(clean)
        edited = Tyre(document, self.model, asked=self._asked, notes=self._notes,
                      loaded=self._loaded, _edited_from=self, _changed=clean)
        if check:
            from models.param_checks import check_edit  # imports the registry, which needs Tyre

            check_edit(self, edited)
        return edited

    def to_tir(self) -> bytes:
        """The `.tir` bytes: the loaded file with only the edited values changed."""
        return self.document.to_bytes()

    @property
    def edits(self) -> dict[str, tuple[float, float]]:
        """``KEY -> (as loaded, now)`` for every parameter whose value changed."""
        if self._edits is None:  # computed once: the tyre is immutable
            changed: dict[str, tuple[float, float]] = {}
            for key in sorted(set(self._loaded) | set(self.params)):
                before, now = self._loaded.get(key, math.nan), self.params.get(key, math.nan)
                if before != now and not (math.isnan(before) and math.isnan(now)):
                    changed[key] = (before, now)
            object.__setattr__(self, "_edits", MappingProxyType(changed))
        return dict(self._edits)


def _changed_values(base: Tyre | None, document: Any, model: str,
                    changed: Mapping[str, float] | None) -> dict[str, float] | None:
    """The SI values ``changed`` took in ``document``, when that is all that differs from
    ``base`` (keys the file already has, numbers, the same model and reader warnings);
    else None (the new tyre is built from the whole document)."""
    if base is None or changed is None or base.model != model:
        return None
    if document.warnings != base.document.warnings:
        return None
    out: dict[str, float] = {}
    for key in changed:
        if key not in base._numeric_keys:
            return None  # a key the writer added (or SECTION.KEY): the numeric keys change
        value = document.value(key)
        if not isinstance(value, float):
            return None
        out[key] = value  # as the file now reads it (the writer's text, read back)
    return out


def load_tyre(
    path_or_bytes: str | os.PathLike[str] | bytes,
    *,
    name: str | None = None,
    model: str | ModelSpec | None = None,
    strict: bool = True,
) -> Tyre:
    """Read a `.tir` file (path, or its bytes) and make the :class:`Tyre`.

    ``model`` (a registry kind, label or CLI name) overrides the detected model (e.g. to
    evaluate an MF-Tyre 6.x file with the MF-Tyre 5.2 equations). Raises
    :class:`TyreFileError` for an unusable file or an unknown model, and for a parameter
    set that cannot be right (models.param_checks); ``strict=False`` loads the latter
    anyway, each substitution listed in the warnings.
    """
    from models.tir import detect_model, read_tir

    if isinstance(path_or_bytes, bytes | bytearray | memoryview):
        source: Any = bytes(path_or_bytes)
    else:
        source = Path(os.fspath(path_or_bytes))  # always a path, never text
    document = read_tir(source, name=name)
    detected, notes = detect_model(document)
    if model is None:
        return _checked(document, detected, False, list(notes), strict)
    kind = registry.get(model).kind
    notes = list(notes)
    if kind != detected:
        notes.append(f"{document.name}: detected {detected}, evaluated as {kind} as asked")
    return _checked(document, kind, True, notes, strict)


def _checked(document: Any, model: str, asked: bool, notes: list[str],
             strict: bool) -> Tyre:
    """The Tyre, after the parameter-set checks (models.param_checks) before and after
    (those read the model's schema tables, ``spec.tables``)."""
    from models import param_checks

    tables = registry.get(model).tables
    notes = [*notes, *param_checks.check_file(document, tables, strict=strict)]
    tyre = Tyre(document, model, asked=asked, notes=notes)
    extra = param_checks.check_outputs(tyre, strict=strict)
    return Tyre(document, model, asked=asked, notes=notes + extra) if extra else tyre
