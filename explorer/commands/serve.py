"""`tyre-explorer serve [TYRE.tir] [--road ROAD.rdf] [--data PATH] [--host 127.0.0.1]
[--port 8080] [--token]`.

Starts the browser explorer (explorer.app) on the given tyre — by default the manual's
SWIFT-Tyre example preset — and road (by default the 10 mm cleat preset, when present),
bound to 127.0.0.1 unless ``--host`` says otherwise. Runs until Ctrl-C.

It accepts requests only for the address it was started on (a page of another site or
another host name is refused). With a host that is not loopback it needs a per-launch
token: open the printed address (…/?token=…) once; the browser keeps it as a cookie.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from models.errors import TyreFileError


def register(subparsers) -> None:
    from explorer.app import DEFAULT_TYRE

    parser = subparsers.add_parser(
        "serve",
        help="start the browser explorer (viser) on a tyre",
        description=__doc__.split("\n\n", 1)[1],
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("tyre", nargs="?", default=str(DEFAULT_TYRE),
                        help=f"the .tir file (default: {Path(DEFAULT_TYRE).name})")
    parser.add_argument("--road", default=None,
                        help="a .rdf road for the SWIFT view (default: the 10 mm cleat)")
    parser.add_argument("--host", default="127.0.0.1",
                        help="interface to bind (default 127.0.0.1; 0.0.0.0 for all)")
    parser.add_argument("--data", default=None, metavar="PATH",
                        help="measured data (.tdx, .csv, .mat) for the Data tab, any size")
    parser.add_argument("--port", type=int, default=8080,
                        help="port (default 8080; a busy port moves to the next free one)")
    parser.add_argument("--token", action=argparse.BooleanOptionalAction, default=None,
                        help="require a per-launch token (default: on unless the host is "
                             "loopback; --token turns it on for 127.0.0.1 too)")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from explorer.app import ExplorerApp
    from explorer.server_guard import is_loopback, is_wildcard

    for path in (args.tyre, args.road, args.data):
        if path is not None and not Path(path).is_file():
            raise TyreFileError("no such file", file=str(path))
    if not 0 <= args.port <= 65535:
        raise TyreFileError(f"port {args.port} is not in 0–65535")
    if args.token is False and not is_loopback(args.host):
        print(f"warning: --no-token with --host {args.host}: anyone who can reach this "
              "machine can use the explorer and download the loaded tyre", file=sys.stderr)
    app = ExplorerApp(args.tyre, args.road, host=args.host, port=args.port,
                      data_path=args.data, token=args.token)
    if is_wildcard(args.host):
        print(f"warning: --host {args.host!r} makes the explorer reachable from the network "
              "(every interface of this machine); it requires the token in the address below",
              file=sys.stderr, flush=True)
    print(f"Delft-Tyre Explorer: open {app.url} in a browser (Ctrl-C stops)", flush=True)
    if is_wildcard(args.host):
        import socket

        print(f"  from another machine: http://{socket.gethostname()}:{app.port}/"
              + (f"?token={app.token}" if app.token else ""), flush=True)
    app.serve_forever()
    return 0
