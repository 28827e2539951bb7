"""Split `.tir` text into classified lines, keeping every byte for the writer.

A line is one of: blank, comment (first non-blank character ``$`` or ``!``), section
header ``[ NAME ]`` (spaces inside and after allowed, optionally followed by a comment),
``KEY = value`` (optionally followed by a ``$``/``!`` comment), a table header ``{a b}``,
or a table row of numbers. Anything else is an error naming the line.

Each :class:`Line` keeps its exact text and line ending; a key line also records where
its value token sits, so the writer can replace just that token.

Every step is linear in the input: no pattern here can backtrack over a long run of one
character (a section header used to be matched by a regex with two adjacent ``\\s*`` that
took seconds on ``[A`` + 80 000 spaces), and the limits below refuse, with the line named,
what no property file has: a non-comment line longer than :data:`MAX_LINE_LENGTH`, more than
:data:`MAX_SECTIONS` sections, :data:`MAX_LINES` lines or :data:`MAX_TABLE_NUMBERS`
numbers in tables. These keep the read of any file below the 5 MiB upload cap well under
half a second (tests/test_linear_parsing.py). The `.rdf` reader
(models/rdf.py) uses the same header parser, limits and number reader.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass
from enum import Enum

from models.errors import TyreFileError
from models.tir.numbers import is_number


class Kind(Enum):
    BLANK = "blank"
    COMMENT = "comment"
    SECTION = "section"
    KEY = "key"
    TABLE_HEADER = "table header"
    TABLE_ROW = "table row"


COMMENT_CHARS = "$!"

# Limits that no real property file comes near (MF-Tool and ADAMS files: ~30 sections,
# a few hundred lines, table rows of a few numbers); each refusal names the limit.
MAX_LINE_LENGTH = 4096  # characters, for lines that are not comments
MAX_SECTIONS = 1000
MAX_LINES = 10_000  # the longest real file we know has ~450; 10 000 are read in ~0.1 s
MAX_TABLE_NUMBERS = 10_000  # in all table rows of a file together

# A section name: one character class, so a fullmatch is linear.
_SECTION_NAME_RE = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_ \-]*")
_NAME_SEPARATORS_RE = re.compile(r"[ \-]+")
# KEY = value: groups key, "=" position, blanks, then a quote or an unquoted token.
_KEY_RE = re.compile(r"\s*([A-Za-z_][A-Za-z0-9_]*)\s*(=)[ \t]*(?:(['\"])|([^ \t$!]*))")
_TABLE_HEADER_RE = re.compile(r"\s*\{([^{}]*)\}\s*(?:[$!].*)?")
_ROW_SPLIT_RE = re.compile(r"[\s,;]+")
_LINE_RE = re.compile(r"([^\r\n]*)(\r\n|\n|\r|\Z)")


@dataclass(slots=True)
class Line:
    number: int  # 1-based
    text: str  # without the line ending
    ending: str  # "\r\n", "\n", "\r" or "" (last line without a final newline)
    kind: Kind
    name: str = ""  # SECTION: upper-case name; KEY: upper-case key
    value_start: int = 0  # KEY: span of the value token in `text`
    value_end: int = 0
    quote: str = ""  # KEY: the quote character of a quoted string value, else ""
    trailing: str = ""  # KEY: non-comment text after the value (warned about)
    cells: tuple[str, ...] = ()  # TABLE_HEADER: column names; TABLE_ROW: number texts

    @property
    def raw_value(self) -> str:
        return self.text[self.value_start : self.value_end]

    @property
    def value_text(self) -> str:
        """The value without its quotes."""
        raw = self.raw_value
        return raw[1:-1] if self.quote else raw


def split_lines(text: str) -> Iterator[tuple[str, str]]:
    """(content, ending) pairs, lazily; joining them gives ``text`` back exactly. Lines end
    at "\\r\\n", "\\n" or "\\r" (not at the other characters str.splitlines knows)."""
    if "\r" not in text:  # the common case, by str.find (lazily: a refusal at a limit
        start = 0  # does not first split a whole 5 MiB file)
        while (end := text.find("\n", start)) >= 0:
            yield text[start:end], "\n"
            start = end + 1
        if start < len(text):
            yield text[start:], ""
        return
    for m in _LINE_RE.finditer(text):
        content, ending = m.group(1), m.group(2)
        if not ending and not content:
            return  # the empty match at the very end
        yield content, ending


def _key_line(number: int, text: str, ending: str, m: re.Match[str], file: str) -> Line:
    key = m.group(1).upper()
    quote = m.group(3) or ""
    if quote:
        start = m.start(3)
        close = text.find(quote, start + 1)
        if close < 0:
            raise TyreFileError(
                f"string value opened with {quote} is not closed on this line",
                file=file, line=number, key=key,
            )
        end = close + 1
    else:
        start, end = m.span(4)
        if start == end:
            # An empty value: the writer puts a new value one blank after "=".
            start = end = min(m.end(2) + 1, start)
    rest = text[end:].strip()
    trailing = "" if not rest or rest[0] in COMMENT_CHARS else rest
    return Line(number, text, ending, Kind.KEY, key, start, end, quote, trailing)


def _unrecognised(number: int, text: str, file: str) -> TyreFileError:
    shown = text.strip()
    if len(shown) > 40:
        shown = shown[:37] + "..."
    hint = ""
    if shown.startswith(("%", "#", "//")):
        hint = f"; {shown[0]!r} does not start a comment in a .tir file ($ or ! do)"
    return TyreFileError(
        f"not a line of a TNO tyre property file: {shown!r} (expected [SECTION], "
        f"KEY = value, a $ or ! comment, or a table row){hint}",
        file=file, line=number,
    )


def section_name(content: str) -> str | None:
    """The upper-case name of a section header line ``[ NAME ]`` (spaces and dashes in the
    name become ``_``; a ``$``/``!`` comment may follow), or None if ``content`` is not one.
    Linear in the line's length (plain string operations and one single-class match)."""
    s = content.strip()
    if not s.startswith("["):
        return None
    close = s.find("]")
    if close < 0:
        return None
    rest = s[close + 1 :].lstrip()
    if rest and rest[0] not in COMMENT_CHARS:
        return None
    inner = s[1:close].strip()
    if _SECTION_NAME_RE.fullmatch(inner) is None:
        return None
    return _NAME_SEPARATORS_RE.sub("_", inner).upper()


