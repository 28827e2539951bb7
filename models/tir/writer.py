"""Apply value edits to a `.tir` file's text, changing nothing but the edited values.

* An existing key: its value token is replaced in place. The column of whatever follows
  (usually a ``$`` comment) is kept where the new text allows, by taking or giving blanks
  after the value; in files whose values are right-aligned (MF-Tool exports), the value's
  last column is kept instead.
* A key the file lacks: a new line at the end of the section's keys (before a table, if
  the section has one), laid out like the key line above it. A section the file lacks is
  created as its own block (a ``$-----name`` banner where the file's sections have one,
  the header, its keys) at its place in the manual's section order, after the whole of
  the section before it, so that section's own new keys stay above it.
* Numbers are written in the file's own units with the shortest text that re-reads to
  exactly the edited SI value (:func:`models.tir.numbers.number_text`); strings in quotes
  unless the old value was an unquoted word.
"""

from __future__ import annotations

import math
import re
from collections import Counter
from collections.abc import Mapping
from dataclasses import dataclass

from models import schema
from models.errors import TyreFileError
from models.tir.document import Entry, TirDocument, register_operations, split_key
from models.tir.lexer import Kind, Line, lex_line
from models.tir.numbers import is_number, number_text
from models.tir.reader import (
    conversion_of,
    expects_number,
    expects_text,
    reread_key_line,
    spec_for,
)
from models.tir.unit_names import QUANTITY_OF_UNIT_KEY

# The manual's section order (Tables 5-12 and 53, the property file example): where a
# section the file lacks is created.
SECTION_ORDER = (
    "MDI_HEADER", "UNITS", "MODEL", "DIMENSION", "OPERATING_CONDITIONS", "SHAPE", "INERTIA",
    "CONTACT_PATCH", "VERTICAL", "STRUCTURAL", "LONG_SLIP_RANGE", "SLIP_ANGLE_RANGE",
    "INCLINATION_ANGLE_RANGE", "VERTICAL_FORCE_RANGE", "SCALING_COEFFICIENTS",
    "LONGITUDINAL_COEFFICIENTS", "OVERTURNING_COEFFICIENTS", "LATERAL_COEFFICIENTS",
    "ROLLING_COEFFICIENTS", "ALIGNING_COEFFICIENTS",
)


def apply_edits(doc: TirDocument, edits: Mapping[str, float | str]) -> str:
    """The text of ``doc`` with ``edits`` (SI values) applied."""
    lines = list(doc.lines)
    texts = [line.text for line in lines]
    right_columns = right_aligned_columns(doc)
    appended: dict[str, dict[str, str]] = {}  # section -> {key: token}, in edit order
    for spec_key, value in edits.items():
        section, key = split_key(spec_key)
        entry = doc.entry(key, section)
        if entry is not None:
            line = lines[entry.line - 1]
            token = _token(doc, entry.section, key, value, line)
            texts[entry.line - 1] = _replace_value(line, token, right_columns)
            continue
        target = _new_key_section(doc, section, key)
        appended.setdefault(target, {})[key] = _token(doc, target, key, value, None)
    edited = [_with_text(line, text) for line, text in zip(lines, texts, strict=True)]
    insertions = [_insertion(lines, section, list(new.items()), right_columns)
                  for section, new in appended.items()]
    # From the end backwards, so the positions found in the original lines stay valid;
    # at one position the highest order first, so that the lowest ends up on top.
    for insertion in sorted(insertions, key=_Insertion.place, reverse=True):
        edited = _insert(edited, insertion.at, insertion.texts, doc.line_ending)
    return "".join(line.text + line.ending for line in edited)


