"""Comparison (A/B): a second `.tir` or a frozen snapshot of the present edits, drawn on
every plot of a tyre as "B: …" (black dash-dot) beside the dashed "as loaded" baseline
(the Transient and Sensitivity views draw B themselves; the Playground, which has no tyre,
says in its title that B is not drawn); the readout then shows A, B and A − B."""

from __future__ import annotations

from pathlib import Path

from explorer.markup import md_text
from explorer.server_guard import set_upload_cap
from explorer.session import MAX_UPLOAD_BYTES


class ComparisonPanel:
    """The comparison controls (built in the current container, the File tab)."""

    def __init__(self, view, gui) -> None:
        self.view = view
        self.session = view.session
        guard = view.guard
        with gui.add_folder("Comparison (B)"):
            self.status = gui.add_markdown("")
            freeze = gui.add_button(
                "Freeze current as B",
                hint="A snapshot of the tyre with its present edits, drawn on every plot")
            freeze.on_click(guard(self._on_freeze))
            self.upload = gui.add_upload_button(
                "Load B from .tir", mime_type="*/*",
                hint=f"A second .tir (at most {MAX_UPLOAD_BYTES // 2**20} MiB), any model")
            set_upload_cap(self.upload, MAX_UPLOAD_BYTES)  # refused while it arrives
            self.upload.on_upload(guard(self._on_upload))
            clear = gui.add_button("Clear B")
            clear.on_click(guard(self._on_clear))
        self.refresh()

    def refresh(self) -> None:
        label = self.session.comparison_label
        self.status.content = (
            f"Drawn on every plot of a tyre: **{md_text(label)}** (black dash-dot; on the "
            "Transient view its step responses, on Sensitivity its curve over the fan); the "
            "readout shows A − B. Not on the Playground: it has no tyre."
            if label else "No comparison: freeze the present edits or load a second file.")

    def _changed(self) -> None:
        with self.view.gui_lock:
            self.refresh()
        self.view.request_redraw()

    def _on_freeze(self, _event) -> None:
        self.session.freeze_comparison()
        self._changed()

    def _on_upload(self, event) -> None:
        uploaded = event.target.value
        name = Path(str(uploaded.name or "upload.tir")).name
        self.session.load_comparison(bytes(uploaded.content), name)
        self._changed()

    def _on_clear(self, _event) -> None:
        self.session.clear_comparison()
        self._changed()
