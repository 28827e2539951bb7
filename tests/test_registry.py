"""The model registry: every place that needs a model asks it (models/registry.py).

A toy model registered here — nothing else changed — appears in ``check``, in ``eval
--model``, in the session's model list and (tests/browser/test_registry_gui.py) in the
GUI's model dropdown. The toy is the MF-Tyre 5.2 backend under another name, detected by
PROPERTY_FILE_FORMAT 'TOY-TYRE': what is tested is the wiring, not its physics.
"""

from __future__ import annotations

import argparse
import csv
import io
from pathlib import Path

import numpy as np
import pytest

from explorer.commands import check
from explorer.commands import eval as eval_command
from explorer.session import Session
from models import load_tyre, registry
from models.errors import TyreFileError
from models.registry import FORMAT, Indication, ModelSpec
from models.schema import ModelKind
from models.tir import detect_model, read_tir
from tests.conftest import MANUAL_TYRE

TOY_KIND = "Toy-Tyre 0.1"


def _detect_toy(doc) -> list[Indication]:
    fmt = doc.value("PROPERTY_FILE_FORMAT")
    if isinstance(fmt, str) and fmt.strip().upper() == "TOY-TYRE":
        return [Indication(FORMAT, f"PROPERTY_FILE_FORMAT {fmt!r}")]
    return []


def toy_spec() -> ModelSpec:
    return ModelSpec(kind=TOY_KIND, label="Toy tyre (test)", cli_names=("toy",),
                     backend_module="models.mf52", tables=ModelKind.MF52,
                     detect=_detect_toy, evaluated_as=(ModelKind.MF52,))


@pytest.fixture
def toy():
    with registry.registered(toy_spec()) as spec:
        yield spec


def toy_file(tmp_path: Path) -> Path:
    text = MANUAL_TYRE.read_text(encoding="latin-1").replace("'SWIFT-TYRE'", "'TOY-TYRE'")
    path = tmp_path / "toy.tir"
    path.write_text(text, encoding="latin-1")
    return path


def run(module, *argv: str) -> int:
    """``tyre-explorer COMMAND ARGV...`` with only ``module``'s command registered."""
    parser = argparse.ArgumentParser(prog="tyre-explorer")
    sub = parser.add_subparsers(dest="command", required=True)
    module.register(sub)
    name = next(iter(sub.choices))
    args = parser.parse_args([name, *map(str, argv)])
    return args.func(args)


def test_the_toy_model_is_detected_and_named_by_check(toy, tmp_path, capsys):
    path = toy_file(tmp_path)
    assert detect_model(read_tir(path))[0] == TOY_KIND
    assert run(check, path) == 0
    line = capsys.readouterr().out.strip()
    assert line.startswith(f"toy.tir: {TOY_KIND} |"), line
    assert run(check, path, "--model", "mf52", "-v") == 0
    assert "read as MF-Tyre 5.2 (--model); detected Toy-Tyre 0.1" in capsys.readouterr().out


def test_eval_model_takes_the_toy_by_its_cli_name_and_lists_it(toy, tmp_path, capsys):
    table = tmp_path / "in.csv"
    table.write_text("Fz,kappa,alpha,gamma\n4000,0.05,0.1,0\n", encoding="utf-8")
    out = tmp_path / "out.csv"
    assert run(eval_command, MANUAL_TYRE, "--input", table, "--output", out,
               "--model", "toy") == 0
    row = next(csv.DictReader(io.StringIO(out.read_text(encoding="utf-8"))))
    expected = load_tyre(MANUAL_TYRE, model=ModelKind.MF52).evaluate(4000, 0.05, 0.1, 0)
    assert float(row["Fy"]) == float(expected.Fy)  # the toy is 5.2's backend
    capsys.readouterr()
    parser = argparse.ArgumentParser()
    sub = parser.add_subparsers()
    eval_command.register(sub)
    help_text = " ".join(sub.choices["eval"].format_help().split())
    assert "mf52, mc11, swift, mf61, mf62, mf6x, toy)" in help_text


def test_an_unknown_model_names_the_registered_ones(toy):
    with pytest.raises(TyreFileError, match=r"unknown model 'nope'; one of mf52, mc11, "
                                            r"swift, mf61, mf62, mf6x, toy"):
        registry.get("nope")


