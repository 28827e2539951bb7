"""The one parameter-set checker (models/param_checks.py) and strict numbers, through the
API, `check`, `eval` and a GUI upload."""

from __future__ import annotations

import numpy as np
import pytest

from explorer.cli import main
from explorer.session import Session
from models import load_tyre, param_checks
from models.errors import TyreFileError
from models.schema import ModelKind
from tests.conftest import PRESETS

CAR = PRESETS / "tyres" / "mf52_205_60R15_car.tir"
TEXT = CAR.read_text()


def _with(key: str, value: str) -> bytes:
    lines = TEXT.splitlines(keepends=True)
    for i, line in enumerate(lines):
        if line.split("=")[0].strip() == key:
            lines[i] = f"{key} = {value}\n"
            return "".join(lines).encode()
    raise AssertionError(f"{key} not in the preset")


def _line_of(key: str) -> int:
    return next(i for i, line in enumerate(TEXT.splitlines(), 1)
                if line.split("=")[0].strip() == key)


@pytest.mark.parametrize("text", ["0,8", "1.2.3", "nan", "inf", "-inf", "0x10", "four",
                                  "1_0", "\u0661", "'abc'", "0.8 0.9"])
def test_an_unreadable_value_the_model_uses_is_refused(text: str) -> None:
    with pytest.raises(TyreFileError) as err:
        load_tyre(_with("PDY1", text), name="t.tir")
    e = err.value
    assert (e.file, e.line, e.section, e.key) == ("t.tir", _line_of("PDY1"),
                                                  "LATERAL_COEFFICIENTS", "PDY1")
    assert "--lenient" in str(e)


def test_the_decimal_comma_is_named() -> None:
    with pytest.raises(TyreFileError, match="decimal comma"):
        load_tyre(_with("PDY1", "0,8"), name="t.tir")


def test_lenient_loads_and_lists_the_substitution() -> None:
    tyre = load_tyre(_with("PDY1", "0,8"), name="t.tir", strict=False)
    default = load_tyre(CAR.read_bytes().replace(b"PDY1", b"XPDY1", 1)).params["PDY1"]
    assert tyre.params["PDY1"] == default
    said = [w for w in tyre.warnings if "lenient" in w and "PDY1" in w]
    assert said and f"default {default!r}" in said[0]
    assert tyre.with_params(LMUY=0.9).warnings.count(said[0]) == 1  # kept through edits


def test_an_empty_value_stays_absent_with_its_default_and_a_warning() -> None:
    tyre = load_tyre(_with("PDY1", ""), name="t.tir")
    assert any("PDY1" in w and "empty value" in w for w in tyre.warnings)


def test_a_garbled_key_the_model_does_not_use_stays_a_warning() -> None:
    # ASPECT_RATIO is informational (no equation reads it)
    tyre = load_tyre(_with("ASPECT_RATIO", "six"), name="t.tir")
    assert any("ASPECT_RATIO" in w and "not a number" in w for w in tyre.warnings)


@pytest.mark.parametrize(("key", "value", "match"), [
    ("FZMIN", "20000", "FZMIN = 20000 is above FZMAX"),
    ("KPUMIN", "2", "KPUMIN = 2 is above KPUMAX"),
    ("FNOMIN", "-1", "nominal load must be positive"),
    ("FNOMIN", "0", "nominal load must be positive"),
    ("UNLOADED_RADIUS", "0", "unloaded radius must be positive"),
    ("FNOMIN", "1e308", "overflow"),
    ("USE_MODE", "124", "Table 18"),
    ("USE_MODE", "4.5", "integer"),
])
def test_sets_that_cannot_be_right_are_refused(key: str, value: str, match: str) -> None:
    with pytest.raises(TyreFileError, match=match) as err:
        load_tyre(_with(key, value), name="t.tir")
    assert err.value.key == key and err.value.line == _line_of(key)


def test_the_overflow_names_the_cause() -> None:
    with pytest.raises(TyreFileError, match=r"FNOMIN = 1e\+308"):
        load_tyre(_with("FNOMIN", "1e308"), name="t.tir")


def test_use_mode_by_the_model_s_own_definition() -> None:
    assert param_checks.use_mode_error(124, ModelKind.MF6X) is None
    assert param_checks.use_mode_error(14, ModelKind.MF6X) is None
    assert param_checks.use_mode_error(5, ModelKind.MF6X) is None  # turn slip
    assert param_checks.use_mode_error(16, ModelKind.MF6X) is not None
    assert param_checks.use_mode_error(144, ModelKind.MF6X) is not None
    assert param_checks.use_mode_error(5, ModelKind.MF52) is not None
    assert param_checks.use_mode_error(-24, ModelKind.SWIFT10) is None


def test_one_checker_for_check_eval_and_the_gui(tmp_path, capsys) -> None:
    bad = tmp_path / "bad.tir"
    bad.write_bytes(_with("FZMIN", "20000"))
    assert main(["check", str(bad)]) == 2
    check_err = capsys.readouterr().err.strip()
    points = tmp_path / "in.csv"
    points.write_text("Fz,kappa,alpha,gamma\n4000,0,0,0\n")
    assert main(["eval", str(bad), "-i", str(points), "-o", str(tmp_path / "o.csv")]) == 2
    eval_err = capsys.readouterr().err.strip()
    assert check_err.endswith(eval_err.split(":", 1)[1])  # the same message
    session = Session.from_file(CAR)
    with pytest.raises(TyreFileError, match="FZMIN = 20000 is above FZMAX"):
        session.load(bad.read_bytes(), "bad.tir")
    assert session.tyre.document.name == CAR.name
    assert main(["check", "--lenient", str(bad)]) == 0
    assert main(["eval", "--lenient", str(bad), "-i", str(points),
                 "-o", str(tmp_path / "o.csv")]) == 0
    err = capsys.readouterr().err
    assert "check -v --lenient" in err  # the command that lists them
    assert main(["check", "-v", "--lenient", str(bad)]) == 0
    assert "FZMIN = 20000 is above FZMAX" in capsys.readouterr().out


def test_the_checker_costs_little_at_load() -> None:
    tyre = load_tyre(CAR)
    assert param_checks.finite_outputs(tyre) == []
    r = tyre.evaluate(np.array([4000.0]), 0.0, 0.0, 0.0)
    assert np.isfinite(r["Fy"]).all()


@pytest.mark.parametrize(("key", "value"), [("LONGVL", "0"), ("PDY1", ""), ("ASPECT_RATIO", "six")])
def test_check_v_lists_what_eval_counts(key: str, value: str, tmp_path, capsys) -> None:
    """eval says "N warning(s) (tyre-explorer check -v ... lists them)": check -v lists N."""
    import re

    tyre = tmp_path / "t.tir"
    tyre.write_bytes(_with(key, value))
    points = tmp_path / "in.csv"
    points.write_text("Fz,kappa,alpha,gamma\n4000,0,0.1,0\n")
    assert main(["eval", str(tyre), "-i", str(points), "-o", str(tmp_path / "o.csv")]) == 0
    said = re.search(r"(\d+) warning\(s\) reading the tyre \(tyre-explorer check -v ",
                     capsys.readouterr().err)
    assert said is not None
    assert main(["check", "-v", str(tyre)]) == 0
    listed = [line for line in capsys.readouterr().out.splitlines() if line.startswith("    ")]
    assert len(listed) == int(said.group(1)), listed
