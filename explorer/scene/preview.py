"""Stand-alone SWIFT 3-D view for development: ``python -m explorer.scene.preview``.

Serves only the "SWIFT 3-D" panel (the full explorer is ``tyre-explorer serve``)::

    python -m explorer.scene.preview [TYRE.tir] [--road ROAD.rdf] [--port 8081]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import viser

from explorer.app import DEFAULT_TYRE
from explorer.scene.panel import SwiftPanel
from explorer.server_guard import Access, guarded_server, is_loopback, new_token


def main(argv: list[str] | None = None) -> int:
    from explorer.session import Session
    from models.rdf import read_rdf

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tyre", nargs="?", default=str(DEFAULT_TYRE))
    parser.add_argument("--road", help="a .rdf road file (default: a synthetic cleat)")
    parser.add_argument("--host", default="127.0.0.1")
    parser.add_argument("--port", type=int, default=8081)
    args = parser.parse_args(argv)

    road = read_rdf(Path(args.road)) if args.road else None
    session = Session.from_file(args.tyre, road=road)
    token = None if is_loopback(args.host) else new_token()
    server, _guard = guarded_server(Access(args.host, token), host=args.host, port=args.port,
                                    label="SWIFT 3-D preview")
    if token:
        print(f"open http://127.0.0.1:{server.get_port()}/?token={token}", flush=True)
    panels: dict[int, SwiftPanel] = {}

    @server.on_client_connect
    def _(client: viser.ClientHandle) -> None:
        with client.gui.add_tab_group().add_tab("SWIFT 3-D"):
            panels[client.client_id] = SwiftPanel(client, session)

    @server.on_client_disconnect
    def _(client: viser.ClientHandle) -> None:
        panel = panels.pop(client.client_id, None)
        if panel is not None:
            panel.close()

    try:
        while True:
            time.sleep(3600)
    except KeyboardInterrupt:
        server.stop()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
