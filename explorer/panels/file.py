"""The File tab: what was read, presets, upload, download, the SWIFT road, the edits."""

from __future__ import annotations

import math
from pathlib import Path

from explorer.markup import md_code, md_text
from explorer.server_guard import set_upload_cap
from explorer.session import MAX_UPLOAD_BYTES
from explorer.teaching import fmt
from models.schema import find


class FilePanel:
    """The File tab's controls and text (built in the current container)."""

    def __init__(self, view, gui) -> None:
        self.view = view
        self.session = view.session
        self.presets = view.presets
        self.roads = view.roads
        guard = view.guard
        self.file_info = gui.add_markdown("")
        names = list(self.presets) or ["(no presets)"]
        current = Path(self.session.baseline.document.name).name
        self.preset = gui.add_dropdown("Preset tyre", options=names,
                                       initial_value=current if current in names else names[0])
        load = gui.add_button("Load preset")
        load.on_click(guard(self._on_load_preset))
        self.upload = gui.add_upload_button(
            "Upload .tir", mime_type="*/*",
            hint=f"A .tir file of at most {MAX_UPLOAD_BYTES // 2**20} MiB")
        set_upload_cap(self.upload, MAX_UPLOAD_BYTES)  # refused while it arrives
        self.upload.on_upload(guard(self._on_upload))
        download = gui.add_button("Download edited .tir",
                                  hint="The loaded file with only the edited values changed")
        download.on_click(guard(self._on_download))
        if self.roads:
            road_names = list(self.roads)
            road = self.session.road
            current_road = next((n for n, p in self.roads.items()
                                 if road is not None and Path(road.name).name == p.name),
                                road_names[0])
            self.road_dropdown = gui.add_dropdown("Road (SWIFT)", options=road_names,
                                                  initial_value=current_road)
            self.road_dropdown.on_update(guard(self._on_road))
        self.edits_md = gui.add_markdown("")

    # -- callbacks -----------------------------------------------------------------------
    def _on_load_preset(self, _event) -> None:
        path = self.presets.get(self.preset.value)
        if path is None:
            raise ValueError(f"{self.preset.value} is not a preset: choose one to load")
        self.confirm_discard(f"Loading {path.name}", "Load it",
                             lambda: self._load(path.read_bytes(), path.name, preset=True))

    def _on_upload(self, event) -> None:
        uploaded = event.target.value
        name = Path(str(uploaded.name or "upload.tir")).name
        content = bytes(uploaded.content)
        self.confirm_discard(f"The upload {name}", "Replace the tyre",
                             lambda: self._load(content, name, preset=False))

    def _load(self, content: bytes, name: str, *, preset: bool) -> None:
        warnings = self.session.load(content, name)
        self.show_loaded(name, uploaded=not preset)
        self.view.tyre_changed(rebuild=True)
        self.view.notify("Loaded", f"{name}: {self.session.model}"
                         + (f", {len(warnings)} warning(s) (File tab)" if warnings else ""))

    def show_loaded(self, name: str, *, uploaded: bool) -> None:
        """The preset dropdown names what is loaded (an upload as an entry of its own)."""
        names = list(self.presets) or ["(no presets)"]
        label = f"{name} (uploaded)" if uploaded else name
        if label not in names:
            names.append(label)
        with self.view.gui_lock:
            self.preset.options = names
            self.preset.value = label

    def confirm_discard(self, what: str, verb: str, action) -> None:
        """Run ``action`` now if there are no edits; else ask first (a modal dialog)."""
        edits = self.session.edits()
        if not edits:
            action()
            return
        gui = self.view.client.gui
        keys = ", ".join(key for key, _old, _new in edits[:8]) + (" …" if len(edits) > 8
                                                                  else "")
        n = len(edits)
        with gui.add_modal(f"Discard {n} edit{'s' if n != 1 else ''}?") as modal:
            gui.add_markdown(
                f"{what} replaces the tyre, and its edits ({keys}) are lost: they cannot "
                "be undone. To keep them, cancel and use **Download edited .tir** first.")
            go = gui.add_button(f"{verb}, discard the edits", color="red")
            keep = gui.add_button("Cancel: keep the edits")

        def proceed(_event) -> None:
            modal.close()
            action()

        go.on_click(self.view.guard(proceed))
        keep.on_click(self.view.guard(lambda _event: modal.close()))

    def _on_download(self, _event) -> None:
        self.view.client.send_file_download(self.session.export_name(),
                                            self.session.export(), save_immediately=True)

    def _on_road(self, event) -> None:
        from models.rdf import read_rdf

        path = self.roads.get(event.target.value)
        if path is None:
            raise ValueError("no road chosen")
        self.session.set_road(read_rdf(path))

    # -- text ----------------------------------------------------------------------------
    def draw_text(self, state) -> None:
        """File information and the edits table (for a new tyre or new edits)."""
        self.file_info.content = file_info(state, self.session.detected_model)
        self.edits_md.content = edits_table(self.session.edits())


def file_info(state, detected_model) -> str:
    tyre = state.tyre
    lines = [f"### {md_text(tyre.document.name)}",
             f"Detected model **{detected_model}**, evaluated as "
             f"**{tyre.model}** · USE_MODE {tyre.use_mode} · FNOMIN "
             f"{fmt(tyre.params.get('FNOMIN', math.nan))} N · R0 "
             f"{fmt(tyre.params.get('UNLOADED_RADIUS', math.nan))} m"]
    warnings = tyre.warnings
    if warnings:
        lines.append(f"\n**{len(warnings)} note(s) on reading the file:**\n")
        lines += [f"- {md_code(w)}" for w in warnings[:30]]
        if len(warnings) > 30:
            lines.append(f"- … and {len(warnings) - 30} more")
    return "\n".join(lines)


def edits_table(edits) -> str:
    if not edits:
        return "**Edits:** none — the download is the file as loaded, byte for byte."
    rows = ["**Edits** (SI; the download changes only these values):", "",
            "| key | symbol | as loaded | now |", "|---|---|---|---|"]
    for key, old, new in edits:
        spec = find(key)
        rows.append(f"| {md_text(key)} | {spec.symbol if spec else ''} | {fmt(old, 6)} | "
                    f"**{fmt(new, 6)}** |")
    return "\n".join(rows)
