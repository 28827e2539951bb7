"""The server writes nothing into its install or source tree (issue 11): serving and
using the GUI (uploads, edits, downloads, a model switch, SWIFT runs and their CSV and
.viser downloads) leaves every file of the repository as it was. The SWIFT tab's "Save
replay page" is left out: it writes a page by design (the SWIFT issue turns it into a
download)."""

from __future__ import annotations

import os
import uuid
from pathlib import Path

from explorer.app import ExplorerApp
from tests.conftest import PRESETS, ROOT
from tests.test_security import open_tab, uuid_of
from tests.waiting import gui_settled, wait_until

SKIP_DIRS = {".git", ".venv", "__pycache__", ".pytest_cache", ".ruff_cache", ".hypothesis",
             "artifacts", "build", ".mypy_cache"}


def tree_state(root: Path) -> dict[str, tuple[int, int]]:
    state = {}
    for folder, dirs, files in os.walk(root):
        dirs[:] = [d for d in dirs if d not in SKIP_DIRS and not d.endswith(".egg-info")]
        for name in files:
            path = Path(folder, name)
            info = path.stat()
            state[str(path.relative_to(root))] = (info.st_size, info.st_mtime_ns)
    return state


def test_serving_and_using_the_gui_writes_nothing_into_the_tree():
    before = tree_state(ROOT)
    app = ExplorerApp(host="127.0.0.1", port=0, verbose=False)
    try:
        tab, view = open_tab(app)

        def set_value(handle, value):
            tab.send("GuiUpdateMessage", uuid=uuid_of(handle), updates={"value": value})

        content = (PRESETS / "tyres" / "swift_205_60R15_manual.tir").read_bytes()
        old_slider = view.tyre_controls.lambdas["LMUY"]  # the loaded tyre's, replaced
        transfer = str(uuid.uuid4())
        tab.send("FileTransferStartUpload", source_component_uuid=uuid_of(view.file_panel.upload),
                 transfer_uuid=transfer, filename="uploaded.tir", mime_type="",
                 part_count=1, size_bytes=len(content))
        tab.send("FileTransferPart", source_component_uuid=uuid_of(view.file_panel.upload),
                 transfer_uuid=transfer, part_index=0, content=content)
        wait_until(lambda: view.session.tyre.document.name == "uploaded.tir"
                   and view.tyre_controls.lambdas.get("LMUY") not in (None, old_slider)
                   and view.tyre_controls.lambdas["LMUY"]._impl.removed is False, what="upload")
        gui_settled(view)  # the controls of the new tyre are all in place
        set_value(view.inputs.sliders["alpha"], 3.0)
        set_value(view.inputs.sliders["Fz"], 4500.0)
        set_value(view.tyre_controls.lambdas["LMUY"], 0.8)
        wait_until(lambda: view.session.edits(), what="the λ edit")
        set_value(view.swift.open_button, True)
        wait_until(lambda: view.swift.scene_panel is not None, timeout=60, what="SWIFT panel")
        panel = view.swift.scene_panel
        set_value(panel.speed, 12.0)
        wait_until(lambda: panel._prepared is not None
                   and panel._prepared.inputs.speed == 12.0, timeout=90, what="SWIFT run")
        for button in (panel.csv_button, panel.viser_button):
            set_value(button, True)
        wait_until(lambda: len(tab.messages("FileTransferStartDownload")) >= 2, timeout=90,
                   what="the SWIFT downloads")
        set_value(view.file_panel.preset, "mf52_205_60R15_car.tir")
        download = next(h for h in view.client.gui._gui_input_handle_from_uuid.values()
                    if getattr(h._impl.props, "label", "") == "Download edited .tir")
        set_value(download, True)
        wait_until(lambda: len(tab.messages("FileTransferStartDownload")) >= 3, what="download")
        load = next(h for h in view.client.gui._gui_input_handle_from_uuid.values()
                if getattr(h._impl.props, "label", "") == "Load preset")
        set_value(load, True)

        def discard_button():  # the tyre has edits: the File tab asks first
            return next((h for h in list(view.client.gui._gui_input_handle_from_uuid.values())
                         if str(getattr(h._impl.props, "label", "")).endswith(
                             "discard the edits") and not h._impl.removed), None)

        wait_until(lambda: discard_button() is not None, what="the confirmation")
        set_value(discard_button(), True)
        wait_until(lambda: view.session.tyre.document.name == "mf52_205_60R15_car.tir",
                   what="the preset")
        gui_settled(view)  # its controls rebuilt and the plots drawn
        tab.close()
    finally:
        app.stop()
    after = tree_state(ROOT)
    changed = sorted(k for k in before.keys() | after.keys() if before.get(k) != after.get(k))
    assert not changed, f"the server wrote into its tree: {changed[:10]}"