def edit_in_place(doc: TirDocument, edits: Mapping[str, float | str]) -> TirDocument | None:
    """``doc`` with ``edits`` (SI values) applied by re-reading only the edited lines, or
    None when an edit needs the whole text re-read.

    The result equals reading the text of :func:`apply_edits` (lines, entries, warnings;
    tests/test_tir_write.py compares the two), and costs a few lines' work instead of
    the whole file's. It applies when every edit replaces the value of a key the file
    has, outside [UNITS] (whose names convert every other value), on a line that reads
    with no warning before and after the edit (a repeated key, a misspelling, text
    after the value: the whole read decides those).
    """
    spans = value_spans(doc)
    right_columns = right_aligned_columns(doc)
    warned = {w.line for w in doc.warnings}
    changed: dict[int, tuple[Entry, Line, Entry]] = {}  # line index -> old, new line, new
    for spec_key, value in edits.items():
        section, key = split_key(spec_key)
        entry = doc.entry(key, section)
        if entry is None or entry.section == "UNITS" or entry.line in warned:
            return None
        index = entry.line - 1
        if index in changed:
            return None  # one line named twice (KEY and SECTION.KEY)
        line = doc.lines[index]
        token = _token(doc, entry.section, key, value, line)  # TyreFileError as in full
        try:
            new_line = lex_line(line.number, _replace_value(line, token, right_columns),
                                line.ending, doc.name)
        except TyreFileError:
            return None  # the whole read reports it
        if new_line.kind is not Kind.KEY or new_line.name != line.name:
            return None
        new_entry, warnings = reread_key_line(doc, entry.section, new_line)
        if warnings:
            return None
        changed[index] = (entry, new_line, new_entry)
    lines = list(doc.lines)
    entries = dict(doc._entries)
    flat = dict(doc._flat)
    new_spans = Counter(spans)  # the edited lines' spans moved; the others stay
    copied: set[str] = set()
    for index, (old, new_line, new_entry) in changed.items():
        new_spans[_span(lines[index])] -= 1
        new_spans[_span(new_line)] += 1
        lines[index] = new_line
        if old.section not in copied:
            entries[old.section] = dict(entries[old.section])
            copied.add(old.section)
        entries[old.section][old.key] = new_entry
        if flat.get(old.key) is old:
            flat[old.key] = new_entry
    return TirDocument(
        name=doc.name, lines=tuple(lines), warnings=list(doc.warnings), units=doc.units,
        unit_names=doc.unit_names, _sections=doc._sections, _entries=entries, _flat=flat,
        _tables=doc._tables, _encoding=doc._encoding, _bytes=None,
        _spans=+new_spans,  # unary plus drops the spans no line has any more
        _right_columns=right_columns if +new_spans == spans else None,
    )


def value_spans(doc: TirDocument) -> Counter[tuple[int, int]]:
    """How many key lines have their value at each ``(end, start)`` column span (empty
    values not counted); computed once per document, then carried along by the edits."""
    spans = doc._spans
    if spans is None:
        spans = Counter(_span(line) for line in doc.lines
                        if line.kind is Kind.KEY and line.value_end > line.value_start)
        object.__setattr__(doc, "_spans", spans)  # a cache: the document stays immutable
    return spans  # type: ignore[return-value]


def right_aligned_columns(doc: TirDocument) -> frozenset[int]:
    """:func:`_right_columns` of ``doc``'s value spans, computed once per document."""
    found = doc._right_columns
    if found is None:
        found = _right_columns(value_spans(doc))
        object.__setattr__(doc, "_right_columns", found)  # a cache, like the spans
    return found


def _span(line: Line) -> tuple[int, int]:
    return line.value_end, line.value_start


def _new_key_section(doc: TirDocument, section: str | None, key: str) -> str:
    """The section a key the file lacks goes to: the schema's. An explicit section must be
    the schema's too, or the new line would be read as a different (or no) parameter."""
    home = spec_for("", key)
    if section is None:
        if home is None:
            raise TyreFileError("unknown parameter: neither in the file nor in the "
                                "parameter schema", file=doc.name, key=key)
        return home.section
    if (section, key) in schema.PARAMETERS or (
            section == "UNITS" and key in QUANTITY_OF_UNIT_KEY):
        return section
    if home is not None:
        raise TyreFileError(f"not a parameter of [{section}]: the schema has {key} in "
                            f"[{home.section}]", file=doc.name, section=section, key=key)
    raise TyreFileError("unknown parameter: neither in the file nor in the parameter schema",
                        file=doc.name, section=section, key=key)


