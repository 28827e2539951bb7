"""The one result container of every steady-state evaluation (MF-Tyre 5.2, MF-MCTyre 1.1).

An :class:`MFResult` holds the six outputs of Table 18 (Fx, Fy, Fz, Mx, My, Mz), every
intermediate quantity by its manual name (``result["Kx"]``, ``result.Kx``) and the per-point
validity-range flags (:class:`Clipped`).

Quantities that depend on the load only may be stored with the shape of the load input
(a curve at one load keeps ``Kx`` as a 0-d array); every access broadcasts to the full
shape of the evaluation, so callers always see arrays of ``result.shape``.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Iterable, Iterator, Mapping
from dataclasses import dataclass, field, replace
from typing import Any, cast

import numpy as np

OUTPUTS: tuple[str, ...] = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
_OUTPUT_SET = frozenset(OUTPUTS)

def asked_outputs(outputs: Collection[str] | None) -> frozenset[str] | None:
    """The outputs ``Tyre.evaluate(outputs=...)`` asks for, checked (None: all six).

    A name that is not one of :data:`OUTPUTS` is a ValueError naming them; a string is
    refused too (``"Fy"`` would be read as its letters)."""
    if outputs is None:
        return None
    if isinstance(outputs, str):
        raise ValueError(f"outputs must be a collection of names, not the string {outputs!r}")
    asked = frozenset(outputs)
    unknown = sorted(asked - _OUTPUT_SET)
    if unknown:
        raise ValueError(f"unknown output(s) {', '.join(map(repr, unknown))}; "
                         f"outputs are {', '.join(OUTPUTS)}")
    return asked


# What a model does for 0 < F_z < FZMIN (the ``Fz_low`` flag), in the user's words.
LOW_LOAD_SCALED = "evaluated at FZMIN, outputs scaled by Fz/FZMIN"


class PointFlags(dict[str, bool]):
    """The flags of one point (``Clipped.at``), with the model's ``low_load`` wording."""

    low_load: str = LOW_LOAD_SCALED


@dataclass(frozen=True)
class Clipped:
    """Per-point flags: which inputs were outside the validity range of the data set.

    ``p``: inflation pressure evaluated at PRESMIN or PRESMAX (all False for the models
    that take no pressure); ``Fz_high``: evaluated at FZMAX; ``Fz_low``: 0 < Fz < FZMIN,
    where the model does what ``low_load`` says (MF-Tyre 5.2, MF-MCTyre: outputs at FZMIN
    scaled by Fz/FZMIN; MF-Tyre 6.x: see models.mf6x.inputs); ``lift_off``: Fz ≤ 0, zero
    force (flagged even with limits off).
    """

    kappa: np.ndarray
    alpha: np.ndarray
    gamma: np.ndarray
    p: np.ndarray
    Fz_high: np.ndarray
    Fz_low: np.ndarray
    lift_off: np.ndarray
    low_load: str = field(default=LOW_LOAD_SCALED, compare=False)

    FIELDS = ("kappa", "alpha", "gamma", "p", "Fz_high", "Fz_low", "lift_off")

    @property
    def any(self) -> np.ndarray:
        """True where at least one input was clipped (lift-off included)."""
        out = np.zeros(np.shape(self.kappa), dtype=bool)
        for name in self.FIELDS:
            out |= getattr(self, name)
        return out

    def as_dict(self) -> dict[str, np.ndarray]:
        return {name: getattr(self, name) for name in self.FIELDS}

    def at(self, index: int) -> PointFlags:
        """The flags at one point (``index`` into the flattened shape)."""
        flags = PointFlags({name: bool(np.asarray(getattr(self, name)).item(index))
                            for name in self.FIELDS})
        flags.low_load = self.low_load
        return flags

    def with_flags(self, flags: dict[str, np.ndarray]) -> Clipped:
        """The same record (its ``low_load`` wording) with other flag arrays."""
        return replace(self, **cast("dict[str, Any]", flags))

    def counts(self) -> dict[str, int]:
        """How many points were clipped per input (for status lines and warnings)."""
        return {name: int(np.count_nonzero(getattr(self, name))) for name in self.FIELDS}


