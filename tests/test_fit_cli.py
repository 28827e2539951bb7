"""`tyre-explorer data` and `tyre-explorer fit`: summaries, fitted files, exit status 2."""

from __future__ import annotations

import json

import pytest

from explorer.cli import main
from models import load_tyre
from tests.conftest import PRESETS

CAR = str(PRESETS / "tyres" / "mf52_205_60R15_car.tir")
TDX = str(PRESETS / "data" / "synthetic_205_60R15.tdx")
CSV = str(PRESETS / "data" / "synthetic_205_60R15.csv")


def test_data_summary_text_and_json(capsys):
    assert main(["data", TDX]) == 0
    out = capsys.readouterr().out
    assert "6923 rows" in out and "steady-state groups: 12" in out
    assert "pure-fy        yes" in out and "SLIPANGL [deg]" in out
    assert main(["data", CSV, "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["rows"] == 6923 and len(info["groups"]) == 12
    assert {f["mode"] for f in info["fits"] if f["supported"]} >= {"pure-fx", "pure-fy"}
    assert info["channels"]["alpha"]["source"] == "SA [deg]"


def test_shipped_tydex_and_csv_hold_the_same_data():
    from models.measured import read_data

    a, b = read_data(TDX), read_data(CSV)
    for key in ("alpha", "kappa", "Fz", "Fy", "Mz"):
        assert a[key] == pytest.approx(b[key], rel=1e-5, abs=1e-4), key
    assert "SYNTHETIC DATA" in a.comments


def test_fit_writes_the_tyre_and_the_report(tmp_path, capsys):
    out, report = tmp_path / "fitted.tir", tmp_path / "report.json"
    assert main(["fit", CAR, "--data", TDX, "--mode", "pure-fy", "--lambdas",
                 "--output", str(out), "--report", str(report)]) == 0
    err = capsys.readouterr().err
    assert "fit pure-fy: converged" in err and "LMUY" in err
    fitted = load_tyre(out)
    data = json.loads(report.read_text())
    values = {p["key"]: p["value"] for p in data["parameters"]}
    assert fitted.params["LMUY"] == values["LMUY"]
    # the data's tyre has LMUY 0.92 and PDY1 −1.05 (the preset −0.99006): μy scaled by
    # 0.92·1.05/0.99006 = 0.976 at nominal load
    assert values["LMUY"] == pytest.approx(0.92 * 1.05 / 0.99006, abs=0.01)
    ch = data["channels"]["Fy"]
    assert ch["rms_after"] < ch["rms_before"]
    assert all(p["standard_error"] > 0 for p in data["parameters"])


def test_fit_joint_params(tmp_path, capsys):
    out = tmp_path / "f.tir"
    assert main(["fit", CAR, "--data", CSV, "--params", "LMUX,LMUY", "-o", str(out)]) == 0
    err = capsys.readouterr().err
    assert "fit joint" in err and "Fx:" in err and "Fy:" in err


@pytest.mark.parametrize(("args", "words"), [
    (["data", "missing.tdx"], "missing.tdx: cannot read the file"),
    (["fit", CAR, "--data", TDX, "-o", "x.tir"], "give --mode"),
    (["fit", CAR, "--data", TDX, "--mode", "pure-fy", "--params", "PXQ1", "-o", "x.tir"],
     "unknown parameter 'PXQ1'"),
    (["fit", CAR, "--data", TDX, "--mode", "pure-fy", "--convention", "sae", "-o", "x.tir"],
     "probably SAE"),
])
def test_bad_input_exits_2(tmp_path, monkeypatch, capsys, args, words):
    monkeypatch.chdir(tmp_path)
    assert main(args) == 2
    assert words in capsys.readouterr().err
    assert not (tmp_path / "x.tir").exists()
