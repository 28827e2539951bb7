"""`tyre-explorer edit FILE KEY=VALUE... --output OUT`: set parameters of a `.tir` file.

Values are in the file's own units (as its [UNITS] section says); keys are
case-insensitive and may be qualified as SECTION.KEY. Only the edited values' text
changes; a known key the file lacks is added to its section. A value for a text key
(PROPERTY_FILE_FORMAT, TYPE, TYRESIDE, a [UNITS] name) is written as text, quoted as
the file quotes it, even when it looks like a number. A key neither in the file nor in
the parameter schema, or a word for a numeric key, is an error (exit 2). With no
KEY=VALUE the file is written out unchanged.
"""

from __future__ import annotations

import argparse
import sys

from explorer.commands.common import add_command, add_force, check_output
from models.errors import TyreFileError
from models.files import atomic_write
from models.tir import TirDocument, read_tir
from models.tir.document import split_key
from models.tir.numbers import is_number, to_si
from models.tir.reader import expects_number, expects_text, spec_for


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_command(
        subparsers, "edit",
        "set parameters of a .tir file (values in the file's units), keeping the rest", __doc__)
    parser.add_argument("file", metavar="FILE", help=".tir property file to read")
    parser.add_argument("assignments", nargs="*", metavar="KEY=VALUE",
                        help="e.g. LMUY=0.9 or VERTICAL.FNOMIN=4500 (file units)")
    parser.add_argument("-o", "--output", required=True, metavar="OUT",
                        help="where to write the edited file ('-' for standard output)")
    add_force(parser)
    parser.set_defaults(func=run)


def parse_assignment(doc: TirDocument, text: str) -> tuple[str, float | str]:
    """``KEY=VALUE`` (file units) -> (``KEY`` or ``SECTION.KEY``, SI value or text)."""
    name, sep, raw = text.partition("=")
    if not sep or not name.strip():
        raise TyreFileError(f"expected KEY=VALUE, got {text!r}", file=doc.name)
    section, key = split_key(name)
    qualified = f"{section}.{key}" if section else key
    raw = raw.strip()
    entry = doc.entry(key, section)
    spec = spec_for(section or (entry.section if entry else ""), key)
    if entry is None and spec is None:
        where = f" in [{section}]" if section else ""
        raise TyreFileError(
            f"unknown parameter{where}: neither in the file nor in the parameter schema",
            file=doc.name, section=section, key=key,
        )
    # Text stays text: a text parameter of the schema (PROPERTY_FILE_FORMAT=61 writes
    # '61', quoted as the file quotes it), a [UNITS] name, or a key the schema does not
    # know whose value in the file is text.
    text_key = expects_text(spec) or (entry is not None and (
        entry.section == "UNITS" or (spec is None and isinstance(entry.value, str))))
    numeric = not text_key and (
        expects_number(spec)
        or (entry is not None and entry.is_number)
        or is_number(raw)
    )
    if not numeric:
        if len(raw) >= 2 and raw[0] == raw[-1] and raw[0] in "'\"":
            raw = raw[1:-1]
        return qualified, raw
    if not is_number(raw):
        raise TyreFileError(f"not a number: {raw!r} (this parameter is numeric)",
                            file=doc.name, section=section or (spec.section if spec else None),
                            key=key)
    try:
        value = to_si(raw, doc.conversion(key, section).factor)
    except OverflowError:
        raise TyreFileError(f"number {raw!r} is out of range", file=doc.name,
                            section=section, key=key) from None
    return qualified, value


def run(args: argparse.Namespace) -> int:
    check_output(args.output, [args.file], args.force)
    doc = read_tir(args.file)
    edits: dict[str, float | str] = {}
    for assignment in args.assignments:
        key, value = parse_assignment(doc, assignment)
        edits[key] = value
    edited = doc.with_values(edits)
    data = edited.to_bytes()
    if args.output == "-":
        sys.stdout.buffer.write(data)
        sys.stdout.flush()
    else:
        try:
            atomic_write(args.output, data)  # the old file stays until the new one is whole
        except OSError as err:
            raise TyreFileError(f"cannot write: {err.strerror}", file=args.output) from None
    # said once the file is written, never before
    report = sys.stderr if args.output == "-" else sys.stdout
    for key in edits:
        section, bare = split_key(key)
        before, after = doc.entry(bare, section), edited.entry(bare, section)
        old = before.raw if before is not None else "(absent)"
        new = after.raw if after is not None else "?"
        where = after.section if after is not None else section
        print(f"[{where}] {bare}: {old or '(empty)'} -> {new}", file=report)
    return 0
