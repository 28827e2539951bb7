"""User-supplied text in viser's markdown is shown as text (issue 11: ``<img src=x>`` in an
uploaded file's name made the browser fetch ``x``). The page itself is checked in
tests/browser/test_security_page.py; these are the escaping rules."""

from __future__ import annotations

import html
import re

from explorer.markup import md_code, md_text

HOSTILE = ["<img src=x>", "<script>alert(1)</script>", "**bold** _it_ [link](http://x)",
           "a | b", "`code` and ``more``", "&lt;entity&gt;", "# heading", "line\nbreak",
           "![img](x)", "<http://x>", "\\<b>"]


def test_md_text_leaves_no_markup_and_reads_back_as_the_text():
    for text in HOSTILE:
        escaped = md_text(text)
        bare = re.sub(r"&#\d+;", "", escaped)  # what is left besides the references
        assert not re.search(r"[<>`*_\[\]|#!\\&]", bare), escaped
        # a character reference for each special character: the text comes back whole
        assert html.unescape(escaped) == text.replace("\n", " ")


def test_md_code_keeps_the_text_inside_one_code_span():
    for text in HOSTILE:
        span = md_code(text)
        fence = re.match(r"`+", span).group()
        inner = span[len(fence):-len(fence)]
        assert span.endswith(fence) and fence not in inner
        assert inner.strip(" ") == text.replace("\n", " ").strip(" ")
