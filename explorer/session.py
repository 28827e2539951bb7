"""Per-tab state of the explorer, and the logic behind every control (no viser here).

One :class:`Session` per browser tab holds the tyre as loaded (the *baseline*), the
parameter edits on top of it, the operating point, the evaluation settings (USE_MODE,
model override, validity limits, families) and the road. Controls call its methods;
:meth:`Session.curves` turns the current state into every plot's arrays
(:mod:`explorer.compute`: one vectorised ``Tyre.evaluate`` per change).

Interface for the SWIFT 3-D view (``explorer/scene``), exactly:

- ``session.tyre`` — the current :class:`models.tyre.Tyre` (edits applied);
- ``session.road`` — the current :class:`models.rdf.Road`, or ``None``;
- ``session.set_road(road)`` — replace the road (notifies subscribers);
- ``session.point`` — the current :class:`explorer.compute.OperatingPoint` (SI);
- ``session.subscribe(callback) -> unsubscribe`` — ``callback(session)`` runs after
  every change of the tyre (load, edit, reset, model) or the road, in the thread
  that made the change, outside the session's lock; exceptions it raises are caught
  and logged so they cannot break the control that caused the change.

Thread safety: viser runs callbacks in a thread pool, so every mutation takes the
session's lock, and readers take a consistent :meth:`snapshot`.

Undo / redo: every change of the edit set (edit, reset, undo, redo) is one step of
:meth:`Session.undo` / :meth:`Session.redo`; the steps of one slider drag (the same keys
changed again within UNDO_MERGE_SECONDS) are one step; so are all the changes inside
``with session.one_step():`` (a fit's progress updates and its result). A fit's step is
*exclusive* (``one_step(exclusive="a fit")``): while it runs, edits from any other thread are
refused (:class:`EditsLockedError`), since the fit works on the tyre as it was when it started
and its step would otherwise swallow them (Undo would take them back with the fit; Redo
would put the fit back without them). Loading another
tyre starts a new history (the GUI asks before it discards edits); a model switch keeps
the edits and their history.

Coalescing: :class:`LatestOnly` runs the newest of the jobs submitted while one is
running and drops the others, so a dragged slider never builds a backlog.
"""

from __future__ import annotations

import contextlib
import logging
import math
import threading
import time
from collections import OrderedDict
from collections.abc import Callable, Collection, Iterable, Mapping
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from explorer.compute import (
    DEFAULT_PLOTS,
    CurveSet,
    OperatingPoint,
    Settings,
    baseline_key,
    blocks_of,
    compute_curves,
    ranges_of,
)
from explorer.ranges import InputRange, nominal_load, slider_ranges
from models import registry
from models.errors import TyreFileError
from models.schema import find

if TYPE_CHECKING:
    import numpy as np

    Samples = Mapping[str, Mapping[str, np.ndarray]]  # CurveSet.baseline_samples

log = logging.getLogger(__name__)

class EditsLockedError(ValueError):
    """An edit refused because an exclusive step (a running fit) owns the edit set."""


MAX_UPLOAD_BYTES = 5 * 2**20  # 5 MiB: larger uploads are refused (issue 4: 5 MB)


def check_upload_size(content: bytes, name: str) -> None:
    """Refuse a file above the upload cap, before anything reads it (the server guard
    refuses larger uploads while they arrive; this holds the cap for any other path)."""
    if len(content) > MAX_UPLOAD_BYTES:
        raise TyreFileError(
            f"file is {len(content) / 2**20:.1f} MiB; uploads are limited to "
            f"{MAX_UPLOAD_BYTES // 2**20} MiB", file=name)

def read_tyre(content: bytes | str | Path, name: str | None, model: str | None):
    """``models.load_tyre`` (path or bytes; ``name`` for messages; ``model`` overrides)."""
    from models import load_tyre  # the model library, imported once it is needed

    return load_tyre(content, name=name, model=model)


def default_point(tyre) -> OperatingPoint:
    """Straight running at the nominal load and the measurement speed."""
    vref = tyre.params.get("LONGVL") or 16.7
    return OperatingPoint(Fz=nominal_load(tyre.params), Vx=float(vref))


@dataclass(frozen=True)
class SessionState:
    """A consistent copy of everything the curves depend on."""

    tyre: object  # models.tyre.Tyre, edits applied
    baseline: object  # the same file as loaded (and evaluated as ``model``)
    point: OperatingPoint
    settings: Settings
    road: object | None
    version: int
    comparison: object | None = None  # the comparison tyre (B), or None
    comparison_label: str = ""


