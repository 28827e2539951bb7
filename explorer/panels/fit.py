"""The Fit panel (in the Data tab): mode, a parameter checklist, Fit, Cancel, progress, restore.

A fit runs in a thread of its own (``models.fit.fit`` on the present tyre, with its edits,
and the Data tab's data set); a few times a second its best values so far become the
session's edits, so the curves follow the fit; Cancel stops it at its next evaluation
(the best values reached stay, said). While a fit runs, other edits (sliders, exact
entries, resets) are refused with a notice, and the tab says so: the fit works on the
tyre as it was when Fit was pressed, and an edit made meanwhile would otherwise become
part of its undo step. A whole fit — its progress updates and its result,
or the values reached when it was cancelled — is ONE undo step (:func:`fit_as_one_step`):
Undo puts back the edits as they were when Fit was pressed, Redo the fitted values.
"Restore pre-fit state" does the same in one click (itself one undo step). The dashed
baseline stays the file as loaded.
"""

from __future__ import annotations

import contextlib
import threading
import time
from collections.abc import Callable
from typing import TYPE_CHECKING

from models.fit import MODES, ORDER
from models.fit.solver import FitProgress, FitResult

if TYPE_CHECKING:
    import viser

PROGRESS_INTERVAL = 0.3  # s between curve updates during a fit
LOCKED_NOTE = ("*Edits are locked until the fit ends* (it works on the tyre as it was "
               "when Fit was pressed): Cancel to edit.")


def fit_as_one_step(session, data, *, mode: str | None, keys: list[str],
                    progress: Callable[[FitProgress], object] | None = None,
                    cancel=None, progress_interval: float = PROGRESS_INTERVAL) -> FitResult:
    """Fit the session's present tyre (with its edits) to ``data``: each progress update's
    best values, then the result's, become the session's edits, all of it one undo step.
    A cancelled fit keeps the best values it reached (a user who cancels has watched the
    curves move and usually wants to keep them; Undo or Restore takes them back)."""
    from models.fit import fit

    tyre = session.tyre

    def on_progress(p: FitProgress) -> None:
        session.edit_many(p.values)
        if progress is not None:
            progress(p)

    with session.one_step(exclusive="a fit"):  # other edits refused meanwhile (said)
        result = fit(tyre, data, mode=mode, params=keys, progress=on_progress,
                     progress_interval=progress_interval, cancel=cancel)
        session.edit_many(result.edits)
    return result


