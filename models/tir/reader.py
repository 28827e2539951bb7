"""Read `.tir` text into a :class:`TirDocument`: sections, keys, [UNITS] to SI, tables.

Reading rules, for real files of many origins (see tests/test_tir_read.py):

* A repeated section continues the earlier one; a repeated key (or table) in a section is
  read, the last one wins, and a warning says so.
* Keys are scoped by section: in [UNITS], MASS is a unit name; elsewhere a key's meaning
  (dimension, numeric or text) comes from the parameter schema for that section, or for
  the key in another section when a file puts it in the wrong place (a key the schema
  does not know is kept as written: a number if it reads as one, else text).
* A numeric parameter whose value is empty or a word (``MASS = kg`` in [INERTIA]) is read
  as missing, with a warning: the schema default is used, the file still loads.
* A ``KEY = value`` or table row before any [SECTION] means the file is not a TNO
  property file: an error, as for any line that is none of the known kinds.
"""

from __future__ import annotations

import functools
import os
from collections.abc import Iterable
from pathlib import Path

from models import schema
from models.errors import TyreFileError
from models.tir.document import (
    Entry,
    Table,
    TirDocument,
    TirWarning,
    Value,
    register_operations,
    split_key,
)
from models.tir.lexer import Kind, Line, lex
from models.tir.numbers import is_number, to_si
from models.tir.unit_names import (
    IDENTITY,
    QUANTITY_OF_UNIT_KEY,
    Conversion,
    conversion_for,
    known_names,
    unit_factor,
)
from models.units import DIMENSIONLESS, FORCE, LENGTH, Dimension

# Column names of `{...}` table headers with a physical dimension. [SHAPE] columns
# (radial, width) are ratios to the free radius and the width: dimensionless.
TABLE_COLUMN_DIMENSIONS: dict[str, Dimension] = {
    "pen": LENGTH,
    "penetration": LENGTH,
    "deflection": LENGTH,
    "fz": FORCE,
    "force": FORCE,
    "radial": DIMENSIONLESS,
    "width": DIMENSIONLESS,
}

MISSPELT_KEYS = {"FITITYP": "FITTYP"}  # the manual's own example writes FITITYP


def read_tir(path_or_text: str | bytes | os.PathLike[str], *, name: str | None = None
             ) -> TirDocument:
    """Read a `.tir` file from a path, its bytes, or its text.

    A ``str`` is text when it holds a newline or ``=``, otherwise a path. Raises
    :class:`TyreFileError` (naming file, line and key) for anything that is not a readable
    property file.
    """
    data: bytes | None = None
    if isinstance(path_or_text, bytes | bytearray):
        data = bytes(path_or_text)
    elif isinstance(path_or_text, os.PathLike) or (
        isinstance(path_or_text, str) and "\n" not in path_or_text and "=" not in path_or_text
    ):
        path = Path(path_or_text)
        name = name or path.name
        try:
            data = path.read_bytes()
        except OSError as err:
            raise TyreFileError(f"cannot read the file: {err.strerror}", file=name) from None
    else:
        return parse_text(str(path_or_text), name=name or "<input>", encoding="utf-8",
                          keep_bytes=False)
    text, encoding = decode(data)
    return parse_text(text, name=name or "<input>", encoding=encoding, original=data)


def decode(data: bytes) -> tuple[str, str]:
    """Text and the encoding that gives the same bytes back (UTF-8, else Latin-1)."""
    if data.startswith(b"\xef\xbb\xbf"):
        try:
            return data.decode("utf-8-sig"), "utf-8-sig"
        except UnicodeDecodeError:
            pass
    try:
        return data.decode("utf-8"), "utf-8"
    except UnicodeDecodeError:
        return data.decode("latin-1"), "latin-1"


def parse_text(text: str, *, name: str, encoding: str = "utf-8",
               original: bytes | None = None, keep_bytes: bool = True) -> TirDocument:
    lines = lex(text, name)
    return _Builder(name, lines).build(encoding, original if keep_bytes else None)