def _token(doc: TirDocument, section: str, key: str, value: float | str,
           line: Line | None) -> str:
    """The text to write for ``value`` (SI) as the value of ``key``; errors name the file,
    the line (when the key has one) and the key."""
    old = line.raw_value if line is not None else ""
    spec = spec_for(section, key)

    def error(message: str) -> TyreFileError:
        return TyreFileError(message, file=doc.name, section=section, key=key,
                             line=line.number if line is not None else None)

    if isinstance(value, bool) or not isinstance(value, int | float | str):
        raise error(f"value {value!r} is neither a number nor text")
    if isinstance(value, str):
        if expects_number(spec):
            raise error(f"expects a number, got text {value!r}")
        if line is not None and not line.quote and old and value.isidentifier():
            return value
        quote = line.quote if line is not None and line.quote else "'"
        if quote in value or "\n" in value or "\r" in value:
            raise error(f"text {value!r} cannot be written as a quoted value")
        return f"{quote}{value}{quote}"
    if section == "UNITS":
        raise error(f"expects a unit name, got the number {value!r}")
    if expects_text(spec):
        # A text parameter (PROPERTY_FILE_FORMAT, TYPE, TYRESIDE, ...): a number here is a
        # mistake (61 for FITTYP's MF 6.1?), so it is refused, never written unquoted.
        raise error(f"expects text, got the number {value!r} (to write it as text, give "
                    f"the string {_text_of(value)!r})")
    if not math.isfinite(value):
        raise error(f"not a finite number: {value!r}")
    conversion = conversion_of(doc, key, section)
    style = old if is_number(old) else ""
    return number_text(float(value), conversion.factor, style=style)


def _text_of(number: float) -> str:
    """61.0 -> "61": how a number meant as text is shown in an error."""
    return f"{number:g}" if math.isfinite(number) else repr(number)


def _with_text(line: Line, text: str) -> Line:
    if text == line.text:
        return line
    return Line(line.number, text, line.ending, line.kind, line.name)


def _right_columns(spans: Counter[tuple[int, int]]) -> frozenset[int]:
    """Columns where values are right-aligned (MF-Tool exports: ``KEY  =   0.007  $…``),
    from the key lines' value spans (:func:`value_spans`): at least five values
    end there, starting in at least three different columns. (In a left-aligned file
    values ending together also start together.)"""
    counts: Counter[int] = Counter()
    starts: dict[int, set[int]] = {}
    for (end, start), n in spans.items():
        if n > 0:
            counts[end] += n
            starts.setdefault(end, set()).add(start)
    return frozenset(c for c, n in counts.items() if n >= 5 and len(starts[c]) >= 3)


def _replace_value(line: Line, token: str, right_columns: frozenset[int]) -> str:
    text, start, end = line.text, line.value_start, line.value_end
    before, after = text[:start], text[end:]
    if start == end and not before[-1:].isspace():
        token = " " + token  # an empty value right after "=": "KEY =" -> "KEY = 0.2"
    delta = len(token) - (end - start)
    if end in right_columns:
        # Right-aligned: keep the value's last column, taking or giving blanks before it.
        head = before.rstrip(" \t")
        gap = len(before) - len(head)
        if gap:
            before = head + " " * max(1, gap - delta)
        return before + token + after
    rest = after.lstrip(" \t")
    blanks = after[: len(after) - len(rest)]
    if delta > 0:
        keep = 1 if rest and blanks else 0  # keep one blank between value and comment
        blanks = blanks[min(delta, max(0, len(blanks) - keep)):]
    elif delta < 0 and after:
        blanks = " " * -delta + blanks  # keep the column of what follows
    return before + token + blanks + rest


