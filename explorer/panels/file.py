"""The File tab: what was read, presets, upload, download, the SWIFT road, the edits."""

from __future__ import annotations

import math
from pathlib import Path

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
            raise ValueError("no preset chosen")
        warnings = self.session.load_path(path)
        self.view.tyre_changed(rebuild=True)
        self.view.notify("Loaded", f"{path.name}: {self.session.model}"
                         + (f", {len(warnings)} warning(s) (File tab)" if warnings else ""))

    def _on_upload(self, event) -> None:
        uploaded = event.target.value
        name = Path(str(uploaded.name or "upload.tir")).name
        warnings = self.session.load(bytes(uploaded.content), name)
        self.view.tyre_changed(rebuild=True)
        self.view.notify("Loaded", f"{name}: {self.session.model}"
                         + (f", {len(warnings)} warning(s) (File tab)" if warnings else ""))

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
    lines = [f"### {tyre.document.name}",
             f"Detected model **{detected_model}**, evaluated as "
             f"**{tyre.model}** · USE_MODE {tyre.use_mode} · FNOMIN "
             f"{fmt(tyre.params.get('FNOMIN', math.nan))} N · R0 "
             f"{fmt(tyre.params.get('UNLOADED_RADIUS', math.nan))} m"]
    warnings = tyre.warnings
    if warnings:
        lines.append(f"\n**{len(warnings)} note(s) on reading the file:**\n")
        lines += [f"- `{w}`" for w in warnings[:30]]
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
        rows.append(f"| `{key}` | {spec.symbol if spec else ''} | {fmt(old, 6)} | "
                    f"**{fmt(new, 6)}** |")
    return "\n".join(rows)