def reread_key_line(doc: TirDocument, section: str, line: Line
                    ) -> tuple[Entry, list[TirWarning]]:
    """The entry that reading ``line`` (a key line of ``section``, not [UNITS]) in ``doc``
    gives, and the warnings reading it raises: the writer's in-place edits re-read only
    the edited lines, with exactly the rules of a whole read."""
    builder = _Builder(doc.name, [])
    builder.unit_names = doc.unit_names
    return builder.make_entry(section, line), builder.warnings


# --- the schema's view of a key ----------------------------------------------------------

@functools.lru_cache(maxsize=4096)
def spec_for(section: str, key: str) -> schema.ParamSpec | None:
    """The schema's entry for ``key`` in ``section`` (or elsewhere, but never [UNITS]).
    Upper-case arguments; cached, the schema being fixed."""
    if section == "UNITS":
        return None
    spec = schema.find(key, section) if section else None
    if spec is None:
        spec = schema.find(key)
        if spec is not None and spec.section == "UNITS":
            return None
    return spec


def expects_number(spec: schema.ParamSpec | None) -> bool:
    """Whether the schema's key holds a number (``value_type`` "number"; FITTYP and FZMAX
    too, which have no default)."""
    return spec is not None and spec.value_type == "number"


def expects_text(spec: schema.ParamSpec | None) -> bool:
    """Whether the schema's key holds text (``value_type`` "text": PROPERTY_FILE_FORMAT,
    TYPE, TYRESIDE, FILE_TYPE, …): its value is text even where it reads as a number."""
    return spec is not None and spec.value_type == "text"


