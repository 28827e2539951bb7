"""A parsed `.tir` file: its values in SI, and every byte needed to write it back.

:class:`TirDocument` is immutable. It keeps the file's lines exactly as read (so an
unedited document writes back byte-identical) next to the parsed view: sections in file
order, the effective entry of every key (a repeated key or section: the last one wins),
tables, and the warnings found while reading. Values of parameters whose dimension the
schema knows are in SI; :attr:`Entry.conversion` says how they were converted.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from models.tir.lexer import Line
from models.tir.unit_names import IDENTITY, Conversion

Value = float | str | None

# The reader's and the writer's functions behind the document's thin methods
# (missing_keys, default_warnings, conversion, with_values). They take the document; each
# module registers its own when imported (models/tir/__init__.py imports both), so this
# module imports neither of them and the three form no import cycle.
_OPERATIONS: dict[str, Callable[..., Any]] = {}


def register_operations(**functions: Callable[..., Any]) -> None:
    _OPERATIONS.update(functions)


@dataclass(frozen=True, slots=True)
class TirWarning:
    """Something odd but readable in a file; ``str()`` is ``FILE:LINE: [SECTION] KEY: message``."""

    message: str
    line: int | None = None
    section: str | None = None
    key: str | None = None
    file: str = "<input>"

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}" if self.line is not None else self.file
        if self.section and self.key:
            return f"{where}: [{self.section}] {self.key}: {self.message}"
        if self.key:
            return f"{where}: {self.key}: {self.message}"
        if self.section:
            return f"{where}: [{self.section}]: {self.message}"
        return f"{where}: {self.message}"


@dataclass(frozen=True, slots=True)
class Entry:
    """One effective ``KEY = value`` of a file.

    ``raw`` is the value text as written (quotes included, "" when empty); ``value`` is the
    number in SI, the text of a string, or None when empty or unusable (a word where the
    schema expects a number). ``conversion`` is how the file's number became SI.
    """

    section: str
    key: str
    raw: str
    line: int
    value: Value
    conversion: Conversion = IDENTITY
    known: bool = False  # the parameter schema knows this key (in this or another section)
    # A non-empty value the schema wants a number for that does not read as one ("1,3",
    # "nan", "0x10", "four"): ``value`` is None; models.param_checks refuses it where the
    # model uses the key (an empty value is not unread: it is absent, as the reader says).
    unread: bool = False
    trailing: str = ""  # text after the value, not a comment ("PDY1 = 1.3 1.4"), ignored

    @property
    def factor(self) -> float:
        """File units -> SI factor (1.0 for dimensionless numbers and strings)."""
        return float(self.conversion.factor)

    @property
    def is_number(self) -> bool:
        return isinstance(self.value, float)


@dataclass(frozen=True, slots=True)
class Table:
    """A table of numbers in a section ([SHAPE], load curves), rows in SI."""

    section: str
    columns: tuple[str, ...]  # from the {a b} header; () when the table has none
    rows: tuple[tuple[float, ...], ...]
    line: int  # the header's (or first row's) line
    conversions: tuple[Conversion, ...] = ()  # per column; () = all as written


@dataclass(frozen=True, slots=True, eq=False)
class TirDocument:
    """A `.tir` file as read. Build it with :func:`models.tir.read_tir`."""

    name: str
    lines: tuple[Line, ...] = field(repr=False)
    warnings: list[TirWarning] = field(repr=False)
    units: dict[str, str]  # [UNITS] as written (quotes removed), e.g. {"LENGTH": "mm"}
    unit_names: dict[str, str] = field(repr=False)  # quantity -> validated unit name
    _sections: tuple[str, ...] = field(repr=False)
    _entries: dict[str, dict[str, Entry]] = field(repr=False)
    _flat: dict[str, Entry] = field(repr=False)
    _tables: dict[str, Table] = field(repr=False)
    _encoding: str = field(default="utf-8", repr=False)
    _bytes: bytes | None = field(default=None, repr=False)
    # The writer's count of key-value spans, kept so a chain of edits never rescans
    # every line (models.tir.writer.value_spans); None until first needed.
    _spans: object = field(default=None, repr=False)
    _right_columns: frozenset[int] | None = field(default=None, repr=False)  # from them

    # --- structure -----------------------------------------------------------------
    def sections(self) -> list[str]:
        """Section names in order of first appearance (upper case)."""
        return list(self._sections)

    def entries(self, section: str | None = None) -> list[Entry]:
        """Every effective ``KEY = value`` (of one section, or all) in file order."""
        if section is not None:
            return sorted(self._entries.get(section.upper(), {}).values(), key=_by_line)
        return sorted(
            (e for sec in self._entries.values() for e in sec.values()), key=_by_line
        )

    def __iter__(self) -> Iterator[Entry]:
        return iter(self.entries())

    def entry(self, key: str, section: str | None = None) -> Entry | None:
        """The effective entry of ``key`` (``KEY``, or ``SECTION.KEY``), or None.

        Without a section, keys of [UNITS] are not found (MASS there is a unit name) unless
        no other section has the key; FITTYP falls back to the manual's misspelt FITITYP.
        """
        section, key = split_key(key, section)
        if section is not None:
            return self._entries.get(section, {}).get(key)
        found = self._flat.get(key)
        if found is None and _is_unit_key(key):
            found = self._entries.get("UNITS", {}).get(key)
        if found is None and key == "FITTYP":
            found = self._flat.get("FITITYP")
        return found

    def has(self, key: str, section: str | None = None) -> bool:
        return self.entry(key, section) is not None

    def value(self, key: str, section: str | None = None) -> Value:
        """The SI value of ``key`` (a number, a string, or None when absent or empty)."""
        found = self.entry(key, section)
        return None if found is None else found.value

    def numeric_params(self) -> dict[str, float]:
        """Flat ``KEY -> SI float`` of every numeric key outside [UNITS]."""
        return {k: e.value for k, e in self._flat.items() if isinstance(e.value, float)}

    def tables(self) -> dict[str, list[list[float]]]:
        """Section -> rows in SI, for every section holding a table ([SHAPE], load curves)."""
        return {s: [list(r) for r in t.rows] for s, t in self._tables.items()}

    def table(self, section: str) -> Table | None:
        return self._tables.get(section.upper())

    @property
    def line_ending(self) -> str:
        """The file's most common line ending ("\\n" when it has none)."""
        counts: dict[str, int] = {}
        for line in self.lines:
            if line.ending:
                counts[line.ending] = counts.get(line.ending, 0) + 1
        return max(counts, key=counts.__getitem__) if counts else "\n"

    # --- the schema's view -------------------------------------------------------------
    def missing_keys(self, model: object) -> list:
        """ParamSpecs of ``model`` (a ModelKind) that the file lacks or leaves without a
        usable value; the Tyre layer fills them from the schema's defaults."""
        return _OPERATIONS["missing_specs"](self, model)

    def default_warnings(self, model: object) -> list[TirWarning]:
        """One warning per section naming the keys of ``model`` that take their defaults."""
        return _OPERATIONS["default_warnings"](self, model)

    def conversion(self, key: str, section: str | None = None) -> Conversion:
        """How a number of ``key`` in this file's units becomes SI (for keys not yet in the
        file too, from the schema's dimension)."""
        return _OPERATIONS["conversion_of"](self, key, section)

    # --- writing ---------------------------------------------------------------------
    def with_values(self, edits: Mapping[str, float | str]) -> TirDocument:
        """A new document with ``edits`` (SI values, keys ``KEY`` or ``SECTION.KEY``,
        case-insensitive) applied to the file's text: only the edited values' text changes;
        keys the file lacks are added to their section. Raises TyreFileError naming a key
        that is neither in the file nor in the schema, or a value of the wrong kind."""
        if not edits:
            return self
        # Edits of existing values re-read only their lines; anything else (a new key, a
        # [UNITS] edit, a line the reader warned about) re-reads the whole edited text.
        edited = _OPERATIONS["edit_in_place"](self, edits)
        if edited is not None:
            return edited
        text = _OPERATIONS["apply_edits"](self, edits)
        return _OPERATIONS["parse_text"](text, name=self.name, encoding=self._encoding)

    def text(self) -> str:
        return "".join(line.text + line.ending for line in self.lines)

    def to_bytes(self) -> bytes:
        """The file's bytes: identical to what was read when nothing was edited."""
        if self._bytes is not None:
            return self._bytes
        return encode(self.lines, self._encoding, self.name)


