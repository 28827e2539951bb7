"""`tyre-explorer envelope` and `tyre-explorer swift` end to end."""

from __future__ import annotations

import numpy as np

from explorer.cli import main
from tests.conftest import MANUAL_TYRE, PRESETS

CLEAT = PRESETS / "roads" / "cleat_10x50mm.rdf"


def test_envelope_writes_the_effective_road(tmp_path, capsys):
    out = tmp_path / "env.csv"
    code = main(["envelope", str(MANUAL_TYRE), "--road", str(CLEAT), "--fz", "4000",
                 "--output", str(out), "--increment", "0.01"])
    assert code == 0
    lines = out.read_text().splitlines()
    assert lines[0] == "x,road_z,basic_curve,w,beta"
    table = np.loadtxt(out, delimiter=",", skiprows=1)
    x, road_z, basic, w, beta = table.T
    assert np.all(np.diff(x) > 0)
    assert road_z.max() == 0.01 and basic.max() <= 0.01 + 1e-12
    assert 0.005 < w.max() < 0.01  # swallowed
    assert beta.max() > 0 > beta.min()
    assert "a = 53.5 mm" in capsys.readouterr().err


def test_swift_writes_a_run(tmp_path):
    out = tmp_path / "sim.csv"
    code = main(["swift", str(MANUAL_TYRE), "--road", str(CLEAT), "--speed", "10",
                 "--output", str(out), "--duration", "0.2", "--increment", "0.01",
                 "--use-mode", "21"])
    assert code == 0
    text = out.read_text().splitlines()
    meta = [line for line in text if line.startswith("#")]
    header = text[len(meta)].split(",")
    assert header[:6] == ["t", "x", "road_z", "w", "beta", "Fz"]
    table = np.loadtxt(out, delimiter=",", skiprows=len(meta) + 1)
    assert table.shape[0] == 201
    fz = table[:, header.index("Fz")]
    assert fz[0] == 4000.0 or abs(fz[0] - 4000.0) < 1e-6
    assert fz.max() > 5000.0


def test_swift_load_mode_and_bad_input(tmp_path, capsys):
    out = tmp_path / "sim.csv"
    assert main(["swift", str(MANUAL_TYRE), "--road", str(CLEAT), "--speed", "5",
                 "--output", str(out), "--duration", "0.05", "--load", "3000"]) == 0
    assert "axle load" in capsys.readouterr().err
    assert main(["swift", str(MANUAL_TYRE), "--road", str(CLEAT), "--speed", "5",
                 "--output", str(out), "--use-mode", "4"]) == 2
    assert "USE_MODE" in capsys.readouterr().err
    assert main(["envelope", str(MANUAL_TYRE), "--road", str(tmp_path / "missing.rdf")]) == 2
    assert "missing.rdf" in capsys.readouterr().err
