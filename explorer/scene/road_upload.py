"""A road (``.rdf``) uploaded in the SWIFT tab: the size cap, then the reader.

The cap is the one the ``.tir`` upload has (:data:`explorer.session.MAX_UPLOAD_BYTES`).
The server guard refuses a larger upload while it arrives (``set_upload_cap`` on the
button, explorer/scene/panel.py); ``explorer.session.check_upload_size`` holds the same cap
for content that reaches this reader another way. A refused file raises :class:`TyreFileError`
(``FILE:LINE: message``); the caller keeps the current road and run.
"""

from __future__ import annotations

from pathlib import Path

from explorer.session import check_upload_size


def read_uploaded_road(content: bytes, name: str | None):
    """The road of an uploaded ``.rdf`` (a :class:`models.rdf.Road`)."""
    from models.rdf import read_rdf

    file = Path(str(name or "upload.rdf")).name
    content = bytes(content)
    check_upload_size(content, file)
    return read_rdf(content, name=file)
