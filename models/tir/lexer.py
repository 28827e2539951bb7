"""Split `.tir` text into classified lines, keeping every byte for the writer.

A line is one of: blank, comment (first non-blank character ``$`` or ``!``), section
header ``[ NAME ]`` (spaces inside and after allowed, optionally followed by a comment),
``KEY = value`` (optionally followed by a ``$``/``!`` comment), a table header ``{a b}``,
or a table row of numbers. Anything else is an error naming the line.

Each :class:`Line` keeps its exact text and line ending; a key line also records where
its value token sits, so the writer can replace just that token.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import Enum

from models.errors import TyreFileError
from models.tir.numbers import NUMBER


class Kind(Enum):
    BLANK = "blank"
    COMMENT = "comment"
    SECTION = "section"
    KEY = "key"
    TABLE_HEADER = "table header"
    TABLE_ROW = "table row"


COMMENT_CHARS = "$!"

_SECTION_RE = re.compile(r"\s*\[\s*([A-Za-z0-9_][A-Za-z0-9_ \-]*?)\s*\]\s*(?:[$!].*)?")
# KEY = value: groups key, "=" position, blanks, then a quote or an unquoted token.
_KEY_RE = re.compile(r"\s*([A-Za-z_][A-Za-z0-9_]*)\s*(=)[ \t]*(?:(['\"])|([^ \t$!]*))")
_TABLE_HEADER_RE = re.compile(r"\s*\{([^{}]*)\}\s*(?:[$!].*)?")
_ROW_RE = re.compile(rf"\s*({NUMBER}(?:[\s,;]+{NUMBER})*)[\s,;]*(?:[$!].*)?")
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


def split_lines(text: str) -> list[tuple[str, str]]:
    """(content, ending) pairs; joining them gives ``text`` back exactly."""
    pairs = [(m.group(1), m.group(2)) for m in _LINE_RE.finditer(text)]
    # The regex matches once more at the very end (empty content, empty ending).
    if pairs and pairs[-1] == ("", "") and (len(pairs) > 1 or not text):
        pairs.pop()
    return pairs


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


def lex(text: str, file: str) -> list[Line]:
    """Classify every line of ``text``; raises :class:`TyreFileError` on the first bad one."""
    return [lex_line(number, content, ending, file)
            for number, (content, ending) in enumerate(split_lines(text), start=1)]


def lex_line(number: int, content: str, ending: str, file: str) -> Line:
    """Classify one line (``content`` without its ``ending``); the writer re-lexes an
    edited key line with this alone."""
    s = content.strip()
    if not s:
        return Line(number, content, ending, Kind.BLANK)
    if s[0] in COMMENT_CHARS:
        return Line(number, content, ending, Kind.COMMENT)
    if s[0] == "\\" and s[1:2] in ("$", "!"):
        # "\$-----structural": the manual's text of its property file example escapes
        # this one comment's $ (a typesetting artefact). The preset writes it without the
        # backslash (presets/README.md); a file copied from the manual's text keeps it, so
        # it is read as a comment, and the reader warns.
        return Line(number, content, ending, Kind.COMMENT, name="\\")
    if s[0] == "[":
        m = _SECTION_RE.fullmatch(content)
        if m is None:
            raise TyreFileError(
                f"malformed section header {s[:40]!r} (expected [SECTION_NAME])",
                file=file, line=number,
            )
        name = re.sub(r"[\s\-]+", "_", m.group(1)).upper()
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
    if (m := _ROW_RE.fullmatch(content)) is not None:
        cells = tuple(_ROW_SPLIT_RE.split(m.group(1)))
        return Line(number, content, ending, Kind.TABLE_ROW, cells=cells)
    raise _unrecognised(number, content, file)
