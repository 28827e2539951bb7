"""viser through its public API (issue 11): internals are used in two commented places
only — explorer.server_guard (the security hooks) and explorer.plots.send_data (the fast
chart update) — both tested here against the viser version pyproject.toml declares."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import numpy as np
import pytest
import viser

from explorer import server_guard
from explorer.plots import send_data
from tests.conftest import ROOT

ALLOWED = {"explorer/server_guard.py", "explorer/plots.py"}
# `obj._name` on anything but self/cls, `getattr(obj, "_name")`, `from viser import _x`
FOREIGN_PRIVATE = re.compile(
    r"(?<![\w.])(?!self\b|cls\b)\w+(?:\.\w+)*\._[a-z]\w*"
    r"|getattr\([^,]+,\s*[\"']_[a-z]\w*[\"']"
    r"|from viser(?:\.\w+)* import _\w+|import viser\.(?:\w+\.)*_\w+")


def test_viser_internals_are_used_only_by_the_guard_and_send_data():
    offenders = []
    for path in sorted((ROOT / "explorer").rglob("*.py")):
        rel = path.relative_to(ROOT).as_posix()
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            code = line.split("#", 1)[0]
            if FOREIGN_PRIVATE.search(code) and rel not in ALLOWED:
                offenders.append(f"{rel}:{number}: {line.strip()}")
    assert not offenders, "\n".join(offenders)


def test_the_declared_viser_version_is_the_one_tested():
    meta = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["dependencies"]
    spec = next(d for d in meta if d.split("=")[0].split("<")[0].split(">")[0] == "viser")
    assert spec.split("#")[0].strip() == f"viser=={viser.__version__}"


@pytest.fixture
def server():
    server = viser.ViserServer(host="127.0.0.1", port=0, verbose=False)
    yield server
    server.stop()


def test_send_data_queues_and_stores_what_the_public_setter_does(server, monkeypatch):
    x = np.linspace(0.0, 1.0, 5)
    handle = server.gui.add_uplot((x, x**2), ({"label": "x"}, {"label": "y"}))
    sent = []
    ws = server._websock_server
    original = ws.queue_message
    monkeypatch.setattr(ws, "queue_message", lambda m: (sent.append(m), original(m)))
    data = (x, np.sin(x))
    handle.data = data  # the public setter
    public = sent[-1]
    stored_public = tuple(np.array(a) for a in handle.data)
    send_data(handle, (x, np.sin(x)))
    fast = sent[-1]
    assert type(fast) is type(public) and fast.uuid == public.uuid
    assert fast.updates.keys() == public.updates.keys() == {"data"}
    for a, b in zip(fast.updates["data"], public.updates["data"], strict=True):
        assert a.dtype == np.float64 and np.array_equal(a, b)
    for a, b in zip(handle.data, stored_public, strict=True):
        assert np.array_equal(a, b)


def test_send_data_on_a_removed_chart_behaves_as_the_setter(server):
    x = np.linspace(0.0, 1.0, 5)
    handle = server.gui.add_uplot((x, x), ({"label": "x"}, {"label": "y"}))
    handle.remove()
    with pytest.raises(RuntimeError) as public:
        handle.data = (x, 2 * x)
    with pytest.raises(RuntimeError) as fast:
        send_data(handle, (x, 2 * x))
    assert str(fast.value) == str(public.value)


def test_the_guard_fails_closed_on_a_viser_it_cannot_hook(monkeypatch):
    monkeypatch.setattr(server_guard, "VISER_HTTP_HANDLER", "not_viser_http_server")
    with pytest.raises(RuntimeError, match="could not be guarded"):
        server_guard.guarded_server(server_guard.Access("127.0.0.1"), host="127.0.0.1",
                                    port=0, verbose=False)
    import websockets.asyncio.server as ws_server

    assert ws_server.serve.__module__ == "websockets.asyncio.server"  # restored


def test_the_explorer_redraws_on_viser_s_public_event_loop():
    from explorer.app import ExplorerApp
    from tests.test_security import open_tab

    app = ExplorerApp(host="127.0.0.1", port=0, verbose=False)
    try:
        tab, view = open_tab(app)
        assert view._loop is app.server.get_event_loop()
        tab.close()
    finally:
        app.stop()


def test_the_package_declares_its_presets_as_package_data():
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())
    patterns = config["tool"]["setuptools"]["package-data"]["explorer.presets"]
    shipped = {p.relative_to(ROOT / "presets").as_posix()
               for p in (ROOT / "presets").rglob("*") if p.is_file()}
    covered = {s for s in shipped if any(Path(s).match(p) for p in patterns)}
    assert covered == shipped, f"presets not in the package data: {shipped - covered}"
