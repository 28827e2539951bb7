"""A road (``.rdf``) uploaded in the SWIFT tab: the size cap, then the reader.

The cap is the one the ``.tir`` upload has (:data:`explorer.session.MAX_UPLOAD_BYTES`).
The server guard refuses a larger upload while it arrives (``set_upload_cap`` on the
button, explorer/scene/panel.py); :func:`check_upload_size` holds the same cap for
content that reaches this reader another way. A refused file raises :class:`TyreFileError`
(``FILE:LINE: message``); the caller keeps the current road and run.
"""

from __future__ import annotations

from pathlib import Path

from explorer.session import MAX_UPLOAD_BYTES
from models.errors import TyreFileError


def check_upload_size(content: bytes, name: str) -> None:
    """Refuse an upload above the cap, before anything reads it."""
    if len(content) > MAX_UPLOAD_BYTES:
        raise TyreFileError(
            f"file is {len(content) / 2**20:.1f} MiB; uploads are limited to "
            f"{MAX_UPLOAD_BYTES // 2**20} MiB", file=name)


def read_uploaded_road(content: bytes, name: str | None):
    """The road of an uploaded ``.rdf`` (a :class:`models.rdf.Road`)."""
    from models.rdf import read_rdf

    file = Path(str(name or "upload.rdf")).name
    content = bytes(content)
    check_upload_size(content, file)
    return read_rdf(content, name=file)