def _new_line(key: str, token: str, template: Line | None, right_columns: frozenset[int]
              ) -> str:
    if template is None:
        return f"{key} = {token}"
    text = template.text
    indent = text[: len(text) - len(text.lstrip())]
    eq = text.index("=", len(indent) + len(template.name))
    gap = max(1, template.value_start - eq - 1) if template.raw_value else 1
    field = max(eq - len(indent), len(key) + 1)
    head = f"{indent}{key:<{field}}="
    if template.value_end in right_columns:
        gap = max(1, template.value_end - len(head) - len(token))
    return f"{head}{' ' * gap}{token}"


@dataclass(frozen=True, slots=True)
class _Insertion:
    """Lines to insert before index ``at`` of the original lines.

    Several insertions can fall on one index: a key appended to section S goes after S's
    last key, and a section the file lacks goes after S's last line (before the next
    section's banner), which is the same index when S ends with a key. ``order`` decides
    then, whatever the order of the edits: S's keys first (they belong to S), then the
    new sections in the manual's order.
    """

    at: int
    order: int  # 0: keys of an existing section; 1 + rank: a new section
    texts: list[str]

    def place(self) -> tuple[int, int]:
        return self.at, self.order


def _insertion(lines: list[Line], section: str, new: list[tuple[str, str]],
               right_columns: frozenset[int]) -> _Insertion:
    """Where and what to insert for keys ``new`` of ``section``: at the end of the section's
    keys (before its table), or a new section as its own block at its place in the
    manual's order."""
    blocks = _blocks(lines)
    if section in blocks:
        start, stop = blocks[section][-1]
        template = _last_key(lines, start, stop) or _last_key(lines, 0, len(lines))
        at = start + 1
        for i in range(start + 1, stop):
            if lines[i].kind is Kind.KEY:
                at = i + 1
            elif lines[i].kind in (Kind.TABLE_HEADER, Kind.TABLE_ROW):
                break
        return _Insertion(at, 0, [_new_line(k, t, template, right_columns) for k, t in new])
    at, banner = _new_section_position(lines, blocks, section)
    # Laid out like the key lines just above (the section before), else like any.
    template = _last_key(lines, 0, at) or _last_key(lines, 0, len(lines))
    texts = [_new_line(k, t, template, right_columns) for k, t in new]
    heading = [f"[{section}]"]
    if banner is not None:
        heading.insert(0, _banner_like(banner, section, lines))
    return _Insertion(at, 1 + _rank(section), heading + texts)


def _insert(lines: list[Line], at: int, texts: list[str], ending: str) -> list[Line]:
    """Insert lines of ``texts`` before index ``at``, keeping a missing final newline missing."""
    lines = list(lines)
    new = [Line(0, text, ending, Kind.COMMENT) for text in texts]
    if at >= len(lines) and lines and not lines[-1].ending:
        last = lines[-1]
        lines[-1] = Line(last.number, last.text, ending, last.kind, last.name)
        new[-1] = Line(0, new[-1].text, "", Kind.COMMENT)
    return lines[:at] + new + lines[at:]


def _blocks(lines: list[Line]) -> dict[str, list[tuple[int, int]]]:
    """Section -> [(index of its header, index after its last line)] per occurrence."""
    blocks: dict[str, list[tuple[int, int]]] = {}
    current: tuple[str, int] | None = None
    for i, line in enumerate(lines):
        if line.kind is Kind.SECTION:
            if current is not None:
                blocks.setdefault(current[0], []).append((current[1], i))
            current = (line.name, i)
    if current is not None:
        blocks.setdefault(current[0], []).append((current[1], len(lines)))
    return blocks


