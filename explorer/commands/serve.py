"""`tyre-explorer serve [TYRE.tir] [--road ROAD.rdf] [--data PATH] [--host 127.0.0.1]
[--port 8080]`.

Starts the browser explorer (explorer.app) on the given tyre — by default the manual's
SWIFT-Tyre example preset — and road (by default the 10 mm cleat preset, when present),
bound to 127.0.0.1 unless ``--host`` says otherwise. Runs until Ctrl-C.
"""

from __future__ import annotations

import argparse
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
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from explorer.app import ExplorerApp

    for path in (args.tyre, args.road, args.data):
        if path is not None and not Path(path).is_file():
            raise TyreFileError("no such file", file=str(path))
    if not 0 <= args.port <= 65535:
        raise TyreFileError(f"port {args.port} is not in 0–65535")
    app = ExplorerApp(args.tyre, args.road, host=args.host, port=args.port,
                      data_path=args.data)
    print(f"Delft-Tyre Explorer: open {app.url} in a browser (Ctrl-C stops)", flush=True)
    app.serve_forever()
    return 0