def test_the_session_lists_the_toy_and_switches_to_and_from_it(toy, tmp_path):
    session = Session.from_file(toy_file(tmp_path))
    assert session.detected_model == TOY_KIND
    assert session.model_choices() == (TOY_KIND, ModelKind.MF52)
    assert session.model_labels() == ["Toy tyre (test)", "MF-Tyre 5.2"]
    session.set_model("MF-Tyre 5.2")
    assert session.tyre.model == ModelKind.MF52
    session.set_model("Toy tyre (test)")  # the dropdown gives the label
    assert session.tyre.model == TOY_KIND and session.tyre.spec is toy
    curves = session.curves(plots=["Fy_alpha"])
    assert np.isfinite(curves.plots["Fy_alpha"].current.y).all()
    with pytest.raises(TyreFileError, match=r"cannot be evaluated as MF-MCTyre 1\.1"):
        session.set_model(ModelKind.MC11)


def test_registering_a_taken_name_is_refused(toy):
    with pytest.raises(ValueError, match="already registered"):
        registry.register(toy_spec())
    with pytest.raises(ValueError, match="already registered"):
        registry.register(ModelSpec(kind="Other", label="Other", cli_names=("mf52",),
                                    backend_module="models.mf52", tables=ModelKind.MF52))


def test_unregistered_the_toy_is_gone(tmp_path):
    with registry.registered(toy_spec()):
        pass
    assert TOY_KIND not in [s.kind for s in registry.specs()]
    assert detect_model(read_tir(toy_file(tmp_path)))[0] != TOY_KIND


# --- what the built-in specs say -------------------------------------------------------
def test_model_choices_of_the_2002_models():
    kinds = lambda k: [s.kind for s in registry.choices(k)]  # noqa: E731
    assert kinds(ModelKind.SWIFT10) == [ModelKind.SWIFT10, ModelKind.MF52, ModelKind.MC11]
    assert kinds(ModelKind.MF52) == [ModelKind.MF52, ModelKind.MC11]
    assert kinds(ModelKind.MC11) == [ModelKind.MC11, ModelKind.MF52]


def test_lookup_by_kind_label_and_cli_name_any_case():
    assert registry.get("SWIFT") is registry.get("swift10") is registry.get("SWIFT-Tyre 1.0")
    assert registry.get(" mc11 ").kind == ModelKind.MC11


def test_a_2002_model_refuses_pressure_and_turn_slip_rather_than_ignore_them():
    tyre = load_tyre(MANUAL_TYRE)
    with pytest.raises(TyreFileError, match="takes no inflation pressure"):
        tyre.evaluate(4000.0, 0.0, 0.1, 0.0, p=2.2e5)
    with pytest.raises(TyreFileError, match="has no turn slip"):
        tyre.evaluate(4000.0, 0.0, 0.1, 0.0, phit=0.1)


def test_three_digit_use_mode_is_no_swift_indication():
    doc = read_tir("[MODEL]\nUSE_MODE = 124\n[VERTICAL]\nFNOMIN = 4000\n")
    kind, notes = detect_model(doc)
    assert kind == registry.DEFAULT_KIND
    assert not any("SWIFT" in n for n in notes), notes
    doc = read_tir("[MODEL]\nUSE_MODE = 24\n[VERTICAL]\nFNOMIN = 4000\n")
    assert detect_model(doc)[0] == ModelKind.SWIFT10


def test_check_parameters_is_the_specs_callable(tmp_path):
    path = toy_file(tmp_path)
    spec = ModelSpec(kind="Checked toy", label="Checked toy", cli_names=("checked",),
                     backend_module="models.mf52", tables=ModelKind.MF52,
                     detect=_detect_toy,
                     check_parameters=lambda prepared, source=None: [f"{source}: looked"])
    with registry.registered(spec):
        assert "toy.tir: looked" in load_tyre(path, model="checked").warnings


def test_eval_refuses_a_pressure_column_for_a_model_without_pressure(tmp_path):
    table = tmp_path / "in.csv"
    table.write_text("Fz,kappa,alpha,gamma,p\n4000,0,0.1,0,220000\n", encoding="utf-8")
    with pytest.raises(TyreFileError, match=r"column 'p': SWIFT-Tyre 1\.0 does not take it"):
        run(eval_command, MANUAL_TYRE, "--input", table, "--output", tmp_path / "o.csv")