def _is_unit_key(key: str) -> bool:
    """A bare key means [UNITS] only if the schema knows it nowhere else (MASS: the mass)."""
    from models import schema

    spec = schema.find(key)
    return spec is None or spec.section == "UNITS"


def _by_line(entry: Entry) -> int:
    return entry.line


def split_key(key: str, section: str | None = None) -> tuple[str | None, str]:
    """``"SECTION.KEY"`` or ``"KEY"`` (+ optional section) -> (SECTION or None, KEY), upper."""
    key = key.strip()
    if section is None and "." in key:
        section, key = key.split(".", 1)
    section = section.strip().strip("[]").strip().upper() if section else None
    return section, key.strip().upper()


def encode(lines: Sequence[Line], encoding: str, name: str) -> bytes:
    """The bytes of ``lines`` in ``encoding``; a character the encoding lacks (an edit
    writing "č" into a Latin-1 file) raises TyreFileError naming its line and key."""
    from models.errors import TyreFileError
    from models.tir.lexer import Kind

    try:
        return "".join(line.text + line.ending for line in lines).encode(encoding)
    except UnicodeEncodeError:
        pass
    section = None
    for line in lines:  # find the line, for the error
        if line.kind is Kind.SECTION:
            section = line.name
        try:
            line.text.encode(encoding)
        except UnicodeEncodeError as err:
            key = line.name if line.kind is Kind.KEY else None
            raise TyreFileError(
                f"text {err.object[err.start:err.end]!r} cannot be written in the file's "
                f"encoding ({encoding})", file=name, line=line.number,
                section=section if key else None, key=key,
            ) from None
    raise AssertionError("unreachable: line endings are ASCII")