def check_line_length(number: int, content: str, file: str) -> None:
    """Refuse a line longer than :data:`MAX_LINE_LENGTH` that is not a comment."""
    if len(content) > MAX_LINE_LENGTH and content.lstrip()[:1] not in COMMENT_CHARS:
        raise TyreFileError(
            f"line is {len(content)} characters long; a property file line (other than a "
            f"comment) may have at most {MAX_LINE_LENGTH}",
            file=file, line=number,
        )


def lex(text: str, file: str) -> list[Line]:
    """Classify every line of ``text``; raises :class:`TyreFileError` on the first bad one
    or when the file passes one of the limits above."""
    lines = []
    sections = numbers = 0
    for number, (content, ending) in enumerate(split_lines(text), start=1):
        if number > MAX_LINES:
            raise TyreFileError(f"more than {MAX_LINES} lines: not a tyre property file",
                                file=file, line=number)
        line = lex_line(number, content, ending, file)
        if line.kind is Kind.SECTION:
            sections += 1
            if sections > MAX_SECTIONS:
                raise TyreFileError(
                    f"more than {MAX_SECTIONS} sections: not a tyre property file",
                    file=file, line=number)
        elif line.kind is Kind.TABLE_ROW:
            numbers += len(line.cells)
            if numbers > MAX_TABLE_NUMBERS:
                raise TyreFileError(
                    f"more than {MAX_TABLE_NUMBERS} numbers in tables: not a tyre "
                    "property file", file=file, line=number)
        lines.append(line)
    return lines


def lex_line(number: int, content: str, ending: str, file: str) -> Line:
    """Classify one line (``content`` without its ``ending``); the writer re-lexes an
    edited key line with this alone."""
    s = content.strip()
    if not s:
        return Line(number, content, ending, Kind.BLANK)
    check_line_length(number, content, file)
    if s[0] in COMMENT_CHARS:
        return Line(number, content, ending, Kind.COMMENT)
    if s[0] == "\\" and s[1:2] in ("$", "!"):
        # "\$-----structural": the manual's text of its property file example escapes
        # this one comment's $ (a typesetting artefact). The preset writes it without the
        # backslash (presets/README.md); a file copied from the manual's text keeps it, so
        # it is read as a comment, and the reader warns.
        return Line(number, content, ending, Kind.COMMENT, name="\\")
    if s[0] == "[":
        name = section_name(content)
        if name is None:
            raise TyreFileError(
                f"malformed section header {s[:40]!r} (expected [SECTION_NAME])",
                file=file, line=number,
            )
        return Line(number, content, ending, Kind.SECTION, name)
    if (m := _KEY_RE.match(content)) is not None:
        return _key_line(number, content, ending, m, file)
    if s[0] == "{":
        m = _TABLE_HEADER_RE.fullmatch(content)
        if m is None:
            raise TyreFileError(
                f"malformed table header {s[:40]!r} (expected {{column names}})",
                file=file, line=number,
            )
        return Line(number, content, ending, Kind.TABLE_HEADER, cells=tuple(m.group(1).split()))
    if (cells := _row_cells(s)) is not None:
        return Line(number, content, ending, Kind.TABLE_ROW, cells=cells)
    raise _unrecognised(number, content, file)


def _row_cells(s: str) -> tuple[str, ...] | None:
    """The number texts of a table row (numbers separated by blanks, commas or semicolons,
    optionally followed by a comment), or None. ``s`` is the stripped line."""
    cut = min((i for i in (s.find("$"), s.find("!")) if i >= 0), default=len(s))
    body = s[:cut].rstrip()
    if not body or body[0] in ",;":
        return None
    cells = tuple(c for c in _ROW_SPLIT_RE.split(body) if c)
    if cells and all(is_number(c) for c in cells):
        return cells
    return None