class _Builder:
    """One pass over the lexed lines, after [UNITS] has been read."""

    def __init__(self, name: str, lines: list[Line]) -> None:
        self.name = name
        self.lines = lines
        self.warnings: list[TirWarning] = []
        self.unit_names: dict[str, str] = {}
        self._conversions: dict[Dimension, Conversion] = {}

    def warn(self, message: str, line: int | None = None, section: str | None = None,
             key: str | None = None) -> None:
        self.warnings.append(TirWarning(message, line, section, key, self.name))

    def error(self, message: str, line: int | None = None, section: str | None = None,
              key: str | None = None) -> TyreFileError:
        return TyreFileError(message, file=self.name, line=line, section=section, key=key)

    # -- [UNITS] --------------------------------------------------------------------------
    def read_units(self) -> tuple[dict[str, str], dict[str, str]]:
        units: dict[str, str] = {}
        names: dict[str, str] = {}
        section = None
        seen_units = False
        for line in self.lines:
            if line.kind is Kind.SECTION:
                section = line.name
                seen_units = seen_units or section == "UNITS"
            elif line.kind is Kind.KEY and section == "UNITS":
                value = line.value_text.strip()
                units[line.name] = value
                quantity = QUANTITY_OF_UNIT_KEY.get(line.name)
                if quantity is None:
                    continue  # e.g. PRESSURE: kept as written, no parameter uses it
                if not value:
                    self.warn("empty unit name: SI assumed", line.number, "UNITS", line.name)
                    names.pop(quantity, None)
                    continue
                try:
                    unit_factor(quantity, value)
                except KeyError:
                    raise self.error(
                        f"unknown {quantity} unit {value!r} (known: "
                        f"{', '.join(known_names(quantity))})",
                        line.number, "UNITS", line.name,
                    ) from None
                names[quantity] = value
        if not seen_units and any(line.kind is Kind.SECTION for line in self.lines):
            self.warn("no [UNITS] section: SI units (meter, newton, radian, kg, second) "
                      "assumed")
        return units, names

    # -- everything -----------------------------------------------------------------------
    def build(self, encoding: str, original: bytes | None) -> TirDocument:
        units, unit_names = self.read_units()
        self.unit_names = unit_names
        sections: list[str] = []
        first_line: dict[str, int] = {}
        entries: dict[str, dict[str, Entry]] = {}
        tables: dict[str, Table] = {}
        section: str | None = None
        header: Line | None = None  # the current table's header line
        rows: list[Line] = []
        block_start = 0  # line number of the current section header

        def close_table() -> None:
            nonlocal header, rows
            if section is not None and (header is not None or rows):
                table = self.make_table(section, header, rows)
                if section in tables and tables[section].line > block_start:
                    self.warn(f"a second table in this section (the first at line "
                              f"{tables[section].line}): the last one is used",
                              table.line, section)
                tables[section] = table
            header, rows = None, []

        for line in self.lines:
            kind = line.kind
            if kind is Kind.BLANK or kind is Kind.COMMENT:
                if line.name == "\\":
                    self.warn("a backslash before the comment character (as in the "
                              "manual's text of its example): read as a comment",
                              line.number)
                continue
            if kind is Kind.SECTION:
                close_table()
                section = line.name
                block_start = line.number
                if section in first_line:
                    self.warn(f"section repeated (first at line {first_line[section]}): "
                              "read as a continuation; where both give a key or a table, "
                              "the last one wins", line.number, section)
                else:
                    first_line[section] = line.number
                    sections.append(section)
                    entries[section] = {}
                continue
            if section is None:
                what = f"{line.name} = ..." if kind is Kind.KEY else "a table row"
                raise self.error(
                    f"{what} before any [SECTION] header: not a TNO tyre property file",
                    line.number, key=line.name or None,
                )
            if kind is Kind.KEY:
                if header is not None or rows:
                    close_table()
                entry = self.make_entry(section, line)
                previous = entries[section].get(entry.key)
                if previous is not None:
                    self.warn(f"key repeated (first at line {previous.line}): the last "
                              "value is used", line.number, section, entry.key)
                entries[section][entry.key] = entry
            elif kind is Kind.TABLE_HEADER:
                close_table()
                header = line
            else:
                rows.append(line)
        close_table()
        if not sections:
            raise self.error("no [SECTION] in the file: not a TNO tyre property file")
        return TirDocument(
            name=self.name,
            lines=tuple(self.lines),
            warnings=self.warnings,
            units=units,
            unit_names=unit_names,
            _sections=tuple(sections),
            _entries=entries,
            _flat=flatten(entries),
            _tables=tables,
            _encoding=encoding,
            _bytes=original,
        )

    def make_entry(self, section: str, line: Line) -> Entry:
        key, raw, text = line.name, line.raw_value, line.value_text
        if line.trailing:
            self.warn(f"text after the value ignored: {line.trailing[:30]!r}", line.number,
                      section, key)
        if key in MISSPELT_KEYS and section != "UNITS":
            self.warn(f"{key} is the manual's misspelling of {MISSPELT_KEYS[key]}: read as "
                      f"{MISSPELT_KEYS[key]}", line.number, section, key)
        if section == "UNITS":
            return Entry(section, key, raw, line.number, text, IDENTITY, True)
        spec = spec_for(section, key)
        numeric = expects_number(spec)
        value: Value
        unread = False
        conversion = IDENTITY
        if spec is not None and numeric:
            conversion = self.conversion(spec.dimension)
        if not raw:
            value = None
            if spec is not None:
                self.warn(f"empty value{_default_note(spec)}", line.number, section, key)
        elif line.quote:
            value = text
            if numeric and is_number(text.strip()):
                value = self.number(text.strip(), conversion, line, section)
                self.warn("a number in quotes: read as the number", line.number, section,
                          key)
            elif numeric:
                value, unread = None, True
                self.warn(f"{raw} is not a number{_default_note(spec)}", line.number,
                          section, key)
        elif is_number(raw) and not expects_text(spec):
            value = self.number(raw, conversion, line, section)
        elif numeric:
            value, unread = None, True
            self.warn(f"{raw!r} is not a number{not_a_number_hint(raw)}"
                      f"{_default_note(spec)}", line.number, section, key)
        else:
            value = raw  # an unquoted word (TYRESIDE = LEFT), or text written unquoted
        return Entry(section, key, raw, line.number, value, conversion, spec is not None,
                     unread, line.trailing)

    def conversion(self, dimension: Dimension) -> Conversion:
        found = self._conversions.get(dimension)
        if found is None:
            found = self._conversions[dimension] = conversion_for(dimension, self.unit_names)
        return found

    def number(self, text: str, conversion: Conversion, line: Line, section: str) -> float:
        try:
            return to_si(text, conversion.factor)
        except OverflowError:
            raise self.error(f"number {text[:30]!r} is out of range", line.number, section,
                             line.name) from None

    def make_table(self, section: str, header: Line | None, rows: list[Line]) -> Table:
        columns = header.cells if header is not None else ()
        width = max((len(r.cells) for r in rows), default=len(columns))
        names = [c.lower() for c in columns] + [""] * max(0, width - len(columns))
        conversions = tuple(
            self.conversion(TABLE_COLUMN_DIMENSIONS.get(n, DIMENSIONLESS)) for n in names
        )
        values = []
        for row in rows:
            if len(row.cells) != width:
                self.warn(f"table row has {len(row.cells)} numbers, others {width}",
                          row.number, section)
            values.append(tuple(
                self.number(cell, conversions[i], row, section)
                for i, cell in enumerate(row.cells)
            ))
        line = header.number if header is not None else rows[0].number
        return Table(section, columns, tuple(values), line, conversions)


