"""Measured tyre data: TYDEX 1.3, CSV/TSV, MATLAB .mat; sign conventions; sweeps.

``read_data(path_or_bytes, name=, mapping=, convention=)`` picks the reader from the file
name (``.tdx``, ``.mat``, anything else a text table) or, for bytes without a name, from
the content. Every reader returns :class:`MeasuredData` in SI units, radians and the ISO
(TYDEX W-axis) axes; bad input raises :class:`models.errors.TyreFileError` with file and
line.
"""

from __future__ import annotations

import os
from pathlib import Path

from models.errors import TyreFileError
from models.measured.channels import CHANNELS, parse_mapping
from models.measured.data import CONVENTIONS, MeasuredData, to_iso
from models.measured.sweeps import Sweeps, Tolerances, split_sweeps, supported_fits
from models.measured.table import read_mat, read_text_table
from models.measured.tydex import read_tydex, write_tydex


def read_data(source: str | os.PathLike[str] | bytes, *, name: str | None = None,
              mapping: str | dict | None = None, convention: str = "iso") -> MeasuredData:
    """Read measured data from a path or bytes (see the module text)."""
    if convention not in CONVENTIONS:
        raise TyreFileError(f"unknown sign convention {convention!r}; one of "
                            f"{', '.join(CONVENTIONS)}", file=name)
    if isinstance(mapping, str):
        try:
            mapping = parse_mapping(mapping)
        except ValueError as err:
            raise TyreFileError(str(err), file=name) from None
    if isinstance(source, bytes | bytearray | memoryview):
        raw = bytes(source)
        label = name or "<data>"
        head = raw[:256].lstrip()
        if label.lower().endswith(".tdx") or head.startswith(b"**"):
            return read_tydex(raw, name=label, convention=convention)
        if label.lower().endswith(".mat") or head.startswith(b"MATLAB"):
            return read_mat(raw, name=label, mapping=mapping, convention=convention)
        return read_text_table(raw, name=label, mapping=mapping, convention=convention)
    path = Path(os.fspath(source))
    label = name or str(path)
    suffix = path.suffix.lower()
    if suffix == ".tdx":
        return read_tydex(path, name=label, convention=convention)
    if suffix == ".mat":
        return read_mat(path, name=label, mapping=mapping, convention=convention)
    return read_text_table(path, name=label, mapping=mapping, convention=convention)


__all__ = [
    "CHANNELS", "CONVENTIONS", "MeasuredData", "Sweeps", "Tolerances", "parse_mapping",
    "read_data", "read_mat", "read_text_table", "read_tydex", "split_sweeps",
    "supported_fits", "to_iso", "write_tydex",
]
