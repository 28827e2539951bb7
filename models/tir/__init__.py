"""`.tir` tyre property files: read (to SI), detect the model, edit, write back.

>>> doc = read_tir("presets/tyres/swift_205_60R15_manual.tir")  # doctest: +SKIP
>>> doc.value("UNLOADED_RADIUS"), detect_model(doc)[0]           # doctest: +SKIP
(0.3135, <ModelKind.SWIFT10: 'SWIFT-Tyre 1.0'>)
>>> doc.with_values({"LMUY": 0.9}).to_bytes()                   # doctest: +SKIP
"""

from models.tir import writer as _writer  # noqa: F401 - registers the edit methods
from models.tir.detect import detect_model
from models.tir.document import Entry, Table, TirDocument, TirWarning
from models.tir.reader import read_tir
from models.tir.unit_names import Conversion

__all__ = ["Conversion", "Entry", "Table", "TirDocument", "TirWarning", "detect_model",
           "read_tir"]