class MFResult(Mapping[str, np.ndarray]):
    """Outputs and intermediates of one vectorised evaluation, all of shape ``self.shape``.

    ``result.Fx`` / ``result["Fx"]`` are the outputs; ``result.names()`` lists the
    intermediates (outputs excluded) in the order the model computed them;
    ``result.as_dict()`` gives outputs then intermediates as full-shape arrays.

    A model may deliver the intermediates later: with ``compute_rest`` (a callable giving
    every intermediate) and their ``names``, the first access to one of them calls it
    once. Large evaluations use this so that 10⁶ points do not allocate sixty arrays
    nobody asked for; the values are the same as if they had been computed at once.

    With ``asked`` (the ``outputs=`` of ``Tyre.evaluate``) the result holds just those
    outputs and no intermediates: the model computed only what they need, and asking
    for anything else is a KeyError saying so (never a silent zero).
    """

    __slots__ = ("_asked", "_names", "_outputs", "_rest", "_values", "clipped", "model",
                 "shape", "use_mode")
    _asked: frozenset[str] | None
    _names: list[str]
    _outputs: tuple[str, ...]
    _rest: Callable[[], Mapping[str, np.ndarray]] | None
    _values: dict[str, np.ndarray]
    clipped: Clipped
    model: str
    shape: tuple[int, ...]
    use_mode: int

    def __init__(
        self,
        outputs: Mapping[str, np.ndarray],
        intermediates: Mapping[str, np.ndarray],
        *,
        shape: tuple[int, ...],
        clipped: Clipped,
        use_mode: int,
        model: str,
        names: list[str] | None = None,
        compute_rest: Callable[[], Mapping[str, np.ndarray]] | None = None,
        asked: frozenset[str] | None = None,
    ) -> None:
        wanted = OUTPUTS if asked is None else tuple(n for n in OUTPUTS if n in asked)
        missing = [name for name in wanted if name not in outputs]
        if missing:
            raise ValueError(f"result lacks outputs {missing}")
        if compute_rest is not None and names is None:
            raise ValueError("compute_rest needs the names of the intermediates")
        if asked is not None and (intermediates or names or compute_rest is not None):
            raise ValueError("a result of asked outputs holds no intermediates")
        values: dict[str, np.ndarray] = {name: outputs[name] for name in wanted}
        self_set = object.__setattr__
        self_set(self, "_asked", asked)
        self_set(self, "_outputs", wanted)
        self_set(self, "_values", values)
        self._merge(intermediates)
        if names is None:  # the intermediates given (checked against the outputs above)
            all_names = [n for n in values if n not in _OUTPUT_SET]
        else:
            all_names = list(names)
            clash = _OUTPUT_SET.intersection(all_names)
            if clash:
                raise ValueError(f"intermediates {sorted(clash)} clash with outputs")
        self_set(self, "_names", all_names)
        self_set(self, "_rest", compute_rest)
        self_set(self, "shape", tuple(shape))
        self_set(self, "clipped", clipped)
        self_set(self, "use_mode", int(use_mode))
        self_set(self, "model", model)

    def _merge(self, intermediates: Mapping[str, np.ndarray]) -> None:
        if not _OUTPUT_SET.isdisjoint(intermediates):
            clash = sorted(_OUTPUT_SET.intersection(intermediates))
            raise ValueError(f"intermediates {clash} clash with outputs")
        self._values.update(intermediates)

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError("MFResult is immutable")

    # -- Mapping ---------------------------------------------------------------------------
    def __getitem__(self, name: str) -> np.ndarray:
        value = self._values.get(name)
        if value is None:
            if self._rest is not None and name in self._names:
                self._merge(self._rest())
                object.__setattr__(self, "_rest", None)
                value = self._values.get(name)
            if value is None:
                if self._asked is not None:
                    raise KeyError(f"{name!r} was not computed: the evaluation was asked "
                                   f"for {', '.join(self._outputs) or 'no output'} only")
                raise KeyError(f"{name!r} is not a quantity of this result")
        if np.shape(value) == self.shape:
            return value
        return np.broadcast_to(value, self.shape)  # read-only view, no copy

    def __iter__(self) -> Iterator[str]:
        return iter((*self._outputs, *self._names))

    def __len__(self) -> int:
        return len(self._outputs) + len(self._names)

    def __contains__(self, name: object) -> bool:
        return name in self._outputs or name in self._names

    def __getattr__(self, name: str) -> np.ndarray:
        # Only reached when normal lookup fails, i.e. for the quantities.
        if name.startswith("_"):
            raise AttributeError(name)
        try:
            return self[name]
        except KeyError:
            raise AttributeError(f"MFResult has no quantity {name!r}") from None

    def __dir__(self) -> list[str]:
        return [*super().__dir__(), *self._outputs, *self._names]

    def __repr__(self) -> str:
        return f"<MFResult {self.model} use_mode={self.use_mode} shape={self.shape}>"

    # -- conveniences ------------------------------------------------------------------
    def names(self) -> list[str]:
        """Names of the intermediates (the six outputs excluded), in computation order."""
        return list(self._names)

    def values_at(self, index: int, names: Iterable[str]) -> dict[str, float]:
        """The named quantities this result has, as floats at one point (``index`` into
        the flattened ``shape``): ``float(result[name].flat[index])`` without building
        a full-shape view per name (the GUI reads fifty of them per redraw)."""
        out: dict[str, float] = {}
        values, shape = self._values, self.shape
        for name in names:
            value = values.get(name)
            if value is None:
                if name not in self:
                    continue
                value = self[name]  # computed on first access, full shape
            elif getattr(value, "shape", ()) != shape:  # parameter- or load-only
                if np.ndim(value) == 0:
                    out[name] = float(value)
                    continue
                value = np.broadcast_to(value, shape)
            out[name] = float(value.item(index))
        return out

    def as_dict(self) -> dict[str, np.ndarray]:
        """Outputs then intermediates, each a full-shape array."""
        return {name: self[name] for name in self}