def not_a_number_hint(raw: str) -> str:
    """Why a value that looks numeric is not read as one (a .tir number is ASCII digits,
    a point, an e/E/d/D exponent)."""
    low = raw.lower().lstrip("+-")
    if "," in raw and is_number(raw.replace(",", ".", 1)):
        return " (a decimal comma? a .tir number has a point)"
    if low in ("nan", "inf", "infinity"):
        return " (only finite numbers are read)"
    if low.startswith("0x"):
        return " (hexadecimal is not read)"
    if "_" in raw and is_number(raw.replace("_", "")):
        return " (digit separators are not read)"
    if raw.count(".") > 1:
        return " (more than one decimal point)"
    return ""


def _default_note(spec: schema.ParamSpec | None) -> str:
    if spec is None:
        return ""
    if spec.default is None:
        return "; the schema has no default for it"
    return f"; the default ({spec.default!r}) is used"


def flatten(entries: dict[str, dict[str, Entry]]) -> dict[str, Entry]:
    """KEY -> entry over all sections but [UNITS]. A key in several sections resolves to
    the one in the schema's section for it, else the last one in the file."""
    flat: dict[str, Entry] = {}
    at_home: set[str] = set()
    for section, section_entries in entries.items():
        if section == "UNITS":
            continue
        for key, entry in section_entries.items():
            home = (section, key) in schema.PARAMETERS
            if key in at_home and not home:
                continue
            if home:
                at_home.add(key)
            flat[key] = entry
    return flat


# --- defaults and conversions for keys the file may lack -----------------------------------

def missing_specs(doc: TirDocument, model: object) -> list[schema.ParamSpec]:
    """The keys ``model``'s equations read (schema.needed: with their defaults for that
    model) that ``doc`` lacks or leaves without a usable value."""
    missing = []
    for spec in schema.needed(model):  # type: ignore[arg-type]
        entry = doc.entry(spec.key)
        if entry is None or entry.value is None:
            missing.append(spec)
    return missing


def default_warnings(doc: TirDocument, model: object) -> list[TirWarning]:
    by_section: dict[str, list[schema.ParamSpec]] = {}
    for spec in missing_specs(doc, model):
        by_section.setdefault(spec.section, []).append(spec)
    warnings = []
    for section, specs in by_section.items():
        absent = "section absent" if section not in doc.sections() else "missing"
        keys = _key_list(f"{s.key}={s.default!r}" if s.default is not None else s.key
                         for s in specs)
        warnings.append(TirWarning(f"{absent}: {len(specs)} key(s) take their defaults: "
                                   f"{keys}", None, section, None, doc.name))
    return warnings


def _key_list(items: Iterable[str], limit: int = 12) -> str:
    items = list(items)
    shown = ", ".join(items[:limit])
    return shown + (f", ... (+{len(items) - limit})" if len(items) > limit else "")


def conversion_of(doc: TirDocument, key: str, section: str | None = None) -> Conversion:
    section, key = split_key(key, section)
    entry = doc.entry(key, section)
    if entry is not None and entry.is_number:
        return entry.conversion
    spec = spec_for(section or (entry.section if entry else ""), key)
    if spec is None and section is not None:
        spec = spec_for("", key)
    if spec is not None and expects_number(spec):
        return conversion_for(spec.dimension, doc.unit_names)
    return IDENTITY


register_operations(missing_specs=missing_specs, default_warnings=default_warnings,
                    conversion_of=conversion_of, parse_text=parse_text)
