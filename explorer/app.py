"""The explorer's viser server: one :class:`~explorer.view.TabView` and Session per tab.

``ExplorerApp(tyre_path, road_path=None, host="127.0.0.1", port=8080)`` loads the tyre
once (a bad file fails here, before any server starts), starts viser bound to ``host``
(viser's own default would be every interface) behind :mod:`explorer.server_guard`
(requests from elsewhere refused; a per-launch token, on by default for a host that is
not loopback) and builds each browser tab's GUI in ``on_client_connect`` on
``client.gui``, so tabs never share state.

The presets are package data: ``explorer/presets/`` of an installed wheel (setup.py maps
the repository's ``presets/`` there), else ``presets/`` of the source tree.
"""

from __future__ import annotations

import logging
import sys
import threading
import time
from pathlib import Path

from explorer.panels.persistence import TabStore
from explorer.server_data import ServerData
from explorer.server_guard import Access, guarded_server, is_loopback, new_token
from explorer.session import Session, check_model, read_tyre
from explorer.view import TabView, Timings

log = logging.getLogger(__name__)

ROOT = Path(__file__).resolve().parents[1]


def _presets_root() -> Path:
    installed = Path(__file__).resolve().parent / "presets"  # a wheel's package data
    return installed if installed.is_dir() else ROOT / "presets"  # the repository's


PRESETS = _presets_root()
PRESET_TYRES = PRESETS / "tyres"
PRESET_ROADS = PRESETS / "roads"
DEFAULT_TYRE = PRESET_TYRES / "swift_205_60R15_manual.tir"
DEFAULT_ROAD = PRESET_ROADS / "cleat_10x50mm.rdf"

# Redraws run on viser's event-loop thread (explorer.view); a callback busy in the thread
# pool (an upload being read, a model switch) holds the GIL meanwhile, and with CPython's
# default 5 ms switch interval the loop's wait alone would exceed the 5 ms budget of a
# redraw, so the explorer's process switches threads every 0.5 ms.
GIL_SWITCH_INTERVAL = 5e-4


def _files(folder: Path, pattern: str) -> dict[str, Path]:
    return {p.name: p for p in sorted(folder.glob(pattern))} if folder.is_dir() else {}


class ExplorerApp:
    """A running explorer: the viser server, the tyre and road it starts with, the tabs."""

    def __init__(
        self,
        tyre_path: str | Path = DEFAULT_TYRE,
        road_path: str | Path | None = None,
        *,
        host: str = "127.0.0.1",
        port: int = 8080,
        verbose: bool = True,
        token: bool | str | None = None,
        data_path: str | Path | None = None,
    ) -> None:
        """``token``: None (default) — a new token when ``host`` is not loopback; True — a
        new token anyway; False — none; a string — that token."""
        from models.rdf import read_rdf

        tyre_path = Path(tyre_path)
        self.tyre = read_tyre(tyre_path, tyre_path.name, None)  # TyreFileError if bad
        check_model(self.tyre)
        if road_path is None and DEFAULT_ROAD.is_file():
            road_path = DEFAULT_ROAD
        self.road = read_rdf(Path(road_path)) if road_path is not None else None
        # Measured data given to `serve --data`: read in the background once the server
        # runs, with progress in every Data tab and the terminal (explorer.server_data).
        self.data: ServerData | None = None
        if data_path is not None:
            self.data = (ServerData(Path(data_path)) if verbose
                         else ServerData(Path(data_path), echo=None))
        self.presets = _files(PRESET_TYRES, "*.tir")
        if tyre_path.name not in self.presets:
            self.presets = {tyre_path.name: tyre_path, **self.presets}
        self.roads = _files(PRESET_ROADS, "*.rdf")
        if road_path is not None and Path(road_path).name not in self.roads:
            self.roads = {Path(road_path).name: Path(road_path), **self.roads}
        sys.setswitchinterval(GIL_SWITCH_INTERVAL)
        self.timings = Timings()
        self.store = TabStore()  # what a reloaded tab gets back (explorer.panels.persistence)
        self.views: dict[int, TabView] = {}
        self._lock = threading.Lock()
        if token is None:
            token = not is_loopback(host)
        self.token = new_token() if token is True else (token or None)
        self.server, self.guard = guarded_server(Access(host, self.token), host=host,
                                                 port=port, verbose=verbose)
        self.server.on_client_connect(self._on_connect)
        self.server.on_client_disconnect(self._on_disconnect)
        if self.data is not None:
            self.data.start()

    @property
    def port(self) -> int:
        return self.server.get_port()

    @property
    def url(self) -> str:
        """The address to open (with the token, when there is one)."""
        host = self.server.get_host()
        host = "127.0.0.1" if host in ("0.0.0.0", "::", "") else host
        host = f"[{host}]" if ":" in host else host
        return f"http://{host}:{self.port}/" + (f"?token={self.token}" if self.token else "")

    def _on_connect(self, client) -> None:
        try:
            session = Session(self.tyre, road=self.road)
            view = TabView(client, session, presets=self.presets, roads=self.roads,
                           timings=self.timings, loop=self.server.get_event_loop(),
                           store=self.store, data=self.data)
        except Exception as err:  # never a traceback from a connecting tab
            log.error("building the GUI of tab %s failed: %s: %s", client.client_id,
                      type(err).__name__, err)
            return
        with self._lock:
            self.views[client.client_id] = view

    def _on_disconnect(self, client) -> None:
        with self._lock:
            view = self.views.pop(client.client_id, None)
        if view is not None:
            view.close()

    def wait_for_tab(self, timeout: float = 10.0) -> TabView:
        """The first tab's view, once built (for tests and the benchmark)."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            with self._lock:
                if self.views:
                    return next(iter(self.views.values()))
            time.sleep(0.02)
        raise TimeoutError("no browser tab connected")

    def serve_forever(self) -> None:
        try:
            while True:
                time.sleep(3600)
        finally:
            self.stop()

    def stop(self) -> None:
        self.server.stop()
