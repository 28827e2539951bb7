"""The layering the brief fixes: models/ never imports explorer/, and the `.tir`
document, reader and writer form no import cycle (the reader and writer take the
document; the document imports neither)."""

from __future__ import annotations

import ast
import subprocess
import sys

from tests.conftest import ROOT

MODELS = ROOT / "models"


def _imports(path) -> set[str]:
    """Every module ``path`` imports, at module level or inside functions."""
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            found.add(node.module)
            found.update(f"{node.module}.{alias.name}" for alias in node.names)
    return found


def test_models_never_import_explorer() -> None:
    offenders = {str(p.relative_to(ROOT)): sorted(m for m in _imports(p)
                                                  if m.split(".")[0] == "explorer")
                 for p in MODELS.rglob("*.py")}
    assert {k: v for k, v in offenders.items() if v} == {}
    # and at run time: importing every model module loads nothing of explorer
    names = sorted(".".join(p.relative_to(ROOT).with_suffix("").parts)
                   for p in MODELS.rglob("*.py") if p.name != "__init__.py")
    script = ("import importlib, sys\n"
              f"for name in {names!r}: importlib.import_module(name)\n"
              "print(sorted(m for m in sys.modules if m.split('.')[0] == 'explorer'))")
    out = subprocess.run([sys.executable, "-c", script], cwd=ROOT, capture_output=True,
                         text=True, check=True).stdout.strip()
    assert out == "[]"


def test_no_import_cycle_between_document_reader_and_writer() -> None:
    tir = MODELS / "tir"
    document = _imports(tir / "document.py")
    reader = _imports(tir / "reader.py")
    assert not {m for m in document if m.startswith(("models.tir.reader", "models.tir.writer"))}
    assert not {m for m in reader if m.startswith("models.tir.writer")}


def test_the_document_methods_work_without_importing_the_writer_first() -> None:
    script = ("from models.tir.document import TirDocument\n"
              "from models.tir.reader import read_tir\n"
              "doc = read_tir('presets/tyres/mf52_205_60R15_car.tir')\n"
              "print(doc.with_values({'LMUY': 0.5}).value('LMUY'))")
    out = subprocess.run([sys.executable, "-c", script], cwd=ROOT, capture_output=True,
                         text=True, check=True).stdout.strip()
    assert out == "0.5"