class FitPanel:
    """Fit controls (built in the current container, below the Data panel)."""

    def __init__(self, view, gui, data_panel) -> None:
        self.view = view
        self.session = view.session
        self.data_panel = data_panel
        self._thread: threading.Thread | None = None
        self._cancel = threading.Event()
        self._before: dict[str, float] | None = None
        guard = view.guard
        with gui.add_folder("Fit"):
            self.mode = gui.add_dropdown("Fit mode", options=list(ORDER),
                                         initial_value="pure-fy")
            self.mode.on_update(guard(self._on_mode))
            self.lambdas = gui.add_checkbox("λ only", initial_value=True,
                                            hint="fit the mode's scaling factors only")
            self.lambdas.on_update(guard(self._on_mode))
            # The mode's default set as a checklist (viser 1.1.1 has no multi-select: one
            # checkbox each, rebuilt when the mode or "λ only" changes), plus free keys.
            self._gui = gui
            self.checklist_folder = gui.add_folder("Parameters to fit")
            self.checks: dict[str, viser.GuiCheckboxHandle] = {}
            self.other_keys = gui.add_text(
                "Other keys", initial_value="",
                hint="extra keys to fit as well, comma-separated (e.g. PHY1,RHY1)")
            self.fit_button = gui.add_button("Fit", color="blue")
            self.fit_button.on_click(guard(self._on_fit))
            self.cancel_button = gui.add_button(
                "Cancel fit", disabled=True,
                hint="stop the fit: the best values reached stay (Undo takes them back)")
            self.cancel_button.on_click(guard(self._on_cancel))
            self.progress = gui.add_progress_bar(0.0, animated=False)
            self.restore_button = gui.add_button("Restore pre-fit state", disabled=True)
            self.restore_button.on_click(guard(self._on_restore))
            self.status = gui.add_markdown("Load measured data to fit.")
        self._on_mode(None)
        # Another tyre may have other keys: the checklist is rebuilt when the file changes
        # (not on edits: a fit's own updates must not reset the user's ticks).
        self._checked_for = self.session.baseline
        self._unsubscribe = self.session.subscribe(self._on_session)

    def _on_session(self, session) -> None:
        if session.baseline is not self._checked_for:
            self._checked_for = session.baseline
            self._on_mode(None)

    # -- controls -------------------------------------------------------------------------
    def _on_mode(self, _event) -> None:
        """A fresh checklist: the mode's default keys the tyre has, all on."""
        mode = MODES[self.mode.value]
        keys = mode.lambdas if self.lambdas.value else mode.coefficients
        present = [k for k in keys if k in self.session.tyre.params]
        with self.view.gui_lock:
            for handle in self.checks.values():
                handle.remove()
            self.checks = {}
            with self.checklist_folder:
                for key in present:
                    self.checks[key] = self._gui.add_checkbox(
                        key, initial_value=True, hint=f"fit {key} ({self.mode.value})")

    def selected_keys(self) -> list[str]:
        """The ticked keys of the checklist, then the other keys (each once)."""
        keys = [k for k, handle in self.checks.items() if handle.value]
        for key in self.other_keys.value.split(","):
            key = key.strip().upper()
            if key and key not in keys:
                keys.append(key)
        return keys

    def data_changed(self) -> None:
        with self.view.gui_lock:
            supported = {s.mode for s in self.data_panel.supports if s.supported}
            self.status.content = ("Fits the data supports: " + ", ".join(
                f"`{m}`" for m in ORDER if m in supported)) if supported else \
                "The data supports no fit (see the summary)."

    @property
    def running(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    def _on_fit(self, _event) -> None:
        if self.running:
            raise ValueError("a fit is running: cancel it first")
        data = self.data_panel.data
        if data is None:
            raise ValueError("no measured data: upload a file in the Data tab")
        keys = self.selected_keys()
        if not keys:
            raise ValueError("no parameters to fit: tick some or name other keys")
        self._before = {k: new for k, _old, new in self.session.edits()}
        self._cancel.clear()
        with self.view.gui_lock:
            self.fit_button.disabled = True
            self.cancel_button.disabled = False
            self.restore_button.disabled = False
            self.progress.value = 0.0
            self.progress.animated = True
            self.status.content = (f"Fitting {', '.join(keys)} ({self.mode.value}) … "
                                   f"{LOCKED_NOTE}")
        mode = self.mode.value
        self._thread = threading.Thread(
            target=self._run, args=(data, mode, keys), daemon=True,
            name="fit")
        self._thread.start()

    def _run(self, data, mode, keys) -> None:
        from models.errors import TyreFileError

        start = time.perf_counter()

        def progress(p) -> None:
            fraction = min(0.95, p.evaluations / (p.evaluations + 20.0))
            with self.view.gui_lock:
                self.progress.value = 100.0 * fraction
                self.status.content = (f"Fitting {', '.join(keys)} ({mode}) … "
                                       f"{p.evaluations} evaluations, cost {p.cost:.4g}, "
                                       f"{p.elapsed:.1f} s. {LOCKED_NOTE}")
            self.view.edits_changed()

        try:
            result = fit_as_one_step(self.session, data, mode=mode, keys=keys,
                                     progress=progress, cancel=self._cancel)
        except TyreFileError as err:
            self._finish(f"**Not fitted:** {err}")
            return
        except Exception as err:  # keep the tab alive; say what happened
            self._finish(f"**Fit failed:** {type(err).__name__}: {err}")
            return
        self.view.edits_changed()
        report = result.report
        lines = [f"**Fit {report.mode}: {report.status}** ({report.message}) — "
                 f"{report.evaluations} evaluations, {time.perf_counter() - start:.2f} s", "",
                 "| channel | points | RMS before | after | after / peak |",
                 "|---|---|---|---|---|"]
        for c in report.rms_after:
            lines.append(f"| {c} | {report.points[c]} | {report.rms_before[c]:.4g} | "
                         f"{report.rms_after[c]:.4g} | {report.nrms()[c]:.2%} |")
        lines += ["", "| parameter | before | after | ± s.e. |", "|---|---|---|---|"]
        for p in report.parameters:
            se = "—" if p.standard_error != p.standard_error else f"{p.standard_error:.3g}"
            lines.append(f"| `{p.key}` | {p.initial:.6g} | **{p.value:.6g}** | {se} |")
        if report.status == "cancelled":
            lines[1:1] = ["", "Cancelled: the best values reached are kept as the edits; "
                          "Undo or *Restore pre-fit state* takes the whole fit back."]
        warnings = report.warnings()
        if warnings:
            lines += ["", "**Warnings:**", ""] + [f"- {w}" for w in warnings[:20]]
        self._finish("\n".join(lines))

    def _finish(self, text: str) -> None:
        with self.view.gui_lock:
            self.progress.value = 100.0
            self.progress.animated = False
            self.fit_button.disabled = False
            self.cancel_button.disabled = True
            self.status.content = text
        with contextlib.suppress(Exception):  # the tab may be gone
            self.view.client.flush()

    def _on_cancel(self, _event) -> None:
        self._cancel.set()

    def _on_restore(self, _event) -> None:
        if self.running and self._thread is not None:
            self._cancel.set()
            self._thread.join(timeout=10.0)
        before = self._before or {}
        with self.session.one_step():  # one undo step back to the fitted values
            self.session.reset()
            if before:
                self.session.edit_many(before)
        self.view.edits_changed()
        with self.view.gui_lock:
            self.status.content = "Restored the edits as they were before the fit."
            self.restore_button.disabled = True

    def close(self) -> None:
        self._cancel.set()
        self._unsubscribe()
