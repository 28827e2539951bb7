"""`tyre-explorer`: one entry point, one module per subcommand in ``explorer.commands``.

Each command module exposes ``register(subparsers)``, which adds its parser and sets
``func`` (taking the parsed args, returning an exit code). Errors in user input arrive as
:class:`models.errors.TyreFileError` and are printed as ``FILE:LINE: message`` (exit 2).
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

from models.errors import TyreFileError

COMMANDS = ("check", "edit", "eval", "serve", "envelope", "swift", "transient", "data",
            "fit")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="tyre-explorer",
        description="Explore the Delft-Tyre models: MF-Tyre 5.2, MF-MCTyre 1.1, SWIFT-Tyre 1.0.",
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in COMMANDS:
        # every listed command must exist: a missing module is an ImportError, not a gap
        importlib.import_module(f"explorer.commands.{name}").register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except TyreFileError as err:
        print(err, file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
