"""MF-Tyre 6.1 / 6.2 files in the CLI and the explorer's session (the models themselves are
tested in tests/test_mf6x_*.py): detected as their own model, `check` naming it and its
pressure range, `eval` with the optional `p` and `phit` columns, `--model` forcing
another model, transient runs with the 6.x relaxation lengths, pressure in the curves.

Reads ../shared/tyre-files/tir6 and skips with the reason when it is absent.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math

import numpy as np
import pytest

from explorer.commands import check, transient
from explorer.commands import eval as eval_command
from explorer.compute import OperatingPoint, Settings, compute_curves
from explorer.session import Session
from models import load_tyre, registry
from models.errors import TyreFileError
from models.tir import detect_model, read_tir
from tests.conftest import SHARED

TIR6 = SHARED / "tyre-files" / "tir6"
MF61_FILE = TIR6 / "mfeval_mf61_example_pressure_turnslip_crlf.tir"
MF62_FILE = TIR6 / "mfeval_mf62_example_pressure_camber_radius_crlf.tir"
MF61, MF62 = registry.MF61.kind, registry.MF62.kind


@pytest.fixture(autouse=True)
def _tir6_files():
    if not (MF61_FILE.exists() and MF62_FILE.exists()):
        pytest.skip(f"MF 6.x example files not available in {TIR6}")


def run(module, *argv) -> int:
    parser = argparse.ArgumentParser(prog="tyre-explorer")
    sub = parser.add_subparsers(dest="command", required=True)
    module.register(sub)
    args = parser.parse_args([next(iter(sub.choices)), *map(str, argv)])
    return args.func(args)


def read_csv(text: str) -> list[dict[str, float]]:
    return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(io.StringIO(text))]


# --- detection and check ---------------------------------------------------------------
@pytest.mark.parametrize(("path", "kind"), [(MF61_FILE, MF61), (MF62_FILE, MF62)])
def test_tir6_files_are_their_own_model_and_use_mode_124_is_no_swift_hint(path, kind):
    detected, notes = detect_model(read_tir(path))
    assert detected == kind
    assert not any("SWIFT" in n for n in notes), notes  # both files have USE_MODE 124
    tyre = load_tyre(path)
    assert tyre.use_mode == 124 and not any("USE_MODE" in w for w in tyre.warnings)


def test_check_names_the_model_and_its_pressure_range(capsys):
    assert run(check, MF61_FILE, MF62_FILE) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith(f"{MF61_FILE.name}: MF-Tyre 6.1 |")
    assert lines[1].startswith(f"{MF62_FILE.name}: MF-Tyre 6.2 |")
    for line in lines:  # PRESMIN 200000, PRESMAX 400000, INFLPRES 260000 Pa in both
        assert "| pressure 200–400 kPa (INFLPRES 260 kPa) |" in line
    assert run(check, MF61_FILE, "--json") == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["model"] == MF61
    assert doc["pressure_range"] == {"min": 2e5, "max": 4e5, "default": 2.6e5, "unit": "Pa"}


def test_check_of_a_2002_model_has_no_pressure_range(capsys):
    assert run(check, MF61_FILE, "--model", "mf52") == 0
    assert "pressure" not in capsys.readouterr().out.split("|")[3]


# --- eval --------------------------------------------------------------------------------
def test_eval_reads_the_pressure_column_in_pascal(tmp_path):
    table = tmp_path / "in.csv"
    table.write_text("Fz,kappa,alpha,gamma,p\n"
                     "4000,0.05,0.05,0.01,200000\n4000,0.05,0.05,0.01,300000\n"
                     "4000,0.05,0.05,0.01,260000\n", encoding="utf-8")
    out = tmp_path / "out.csv"
    assert run(eval_command, MF61_FILE, "--input", table, "--output", out) == 0
    rows = read_csv(out.read_text(encoding="utf-8"))
    tyre = load_tyre(MF61_FILE)
    n = np.ones(3)
    r = tyre.evaluate(4000.0 * n, 0.05 * n, 0.05 * n, 0.01 * n, p=np.array([2e5, 3e5, 2.6e5]))
    for i, row in enumerate(rows):
        for q in ("Fx", "Fy", "Mz", "Mx", "My"):
            assert row[q] == float(r[q][i]), q  # the column, as Pa, reaches the model
    assert rows[0]["Fy"] != rows[1]["Fy"]  # the pressure enters
    at_inflation = tyre.evaluate(4000.0 * n, 0.05 * n, 0.05 * n, 0.01 * n)  # INFLPRES
    assert rows[2]["Fy"] == pytest.approx(float(at_inflation.Fy[2]), rel=1e-14)


def test_eval_turn_slip_switch_uses_the_phit_column(tmp_path):
    table = tmp_path / "in.csv"
    table.write_text("Fz,kappa,alpha,gamma,phit\n4000,0,0.03,0,0.2\n4000,0,0.03,0,0\n",
                     encoding="utf-8")
    out = tmp_path / "out.csv"
    assert run(eval_command, MF61_FILE, "--input", table, "--output", out,
               "--turn-slip") == 0
    rows = read_csv(out.read_text(encoding="utf-8"))
    tyre = load_tyre(MF61_FILE)
    on = tyre.evaluate(4000.0, 0.0, 0.03, 0.0, phit=np.array([0.2, 0.0]), turn_slip=True)
    assert [row["Mz"] for row in rows] == on.Mz.tolist()
    off = tyre.evaluate(4000.0, 0.0, 0.03, 0.0)
    assert rows[0]["Mz"] != float(off.Mz)  # φt = 0.2 1/m acts


def test_eval_phit_column_of_zeros_is_turn_slip_off(tmp_path):
    """As MFeval's mode 111: a φt column of zeros does not switch the turn-slip equations
    on (they move Fy and Mz even at φt = 0, through the spin of camber)."""
    table = tmp_path / "in.csv"
    table.write_text("Fz,kappa,alpha,gamma,phit\n4000,0.02,0.05,0.03,0\n", encoding="utf-8")
    out = tmp_path / "out.csv"
    assert run(eval_command, MF61_FILE, "--input", table, "--output", out) == 0
    row = read_csv(out.read_text(encoding="utf-8"))[0]
    tyre = load_tyre(MF61_FILE)
    off = tyre.evaluate(4000.0, 0.02, 0.05, 0.03)
    on = tyre.evaluate(4000.0, 0.02, 0.05, 0.03, phit=0.0, turn_slip=True)
    assert row["Mz"] == float(off.Mz) and row["Fy"] == float(off.Fy)
    assert float(on.Fy) != float(off.Fy)  # the switch, not the column, decides


def test_eval_nonzero_phit_without_the_switch_is_refused(tmp_path):
    table = tmp_path / "in.csv"
    table.write_text("Fz,kappa,alpha,gamma,phit\n4000,0,0.03,0,0\n4000,0,0.03,0,0.2\n",
                     encoding="utf-8")
    out = tmp_path / "out.csv"
    with pytest.raises(TyreFileError) as err:
        run(eval_command, MF61_FILE, "--input", table, "--output", out)
    assert str(err.value).startswith(f"{table}:3:") and "--turn-slip" in str(err.value)
    assert list(tmp_path.iterdir()) == [table]  # nothing written, no temporary left


@pytest.mark.parametrize(("name", "kind"), [("mf52", "MF-Tyre 5.2"), ("mf62", MF62),
                                            ("mf6x", "MF-Tyre 6.x as 5.2")])
def test_eval_model_forces_another_model(tmp_path, name, kind):
    table = tmp_path / "in.csv"
    table.write_text("Fz,kappa,alpha,gamma\n4000,0.05,0.05,0.01\n", encoding="utf-8")
    out = tmp_path / "out.csv"
    assert run(eval_command, MF61_FILE, "--input", table, "--output", out,
               "--model", name) == 0
    row = read_csv(out.read_text(encoding="utf-8"))[0]
    forced = load_tyre(MF61_FILE, model=kind)
    assert forced.model == kind
    assert row["Fy"] == pytest.approx(float(forced.evaluate(4000.0, 0.05, 0.05, 0.01).Fy),
                                      rel=1e-14)
    own = load_tyre(MF61_FILE).evaluate(4000.0, 0.05, 0.05, 0.01)
    # 6.2's force equations are 6.1's (only the loaded radius differs); 5.2's are not
    same = row["Fy"] == pytest.approx(float(own.Fy), rel=1e-14)
    assert same == (kind == MF62)


def test_mf62_as_mf61_drops_the_camber_loaded_radius():
    """FITTYP is fixed by the model: the 6.2 file as 6.1 has the 6.1 loaded radius."""
    as_61 = load_tyre(MF62_FILE, model="mf61").evaluate(4000.0, 0.0, 0.0, 0.05)
    own = load_tyre(MF62_FILE).evaluate(4000.0, 0.0, 0.0, 0.05)
    assert float(as_61.Fy) == float(own.Fy)  # the force equations are the same
    assert float(as_61["Rl"]) != float(own["Rl"])


# --- transient ----------------------------------------------------------------------------
def test_transient_runs_with_the_6x_relaxation_length(tmp_path, capsys):
    out = tmp_path / "run.csv"
    assert run(transient, MF61_FILE, "--manoeuvre", "step-alpha", "--fz", "4000",
               "--output", out) == 0
    err = capsys.readouterr().err
    tyre = load_tyre(MF61_FILE)
    sigma = float(tyre.evaluate(4000.0, 0.0, 0.0, 0.0)["sigma_alpha"])  # |Kya/Cy| (19)
    assert sigma > 0.05
    assert f"σ = {sigma:.4g} m" in err, err
    assert "USE_MODE 14" in err  # the file's 124: steady part 4, made transient
    assert "INFLPRES = 260 kPa" in err


# --- the explorer's curves -----------------------------------------------------------------
def test_session_of_a_6x_file_offers_the_registrys_models():
    session = Session.from_file(MF61_FILE)
    assert session.model == MF61
    assert session.model_labels() == ["MF-Tyre 6.1", "MF-Tyre 6.2", "MF-Tyre 5.2"]
    session.set_model("MF-Tyre 5.2")
    session.set_point(p=3e5)  # a 5.2 tyre takes no pressure: the curves ignore it
    assert np.isfinite(session.curves(plots=["Fy_alpha"]).plots["Fy_alpha"].current.y).all()


def test_the_pressure_of_the_point_enters_every_curve():
    tyre = load_tyre(MF61_FILE)
    point = OperatingPoint(Fz=4000.0, alpha=math.radians(2.0), Vx=16.0)
    default = compute_curves(tyre, tyre, point, Settings(), plots=["Fy_alpha", "Fx_kappa"])
    low = compute_curves(tyre, tyre, OperatingPoint(Fz=4000.0, alpha=math.radians(2.0),
                                                    Vx=16.0, p=2e5),
                         Settings(), plots=["Fy_alpha", "Fx_kappa"])
    alpha = default.plots["Fy_alpha"].x * math.pi / 180.0
    expected = tyre.evaluate(4000.0, 0.0, alpha, 0.0, 16.0, p=2e5).Fy
    np.testing.assert_allclose(low.plots["Fy_alpha"].current.y, expected, rtol=0, atol=1e-9)
    at_inflation = tyre.evaluate(4000.0, 0.0, alpha, 0.0, 16.0).Fy
    np.testing.assert_allclose(default.plots["Fy_alpha"].current.y, at_inflation, atol=1e-9)
    assert not np.allclose(low.plots["Fx_kappa"].current.y,
                           default.plots["Fx_kappa"].current.y)


def test_pressure_family_is_the_curves_at_presmin_inflpres_presmax():
    tyre = load_tyre(MF62_FILE)
    point = OperatingPoint(Fz=4000.0, kappa=0.02, alpha=math.radians(1.0), Vx=16.0)
    curves = compute_curves(tyre, tyre, point, Settings(pressure_family=True, load_family=True),
                            plots=["Fy_alpha", "Fy_gamma"])
    plot = curves.plots["Fy_alpha"]
    labels = [s.label for s in plot.series if s.role == "family"]
    assert labels[-3:] == ["p = 200 kPa", "p = 260 kPa", "p = 400 kPa"]
    alpha = plot.x * math.pi / 180.0
    for label, p in zip(labels[-3:], (2e5, 2.6e5, 4e5), strict=True):
        expected = tyre.evaluate(4000.0, 0.02, alpha, 0.0, 16.0, p=p).Fy
        np.testing.assert_allclose(plot.series_named(label).y, expected, atol=1e-9)
    gamma_labels = [s.label for s in curves.plots["Fy_gamma"].series if s.role == "family"]
    assert "p = 400 kPa" in gamma_labels


def test_turn_slip_setting_reaches_the_model():
    tyre = load_tyre(MF61_FILE)
    point = OperatingPoint(Fz=4000.0, alpha=math.radians(2.0), Vx=16.0, phit=0.1)
    off = compute_curves(tyre, tyre, point, Settings(), plots=["Mz_alpha"])
    on = compute_curves(tyre, tyre, point, Settings(turn_slip=True), plots=["Mz_alpha"])
    alpha = on.plots["Mz_alpha"].x * math.pi / 180.0
    expected = tyre.evaluate(4000.0, 0.0, alpha, 0.0, 16.0, phit=0.1, turn_slip=True).Mz
    np.testing.assert_allclose(on.plots["Mz_alpha"].current.y, expected, atol=1e-9)
    assert not np.allclose(on.plots["Mz_alpha"].current.y, off.plots["Mz_alpha"].current.y)


# --- the teaching view's pressure factors -------------------------------------------------
def test_teaching_pressure_factors_are_the_models_own_ratios():
    """Each factor written out equals the model's quantity at p over the same at NOMPRES
    (κ = α = γ = 0, so ζ = 1 and only the pressure differs)."""
    from explorer.teaching_pressure import FACTORS, pressure_factor, pressure_markdown

    tyre = load_tyre(MF61_FILE)
    point = OperatingPoint(Fz=4000.0, p=2.2e5, Vx=16.0)
    curves = compute_curves(tyre, tyre, point, Settings(), plots=["teach_Fy"])
    dpi = curves.point["dpi"]
    assert dpi == pytest.approx((2.2e5 - 2.6e5) / 2.6e5, rel=1e-12)
    at_p = tyre.evaluate(4000.0, 0.0, 0.0, 0.0, 16.0, p=2.2e5)
    at_0 = tyre.evaluate(4000.0, 0.0, 0.0, 0.0, 16.0, p=tyre.params["NOMPRES"])
    quantity = {"(4.E13)": "mux", "(4.E15)": "Kx", "(4.E23)": "muy", "(4.E30)": "Kyg0",
                "(A60)": "Dt"}
    for what, eq, terms, sign in FACTORS:
        if eq in quantity:
            name = quantity[eq]
            ratio = float(at_p[name]) / float(at_0[name])
            assert pressure_factor(tyre.params, terms, sign, dpi) == pytest.approx(
                ratio, rel=1e-9), what
    text = pressure_markdown(curves.point, tyre.params)
    assert "p = 220.0 kPa" in text and "(4.E25)" in text
    plain = load_tyre(MF61_FILE, model="mf52")
    plain_curves = compute_curves(plain, plain, point, Settings(), plots=["teach_Fy"])
    assert pressure_markdown(plain_curves.point, plain.params) == ""


def test_a_file_without_a_pressure_range_says_what_the_slider_offers(tmp_path, capsys):
    text = MF61_FILE.read_bytes().decode("latin-1")
    kept = [line for line in text.splitlines(keepends=True)
            if not line.startswith(("PRESMIN", "PRESMAX"))]
    path = tmp_path / "no_range.tir"
    path.write_bytes("".join(kept).encode("latin-1"))
    tyre = load_tyre(path)
    assert tyre.spec.pressure_range(tyre.params) == (1.3e5, 3.9e5, 2.6e5)  # ±50 % of 260
    assert "no valid PRESMIN/PRESMAX" in tyre.spec.pressure_range_note(tyre.params)
    assert load_tyre(MF61_FILE).spec.pressure_range_note(load_tyre(MF61_FILE).params) is None
    assert run(check, path) == 0
    line = capsys.readouterr().out
    assert ("pressure 130–390 kPa (INFLPRES 260 kPa) (no valid PRESMIN/PRESMAX in the file "
            "(the model sets no pressure limit): ±50% of INFLPRES offered)") in line


def test_eval_refuses_a_pressure_that_is_not_positive(tmp_path):
    from models.errors import TyreFileError

    table = tmp_path / "in.csv"
    table.write_text("Fz,kappa,alpha,gamma,p\n4000,0,0.1,0,2e5\n4000,0,0.1,0,0\n",
                     encoding="utf-8")
    with pytest.raises(TyreFileError, match="not a positive pressure") as err:
        run(eval_command, MF61_FILE, "--input", table, "--output", tmp_path / "o.csv")
    assert err.value.line == 3 and err.value.key == "p"
