"""User-supplied text (file names, keys, values, messages) in viser's markdown, as text.

viser renders markdown with raw HTML allowed (the explorer itself writes ``<small>`` and
``<sub>``), and notifications' bodies the same way, so a file named ``<img src=x>`` would
become an image the browser fetches. Everything that comes from a file or a browser goes
through :func:`md_text` (or :func:`md_code` for a code span) before it is put into
markdown.
"""

from __future__ import annotations

import re

# Characters with a meaning in markdown (CommonMark's ASCII punctuation that may start or
# end markup) and in HTML; each is written as a character reference, which markdown
# shows as the character and never parses as markup.
_SPECIAL = re.compile(r"[&<>\"'`*_\[\]()#|~!\\{}+\-.:=$^]")
_NEWLINES = re.compile(r"[\r\n]+")


def md_text(text: object) -> str:
    """``text`` shown literally in markdown (one line: newlines become spaces)."""
    return _SPECIAL.sub(lambda m: f"&#{ord(m.group())};", _NEWLINES.sub(" ", str(text)))


def md_code(text: object) -> str:
    """``text`` as an inline code span: shown literally, whatever backticks it holds."""
    body = _NEWLINES.sub(" ", str(text))
    longest = max((len(run) for run in re.findall(r"`+", body)), default=0)
    fence = "`" * (longest + 1)
    pad = " " if body.startswith("`") or body.endswith("`") or not body.strip() else ""
    return f"{fence}{pad}{body}{pad}{fence}"
