"""`tyre-explorer check FILE...`: read `.tir` files and say what they hold.

One line per file: the model, how many parameters the file gives and how many take
defaults, the unit conversions applied, the notes on the model (an MF 6.x file is
evaluated only on request) and the warnings. A file that cannot be read
prints ``FILE:LINE: message`` and makes the exit status 2 (the other files are still
checked). ``--json`` prints the parsed file instead, for scripts: every parameter in SI
with its conversion, the tables, the model and all warnings. Numbers of keys the
parameter schema does not know are given as written, with ``"unit": null`` (their
dimension, so their unit, is unknown), and listed apart in ``unknown_parameters``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from typing import Any

from explorer.commands.common import add_command, add_lenient, add_model
from models import registry
from models.errors import TyreFileError
from models.param_checks import check_document
from models.tir import TirDocument, detect_model, read_tir
from models.tir.unit_names import QUANTITY_OF_UNIT_KEY, SI_NAMES, unit_factor

_SHOWN_ITEMS = 2  # notes and warnings written out in the one-line summary
_NOTE_LENGTH = 150  # a model note's length there (the MF 6.x note's point fits)

# A number of a key the parameter schema does not know (IP, BOTTOMING_RADIUS, ...): its
# dimension is unknown, so [UNITS] is not applied and the value is not SI.
UNKNOWN_UNIT = "unit unknown, value as written"


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_command(subparsers, "check",
                         "read .tir files and report model, parameters, units and warnings",
                         __doc__)
    parser.add_argument("files", nargs="+", metavar="FILE", help=".tir property file(s)")
    parser.add_argument("--json", action="store_true",
                        help="print the parsed file(s) as JSON (SI values) instead")
    add_model(parser, verb="read")
    add_lenient(parser)
    parser.add_argument("-v", "--verbose", action="store_true",
                        help="list every note and warning under each file's line")
    parser.set_defaults(func=run)


def unit_summary(doc: TirDocument) -> str:
    """"SI" or the file's non-SI units, e.g. "mm -> m, degree -> rad"."""
    converted = []
    for unit_key, quantity in QUANTITY_OF_UNIT_KEY.items():
        name = doc.unit_names.get(quantity)
        if name is None:
            continue
        if unit_factor(quantity, name) != 1 and doc.has(unit_key, "UNITS"):
            converted.append(f"{name} -> {SI_NAMES[quantity]}")
    return ", ".join(converted) + " (converted to SI)" if converted else "SI"


def defaults_model(model: str):
    """The schema tables whose defaults fill a file of ``model`` in (its registry spec's)."""
    return registry.get(model).tables


def all_warnings(doc: TirDocument, model: str) -> list[str]:
    defaults = doc.default_warnings(defaults_model(model))
    return [str(w) for w in doc.warnings] + [str(w) for w in defaults]


def summary_line(doc: TirDocument, model: str, notes: list[str]) -> str:
    """``FILE: model | parameters | units | notes | warnings``: the model notes in words
    (an MF 6.x file is evaluated only on request), the first warnings shortened."""
    missing = doc.missing_keys(defaults_model(model))
    warnings = all_warnings(doc, model)
    pressure = pressure_range(doc, model)
    made_up = registry.get(model).pressure_range_note(doc.numeric_params()) if pressure else None
    parts = [
        f"{doc.name}: {model}",
        f"{len(doc.numeric_params())} parameters, {len(missing)} from defaults",
        f"units {unit_summary(doc)}",
        *([pressure_text(*pressure) + (f" ({made_up})" if made_up else "")]
          if pressure else []),
    ]
    if notes:
        parts.append(_counted(notes, "note", [_shorten(n, _NOTE_LENGTH) for n in notes]))
    parts.append(_counted(warnings, "warning",
                          [_shorten(_strip_file(w, doc.name)) for w in warnings]))
    return " | ".join(parts)


def pressure_range(doc: TirDocument, model: str) -> tuple[float, float, float] | None:
    """(PRESMIN, PRESMAX, INFLPRES) in Pa for a model that takes pressure, else None."""
    spec = registry.get(model)
    return spec.pressure_range(doc.numeric_params()) if spec.takes_pressure else None


def pressure_text(lo: float, hi: float, default: float) -> str:
    """"pressure 200–400 kPa (INFLPRES 260 kPa)"."""
    return f"pressure {lo / 1e3:g}–{hi / 1e3:g} kPa (INFLPRES {default / 1e3:g} kPa)"


