"""The typed parameter attributes generated from the tables (models.fields_gen): up to
date with the parameter tables and the schema, and a typo caught by the type checker."""

from __future__ import annotations

import importlib
from pathlib import Path

import pytest

from models import fields_gen

ROOT = Path(fields_gen.__file__).resolve().parent


@pytest.mark.parametrize("target", fields_gen.TARGETS, ids=lambda t: t.base)
def test_generated_module_is_up_to_date(target):
    """Fails when a key was added to a table without ``python -m models.fields_gen``."""
    written = (ROOT / target.output).read_text(encoding="utf-8")
    assert written == fields_gen.render(target), (
        f"models/{target.output} is out of date: run python -m models.fields_gen")


def test_check_mode_says_out_of_date(tmp_path, monkeypatch, capsys):
    assert fields_gen.main(["--check"]) == 0
    stale = fields_gen.Target("models.mf52.parameters", ("KEYS",), (), fields_gen.ModelKind.MF52,
                              "Stale", str(tmp_path / "stale.py"))
    (tmp_path / "stale.py").write_text("class Stale:\n    __slots__ = ()\n", encoding="utf-8")
    monkeypatch.setattr(fields_gen, "TARGETS", (stale,))
    monkeypatch.setattr(fields_gen, "ROOT", tmp_path)
    assert fields_gen.main(["--check"]) == 1
    assert "stale.py" in capsys.readouterr().err


def test_a_table_key_unknown_to_the_schema_is_refused(monkeypatch):
    import models.mf52.parameters as mf52

    monkeypatch.setattr(mf52, "KEYS", (*mf52.KEYS, "PCX11"))
    with pytest.raises(SystemExit, match="PCX11"):
        fields_gen.render(fields_gen.TARGETS[0])


@pytest.mark.parametrize("target", fields_gen.TARGETS, ids=lambda t: t.base)
def test_declared_attributes_are_the_runtime_ones(target):
    module = importlib.import_module(target.module)
    fields = importlib.import_module("models." + target.output[:-3].replace("/", "."))
    declared = set(getattr(fields, target.base).__annotations__)
    runtime = {key for name in target.tables + target.derived for key in getattr(module, name)}
    assert declared == runtime


SNIPPET = """
from models.mf52.parameters import MF52Parameters
from models.mf6x.parameters import MF6Parameters
from models.mfmc.params import Prepared

def read(a: MF52Parameters, b: MF6Parameters, c: Prepared) -> float:
    ok = a.PCX1 + b.PPX1 + c.PCY2 + a.Fz0s + c.Fz0s
    flag: bool = b.is_62
    return ok + a.PCX11 + b.PPX9 + c.PCY22 + float(flag)
"""


@pytest.mark.slow
def test_mypy_catches_a_typo_in_a_parameter_name(tmp_path):
    api = pytest.importorskip("mypy.api")
    snippet = tmp_path / "typo.py"
    snippet.write_text(SNIPPET, encoding="utf-8")
    out, err, status = api.run([str(snippet), "--cache-dir", str(tmp_path / "cache"),
                                "--follow-imports=silent", "--no-error-summary",
                                "--config-file", str(ROOT.parent / "pyproject.toml")])
    errors = [line for line in out.splitlines() if line.startswith(str(snippet))]
    assert status == 1, out + err
    assert len(errors) == 3, out
    assert '"MF52Parameters" has no attribute "PCX11"' in errors[0]
    assert '"MF6Parameters" has no attribute "PPX9"' in errors[1]
    assert '"Prepared" has no attribute "PCY22"' in errors[2]