# A change of these inputs leaves every sweep but its own as it was (same x grids, same
# block layout): the samples of the previous point then line up with the new curves.
_SWEPT_BY = {"Fz": "load", "Vx": "speed", "gamma": "gamma", "p": ""}


def _stale(cache: OrderedDict, key: tuple, plots: frozenset[str]):
    """The newest samples in ``cache`` for the same tyre, settings and plots as ``key``
    at an earlier point whose sweeps are those of ``key``'s point (see _SWEPT_BY), or
    None. ``key`` is (tyre id, point, *settings, plots) as baseline_key makes it."""
    point = key[1]
    blocks = blocks_of(plots, point.kappa, point.alpha)[0]
    for k in reversed(cache):
        if k[0] != key[0] or k[2:] != key[2:]:
            continue
        old = k[1]
        changed = [n for n in OperatingPoint.__dataclass_fields__
                   if getattr(old, n) != getattr(point, n)]
        if all(n in _SWEPT_BY and _SWEPT_BY[n] not in blocks for n in changed):
            return cache[k]
    return None


class LatestOnly:
    """Run submitted jobs so that only the newest waiting one runs ("latest wins").

    The first caller runs its job in its own thread and keeps draining: a job submitted
    meanwhile replaces any job still waiting, so however many arrive during one run,
    exactly one more runs after it. ``runs`` counts the jobs actually run.
    """

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._pending: Callable[[], None] | None = None
        self._busy = False
        self.runs = 0
        self.dropped = 0

    @property
    def pending(self) -> bool:
        """A job is waiting to run after the current one (a newer one is coming)."""
        with self._lock:
            return self._pending is not None

    def submit(self, job: Callable[[], None]) -> bool:
        """Queue ``job`` (replacing a waiting one); True if this call ran the jobs."""
        with self._lock:
            if self._pending is not None:
                self.dropped += 1
            self._pending = job
            if self._busy:
                return False
            self._busy = True
        while True:
            with self._lock:
                job, self._pending = self._pending, None
                if job is None:
                    self._busy = False
                    return True
                self.runs += 1
            try:
                job()
            except Exception as err:  # a failing redraw must not stop later ones
                log.error("coalesced job failed: %s: %s", type(err).__name__, err)
                log.debug("coalesced job failed", exc_info=True)


UNDO_MERGE_SECONDS = 1.0  # one drag of a slider is one undo step
UNDO_DEPTH = 200  # steps kept

BASELINE_CACHE = 64  # baseline sample sets kept per session (~30 kB each for a view)