def _counted(items: list[str], what: str, shown: list[str]) -> str:
    """"2 notes: first; second ..." (the first _SHOWN_ITEMS of ``shown``), "0 warnings"."""
    text = f"{len(items)} {what}{'s' if len(items) != 1 else ''}"
    if shown:
        more = " ..." if len(shown) > _SHOWN_ITEMS else ""
        text += ": " + "; ".join(shown[:_SHOWN_ITEMS]) + more
    return text


def _shorten(text: str, limit: int = 100) -> str:
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _strip_file(warning: str, name: str) -> str:
    """``FILE:12: msg`` -> ``line 12: msg`` (the file is named at the start of the line)."""
    if warning.startswith(name + ":"):
        rest = warning[len(name) + 1 :]
        number, _, message = rest.partition(": ")
        if number.isdigit():
            return f"line {number}: {message}"
        return rest.lstrip()
    return warning


def as_json(doc: TirDocument, model: str, notes: list[str]) -> dict[str, Any]:
    sections = []
    for name in doc.sections():
        params = []
        for entry in doc.entries(name):
            item: dict[str, Any] = {
                "key": entry.key,
                "line": entry.line,
                "text": entry.raw,
                "value": entry.value,
                "known": entry.known,
            }
            if entry.is_number and not entry.known:
                # Not in the schema: no dimension, so no conversion; not an SI value.
                item["unit"] = None
                item["note"] = UNKNOWN_UNIT
            elif entry.is_number:
                conversion = entry.conversion
                item["unit"] = conversion.si_unit or "1"
                if conversion.file_unit and conversion.file_unit != conversion.si_unit:
                    item["file_unit"] = conversion.file_unit
                    item["factor"] = float(conversion.factor)
            params.append(item)
        section: dict[str, Any] = {"name": name, "parameters": params}
        table = doc.table(name)
        if table is not None:
            section["table"] = {
                "line": table.line,
                "columns": list(table.columns),
                "rows": [list(r) for r in table.rows],
            }
        sections.append(section)
    numbers = doc.numeric_params()
    known = {key: entry.known for key in numbers if (entry := doc.entry(key)) is not None}
    pressure = pressure_range(doc, model)
    effective = _effective_coefficients(doc, numbers)
    return {
        "file": doc.name,
        "model": str(model),
        **({"pressure_range": {"min": pressure[0], "max": pressure[1],
                               "default": pressure[2], "unit": "Pa"}} if pressure else {}),
        "notes": notes,
        "units": doc.units,
        "parameters": {k: v for k, v in numbers.items() if known[k]},
        "unknown_parameters": {k: v for k, v in numbers.items() if not known[k]},
        "defaults": {s.key: s.default for s in doc.missing_keys(defaults_model(model))},
        **({"effective": effective} if effective else {}),
        "sections": sections,
        "warnings": all_warnings(doc, model),
    }


def _effective_coefficients(doc: TirDocument, numbers: dict) -> dict[str, Any]:
    """Coefficients a model uses in place of the file's value, beside it: SWIFT's speed term
    of (220), Q_V2/Ω0 for a SWIFT-Tyre 1.0 file (models.swift.effective_q_v2)."""
    if "Q_V2" not in numbers:
        return {}
    from models.swift.parameters import SPEED_TERM_READING, effective_q_v2

    try:
        value = effective_q_v2(doc)
    except TyreFileError:  # no radius or reference speed: nothing to say
        return {}
    return {"Q_V2": {"file": numbers["Q_V2"], "effective": value,
                     "reading": SPEED_TERM_READING}}


def run(args: argparse.Namespace) -> int:
    status = 0
    documents = []
    for path in args.files:
        try:
            doc = read_tir(path)
        except TyreFileError as err:
            print(err, file=sys.stderr)
            status = 2
            continue
        model, notes = detect_model(doc)
        if args.model is not None and args.model != model:
            notes = [*notes, f"read as {args.model} (--model); detected {model}"]
            model = args.model
        try:  # the parameter-set checks of load_tyre (models.param_checks)
            notes += check_document(doc, model, strict=not args.lenient,
                                    asked=args.model is not None, notes=notes)
        except TyreFileError as err:
            print(err, file=sys.stderr)
            status = 2
            continue
        if args.json:
            documents.append(as_json(doc, model, notes))
            continue
        print(summary_line(doc, model, notes))
        if args.verbose:
            for note in notes:
                print(f"    note: {note}")
            for warning in all_warnings(doc, model):
                print(f"    warning: {_strip_file(warning, doc.name)}")
    if args.json and documents:
        payload: object = documents[0] if len(args.files) == 1 else documents
        try:
            json.dump(payload, sys.stdout, indent=2, ensure_ascii=False)
            sys.stdout.write("\n")
            sys.stdout.flush()
        except BrokenPipeError:  # piped into `head`: stop quietly (Python docs' recipe)
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    return status