def _last_key(lines: list[Line], start: int, stop: int) -> Line | None:
    for i in range(stop - 1, start - 1, -1):
        if lines[i].kind is Kind.KEY and "=" in lines[i].text:
            return lines[i]
    return None


def _rank(section: str) -> int:
    return SECTION_ORDER.index(section) if section in SECTION_ORDER else len(SECTION_ORDER)


# "$-----vertical", "$------------------------------------------units": the comment line
# MF-Tool and ADAMS files put above each section header: leading blanks and "$", a run of
# three or more dashes, then a name (letters, "_", spaces). Parsed with string operations,
# linear in the line (a regex with a lazy name group followed by \s* was quadratic on a
# "$---" comment with many spaces).
_BANNER_NAME_RE = re.compile(r"[A-Za-z_ ]*")


@dataclass(frozen=True, slots=True)
class _Banner:
    dollar: str  # leading blanks and "$"
    dashes: str
    name: str
    width: int  # length of the line without trailing blanks


def _named_banner(line: Line) -> _Banner | None:
    """A "$-----units" line (not a plain "$-----" rule)."""
    if line.kind is not Kind.COMMENT:
        return None
    text = line.text
    body = text.lstrip()
    if not body.startswith("$"):
        return None
    dollar = text[: len(text) - len(body) + 1]
    after = body[1:]
    named = after.lstrip("-")
    dashes = after[: len(after) - len(named)]
    name = named.rstrip()
    if len(dashes) < 3 or not name.strip() or _BANNER_NAME_RE.fullmatch(name) is None:
        return None
    return _Banner(dollar, dashes, name, len(text.rstrip()))


def _banner_like(banner: _Banner, section: str, lines: list[Line]) -> str:
    """A banner for ``section`` in the style of ``banner``: where most of the file's
    banners have one width (ADAMS files fill the dashes up to a right-aligned name), that
    width; else (MF-Tool: a fixed run of dashes) as many dashes as ``banner``."""
    dollar, dashes = banner.dollar, banner.dashes
    name = section.lower()
    widths = Counter(b.width for line in lines if (b := _named_banner(line)))
    width, count = widths.most_common(1)[0]
    if count >= 3 and 2 * count > widths.total():
        dashes = "-" * max(3, width - len(dollar) - len(name))
    return dollar + dashes + name


def _new_section_position(lines: list[Line], blocks: dict[str, list[tuple[int, int]]],
                          section: str) -> tuple[int, _Banner | None]:
    """Where a section the file lacks goes: before the first later section of the
    manual's order and its ``$`` banner (so right after the last line of the section
    before), or at the end of the file; and the banner of that later section (at the end:
    of the last section), which the new section copies, or None where sections have none.

    Above the file's first section only blank lines and one banner are stepped over: the
    ``$`` comments before them are the file's header, which stays first."""
    rank = _rank(section)
    later = [blocks[s][0][0] for s in blocks if _rank(s) > rank and s in SECTION_ORDER]
    if not later:
        last = max(b[-1][0] for b in blocks.values())
        return len(lines), _banner_above(lines, last)
    header = min(later)
    first = header == min(b[0][0] for b in blocks.values())
    at, banner = header, None
    while at > 0:
        above = lines[at - 1]
        if above.kind is Kind.COMMENT and above.text.lstrip().startswith("$"):
            if banner is None and (m := _named_banner(above)):
                banner = m
            elif first:
                break  # the file's header comments
        elif above.kind is not Kind.BLANK:
            break
        at -= 1
    return at, banner


def _banner_above(lines: list[Line], header: int) -> _Banner | None:
    """The named banner right above the section header at index ``header`` (blank lines
    between allowed), or None."""
    at = header
    while at > 0 and lines[at - 1].kind is Kind.BLANK:
        at -= 1
    return _named_banner(lines[at - 1]) if at > 0 else None


register_operations(apply_edits=apply_edits, edit_in_place=edit_in_place)