class Session:
    """The state of one browser tab: tyre, edits, operating point, settings, road."""

    def __init__(self, tyre, *, road=None) -> None:
        self._lock = threading.RLock()
        self._subscribers: list[Callable[[Session], None]] = []
        self._detected = tyre.model
        self._baseline = tyre
        self._tyre = tyre
        self._edits: dict[str, float] = {}
        self._point = default_point(tyre)
        self._settings = Settings()
        self._road = road
        self._version = 0
        # Baseline samples by what they depend on, newest last (a slider dragged back
        # and forth revisits its steps); cleared when the baseline tyre changes, so a
        # key's id(baseline) always names a live tyre.
        self._baseline_cache: OrderedDict[tuple, Samples] = OrderedDict()
        self._baseline_cache_of: object | None = None
        # The comparison tyre (B) and its legend label; its samples by what they depend on.
        self._comparison: tuple[object, str] | None = None
        self._comparison_cache: OrderedDict[tuple, tuple | None] = OrderedDict()
        self.redraw = LatestOnly()
        # Edit sets before (undo) and after (redo) the present one, newest last; the keys
        # and time of the last recorded change, to merge the steps of a drag.
        self._undo: list[dict[str, float]] = []
        self._redo: list[dict[str, float]] = []
        self._last_change: tuple[frozenset[str], float] | None = None
        # Inside one_step(): how deep, and the edit set it started from (None once a new
        # tyre replaced the history it belonged to).
        self._step_depth = 0
        self._step_before: dict[str, float] | None = None
        # The thread of an exclusive step (a fit) and what it is, for the refusal's text
        self._step_owner: tuple[int, str] | None = None
        self.clock: Callable[[], float] = time.monotonic

    # -- construction ------------------------------------------------------------------
    @classmethod
    def from_file(cls, path: str | Path, *, road=None) -> Session:
        path = Path(path)
        tyre = read_tyre(path, path.name, None)
        check_model(tyre)
        return cls(tyre, road=road)

    # -- reading -----------------------------------------------------------------------
    @property
    def tyre(self):
        """The current tyre (edits applied)."""
        return self._tyre

    @property
    def baseline(self):
        """The tyre as loaded (evaluated as the chosen model)."""
        return self._baseline

    @property
    def road(self):
        return self._road

    @property
    def point(self) -> OperatingPoint:
        return self._point

    @property
    def settings(self) -> Settings:
        return self._settings

    @property
    def detected_model(self) -> str:
        """The model the file was detected as (a registry kind)."""
        return self._detected

    @property
    def model(self) -> str:
        """The model the tyre is evaluated as (a registry kind)."""
        return self._tyre.model

    @property
    def spec(self) -> registry.ModelSpec:
        """The registry's spec of :attr:`model`."""
        return self._tyre.spec

    @property
    def version(self) -> int:
        """Increases with every change of anything the curves depend on."""
        return self._version

    def model_choices(self) -> tuple[str, ...]:
        """The models the file may be evaluated as (the registry's; the detected first)."""
        return tuple(spec.kind for spec in registry.choices(self._detected))

    def model_labels(self) -> list[str]:
        """The GUI labels of :meth:`model_choices` (what the model dropdown offers)."""
        return [registry.get(kind).label for kind in self.model_choices()]

    def snapshot(self) -> SessionState:
        with self._lock:
            comp = self._comparison
            return SessionState(self._tyre, self._baseline, self._point, self._settings,
                                self._road, self._version,
                                comp[0] if comp else None, comp[1] if comp else "")

    def ranges(self) -> dict[str, InputRange]:
        """Slider ranges of the operating point (degrees for angles)."""
        return dict(ranges_of(self._baseline, self._settings.beyond))

    def edits(self) -> list[tuple[str, float, float]]:
        """``(KEY, as loaded, now)`` for every edited parameter, sorted by key."""
        return [(k, old, new) for k, (old, new) in sorted(self._tyre.edits.items())]

    def value(self, key: str) -> float:
        """A parameter's current SI value (schema default when absent from the file)."""
        name = key.strip().upper()
        if name not in self._tyre.params:
            raise TyreFileError("unknown parameter", file=self._tyre.document.name, key=name)
        return float(self._tyre.params[name])

    def loaded_value(self, key: str) -> float:
        return float(self._baseline.params[key.strip().upper()])

    # -- curves ------------------------------------------------------------------------
    def curves(self, state: SessionState | None = None,
               plots: Collection[str] | None = None, *, follow: bool = False) -> CurveSet:
        """The plots ``plots`` (keys; default every plot) for ``state`` (default: now).

        The baseline part is cached (for the last BASELINE_CACHE points, settings and
        plot sets of the same baseline tyre).

        ``follow``: the baseline and comparison curves may follow (the GUI's fast path:
        the edited tyre's curves are the ones being tuned). When they are not cached for
        this point but are for an earlier one whose sweeps are the same (only F_z, V_x, γ
        or p differ, and none of the plots sweeps that input), those are used and the
        result says ``complete=False``; nothing of it is cached, and the caller draws the
        complete set next (:meth:`curves` without ``follow``)."""
        s = state or self.snapshot()
        wanted = frozenset(DEFAULT_PLOTS if plots is None else plots)
        key = baseline_key(s.point, s.settings, s.baseline, wanted)
        cache = self._baseline_cache
        with self._lock:
            if self._baseline_cache_of is not s.baseline:
                cache.clear()
                self._baseline_cache_of = s.baseline
            cached = cache.get(key)
        comp_key = (id(s.comparison), *key[1:]) if s.comparison is not None else None
        with self._lock:
            comp_cached = self._comparison_cache.get(comp_key) if comp_key else None
            complete = True
            if follow and ((cached is None and s.tyre is not s.baseline)
                           or (comp_key is not None and comp_cached is None)):
                stale_base = cached if cached is not None or s.tyre is s.baseline \
                    else _stale(cache, key, wanted)
                stale_comp = comp_cached if comp_key is None or comp_cached is not None \
                    else _stale(self._comparison_cache, comp_key, wanted)
                usable = ((stale_base is not None or s.tyre is s.baseline)
                          and (comp_key is None or stale_comp is not None))
                if usable:
                    cached, comp_cached, complete = stale_base, stale_comp, False
        result = compute_curves(s.tyre, s.baseline, s.point, s.settings, plots=wanted,
                                baseline_samples=cached, comparison=s.comparison,
                                comparison_label=s.comparison_label,
                                comparison_samples=comp_cached)
        if not complete:
            return replace(result, complete=False)
        with self._lock:
            if self._baseline_cache_of is s.baseline:
                cache[key] = result.baseline_samples
                cache.move_to_end(key)
                while len(cache) > BASELINE_CACHE:
                    cache.popitem(last=False)
            comp = self._comparison
            if comp_key is not None and comp is not None and comp[0] is s.comparison:
                self._comparison_cache[comp_key] = result.comparison_samples
                self._comparison_cache.move_to_end(comp_key)
                while len(self._comparison_cache) > BASELINE_CACHE:
                    self._comparison_cache.popitem(last=False)
        return result

    # -- comparison (B) ----------------------------------------------------------------
    @property
    def comparison(self):
        """The comparison tyre (B) drawn on every plot, or None."""
        comp = self._comparison
        return comp[0] if comp else None

    @property
    def comparison_label(self) -> str:
        comp = self._comparison
        return comp[1] if comp else ""

    def freeze_comparison(self) -> str:
        """The current tyre with its edits, frozen as the comparison B; its label."""
        with self._lock:
            n = len(self._edits)
            label = (f"B: {self._baseline.document.name}"
                     + (f" + {n} edit{'s' if n != 1 else ''} (snapshot)" if n else " (snapshot)"))
            self._set_comparison(self._tyre, label)
        return label

    def load_comparison(self, content: bytes, name: str) -> str:
        """A second `.tir` as the comparison B (its own model); its label.

        Raises TyreFileError like :meth:`load`; the comparison is then unchanged."""
        check_upload_size(content, name)
        tyre = read_tyre(bytes(content), name, None)
        check_model(tyre)
        label = f"B: {name}"
        with self._lock:
            self._set_comparison(tyre, label)
        return label

    def clear_comparison(self) -> None:
        with self._lock:
            self._set_comparison(None, "")

    def _set_comparison(self, tyre, label: str) -> None:
        self._comparison = (tyre, label) if tyre is not None else None
        self._comparison_cache.clear()
        self._version += 1

    # -- operating point and settings --------------------------------------------------
    def set_point(self, **values: float) -> OperatingPoint:
        """Change inputs of the operating point (SI, radians). Unknown names raise."""
        clean: dict[str, Any] = {}  # float, or None for p (OperatingPoint's types)
        for name, value in values.items():
            if name not in OperatingPoint.__dataclass_fields__:
                raise ValueError(f"no operating-point input {name!r}")
            if name == "p" and value is None:  # back to the file's INFLPRES
                clean[name] = None
                continue
            number = float(value)
            if name == "p" and not number > 0.0:
                raise ValueError(f"p = {value!r}: an inflation pressure must be positive")
            if not math.isfinite(number):
                raise ValueError(f"{name} = {value!r} is not a finite number")
            clean[name] = number
        with self._lock:
            self._point = replace(self._point, **clean)
            self._version += 1
            return self._point

    def set_settings(self, **values) -> Settings:
        """Change evaluation settings: use_mode, limits, beyond, load_family, camber_family."""
        if "use_mode" in values and values["use_mode"] is not None:
            mode = int(values["use_mode"])
            if abs(mode) > 4:
                raise ValueError(f"USE_MODE {mode}: the curves are steady state (0–4, ±)")
            values["use_mode"] = mode
        with self._lock:
            self._settings = replace(self._settings, **values)
            self._version += 1
            return self._settings

    # -- the tyre ----------------------------------------------------------------------
    def edit(self, key: str, value: float) -> None:
        """Set one parameter (SI). Raises TyreFileError for an unknown key or bad value."""
        self.edit_many({key: value})

    def edit_many(self, edits: dict[str, float]) -> None:
        with self._lock:
            self._check_unlocked()
            merged = dict(self._edits)
            for key, value in edits.items():
                name = key.strip().upper()
                if name not in self._baseline.params and find(name) is None:
                    raise TyreFileError("unknown parameter", file=self._baseline.document.name,
                                        key=name)
                merged[name] = value
            self._set_edits(merged)
        self._notify()

    def reset(self, keys: Iterable[str] | None = None) -> None:
        """Undo the edits of ``keys`` (all edits when None)."""
        with self._lock:
            self._check_unlocked()
            if keys is None:
                merged: dict[str, float] = {}
            else:
                drop = {k.strip().upper() for k in keys}
                merged = {k: v for k, v in self._edits.items() if k not in drop}
            self._set_edits(merged)
        self._notify()

    def _set_edits(self, merged: dict[str, float], *, record: bool = True) -> None:
        # Back at the loaded value is no edit at all: the export stays byte-identical.
        loaded = self._baseline.params
        merged = {k: float(v) for k, v in merged.items()
                  if not (k in loaded and float(loaded[k]) == float(v))}
        # with_params refuses a set that cannot be right: the one checker of loads
        # (models.param_checks.check_edit), so nothing below runs for a refused edit.
        tyre = self._baseline.with_params(**merged) if merged else self._baseline
        before = self._edits
        self._edits = merged
        self._tyre = tyre
        self._version += 1
        if record and merged != before:
            self._record(before, merged)

    @contextlib.contextmanager
    def one_step(self, *, exclusive: str = ""):
        """The edit changes made inside are ONE undo step (from the edit set at entry to
        the one at exit): a fit's many progress updates undo at once. Undo and redo are
        refused inside (the next update would overwrite them); nests.

        ``exclusive`` (what runs, e.g. "a fit"): only this thread may change the edits
        until the step ends; an edit or reset from another thread raises
        :class:`EditsLockedError` (said in the tab), so it never becomes part of the step."""
        with self._lock:
            self._check_unlocked()
            self._step_depth += 1
            if self._step_depth == 1:
                self._step_before = dict(self._edits)
                if exclusive:
                    self._step_owner = (threading.get_ident(), exclusive)
        try:
            yield self
        finally:
            with self._lock:
                self._step_depth -= 1
                if self._step_depth == 0:
                    self._step_owner = None
                    before, self._step_before = self._step_before, None
                    if before is not None and before != self._edits:
                        self._undo.append(before)
                        del self._undo[:-UNDO_DEPTH]
                        self._redo.clear()
                    self._last_change = None  # the next edit is a step of its own

    def _check_unlocked(self) -> None:
        """Raise EditsLockedError if an exclusive step of another thread owns the edits."""
        owner = self._step_owner
        if owner is not None and owner[0] != threading.get_ident():
            raise EditsLockedError(f"{owner[1]} is running: edits are locked until it ends (it "
                              "works on the tyre as it was when it started; Cancel it to "
                              "edit)")

    @property
    def edits_locked(self) -> str:
        """What holds the edits (e.g. "a fit"), or "" when they are free."""
        owner = self._step_owner
        return owner[1] if owner is not None else ""

    @property
    def in_step(self) -> bool:
        """True inside :meth:`one_step` (a fit is applying its values)."""
        return self._step_depth > 0

    def _record(self, before: dict[str, float], after: dict[str, float]) -> None:
        """One undo step from ``before`` (merged with the last one within a drag)."""
        if self._step_depth:
            return  # one_step() records the whole change when it ends
        changed = frozenset(k for k in before.keys() | after.keys()
                            if before.get(k) != after.get(k))
        now = self.clock()
        last = self._last_change
        if not (self._undo and last is not None and last[0] == changed
                and now - last[1] <= UNDO_MERGE_SECONDS):
            self._undo.append(before)
            del self._undo[:-UNDO_DEPTH]
        self._redo.clear()
        self._last_change = (changed, now)

    @property
    def can_undo(self) -> int:
        """How many undo steps there are."""
        return len(self._undo)

    @property
    def can_redo(self) -> int:
        return len(self._redo)

    def undo(self) -> bool:
        """Back to the edit set before the last change; False if there is none."""
        return self._step(self._undo, self._redo)

    def redo(self) -> bool:
        """Forward again after an undo; False if there is nothing to redo."""
        return self._step(self._redo, self._undo)

    def _step(self, source: list, target: list) -> bool:
        with self._lock:
            if not source or self._step_depth:
                return False
            present = self._edits
            self._set_edits(source[-1], record=False)  # raises (nothing changed) if refused
            source.pop()
            target.append(present)
            self._last_change = None
        self._notify()
        return True

    def set_model(self, model: str) -> None:
        """Evaluate the same file (and edits) as another model of :meth:`model_choices`
        (its kind, GUI label or CLI name)."""
        kind = registry.get(model).kind
        if kind not in self.model_choices():
            raise TyreFileError(f"cannot be evaluated as {kind}",
                                file=self._baseline.document.name)
        with self._lock:
            if kind == self._baseline.model:
                return
            self._check_unlocked()  # a running fit works on the tyre of the other model
            source = self._baseline.to_tir()
            asked = None if kind == self._detected else kind
            baseline = read_tyre(source, self._baseline.document.name, asked)
            edits = {k: v for k, v in self._edits.items()}
            tyre = baseline.with_params(**edits) if edits else baseline
            self._baseline, self._tyre = baseline, tyre
            self._version += 1
        self._notify()

    def load(self, content: bytes, name: str) -> list[str]:
        """Replace the tyre by an uploaded `.tir`; returns the file's warnings.

        Raises TyreFileError (``FILE:LINE: message``) for a file that is too large,
        malformed, or of a model the explorer does not evaluate; the session is then
        unchanged (tyre, edits and operating point kept).
        """
        check_upload_size(content, name)
        tyre = read_tyre(bytes(content), name, None)
        check_model(tyre)
        self._replace_tyre(tyre)
        return tyre.warnings

    def load_path(self, path: str | Path) -> list[str]:
        """Replace the tyre by a file on the server (a preset)."""
        path = Path(path)
        return self.load(path.read_bytes(), path.name)

    def _replace_tyre(self, tyre) -> None:
        with self._lock:
            self._check_unlocked()  # a running fit would go on writing onto the new tyre
            self._detected = tyre.model
            self._baseline = self._tyre = tyre
            self._edits = {}
            self._undo.clear()  # a new tyre, a new history
            self._redo.clear()
            self._step_before = None  # a step begun on the old tyre records nothing
            self._last_change = None
            ranges = slider_ranges(tyre.params, beyond=self._settings.beyond)
            point = default_point(tyre)
            # Keep the slip and camber the user set where the new file's ranges allow.
            self._point = replace(
                point,
                alpha=math.radians(ranges["alpha"].clamp(math.degrees(self._point.alpha))),
                kappa=ranges["kappa"].clamp(self._point.kappa),
                gamma=math.radians(ranges["gamma"].clamp(math.degrees(self._point.gamma))),
            )
            self._version += 1
        self._notify()

    def export(self) -> bytes:
        """The `.tir` of the current tyre: the loaded file with only edited values changed."""
        return self._tyre.to_tir()

    def export_name(self) -> str:
        stem = Path(self._baseline.document.name).stem or "tyre"
        return f"{stem}_edited.tir" if self._edits else f"{stem}.tir"

    def adopt(self, other: Session) -> None:
        """Take over another session's whole state (a tab reloaded: see
        explorer.panels.persistence): tyre, edits and their history, point, settings,
        road and comparison."""
        state = other.handover()
        with self._lock:
            (self._detected, self._baseline, self._tyre, self._edits, self._point,
             self._settings, self._road, self._comparison, self._undo, self._redo) = state
            self._last_change = None
            self._baseline_cache.clear()
            self._comparison_cache.clear()
            self._version += 1
        self._notify()

    def handover(self) -> tuple:
        """This session's state as :meth:`adopt` takes it over (copies of the mutable parts)."""
        with self._lock:
            return (self._detected, self._baseline, self._tyre, dict(self._edits),
                    self._point, self._settings, self._road, self._comparison,
                    list(self._undo), list(self._redo))

    # -- the road ----------------------------------------------------------------------
    def set_road(self, road) -> None:
        with self._lock:
            self._road = road
            self._version += 1
        self._notify()

    # -- subscribers -------------------------------------------------------------------
    def subscribe(self, callback: Callable[[Session], None]) -> Callable[[], None]:
        """Call ``callback(session)`` after each tyre or road change; returns unsubscribe."""
        with self._lock:
            self._subscribers.append(callback)

        def unsubscribe() -> None:
            with self._lock:
                if callback in self._subscribers:
                    self._subscribers.remove(callback)

        return unsubscribe

    def _notify(self) -> None:
        with self._lock:
            callbacks = list(self._subscribers)
        for callback in callbacks:
            try:
                callback(self)
            except Exception as err:
                log.error("session subscriber failed: %s: %s", type(err).__name__, err)
                log.debug("session subscriber failed", exc_info=True)


def check_model(tyre) -> None:
    """Refuse, as TyreFileError, a tyre whose model's package cannot be imported."""
    tyre.spec.backend()
