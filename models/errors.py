"""The one error type of the model library: a problem in an input file or value.

Every malformed `.tir`/`.rdf`/CSV input ends up as a :class:`TyreFileError` carrying where
it happened, so the CLI and the GUI can print ``FILE:LINE: message`` instead of a traceback.
"""

from __future__ import annotations


class TyreFileError(ValueError):
    """A malformed or unusable input: file, line (1-based), section and key when known."""

    def __init__(
        self,
        message: str,
        *,
        file: str | None = None,
        line: int | None = None,
        section: str | None = None,
        key: str | None = None,
    ) -> None:
        super().__init__(message)
        self.message = message
        self.file = file
        self.line = line
        self.section = section
        self.key = key

    def where(self) -> str:
        """``FILE:LINE`` (or as much of it as is known)."""
        file = self.file or "<input>"
        return f"{file}:{self.line}" if self.line is not None else file

    def __str__(self) -> str:
        context = ""
        if self.section and self.key:
            context = f"[{self.section}] {self.key}: "
        elif self.key:
            context = f"{self.key}: "
        elif self.section:
            context = f"[{self.section}]: "
        return f"{self.where()}: {context}{self.message}"
