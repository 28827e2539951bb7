"""Reading measured data: TYDEX 1.3 (and back), CSV/TSV, MATLAB; units, conventions, errors."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.io

from models.errors import TyreFileError
from models.measured import read_data, read_tydex, write_tydex
from models.measured.data import MeasuredData, finalise, to_iso
from models.measured.tydex import channel_value
from tests.conftest import SHARED

DEG = math.pi / 180


def _channels(n: int = 50) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(7)
    return {"alpha": np.linspace(-0.2, 0.2, n), "kappa": rng.uniform(-0.1, 0.1, n),
            "gamma": np.full(n, 0.03), "Fz": 4000 + rng.normal(0, 50, n),
            "Fx": rng.normal(0, 900, n), "Fy": rng.normal(0, 3000, n),
            "Mx": rng.normal(0, 5, n), "My": rng.normal(-10, 1, n),
            "Mz": rng.normal(0, 60, n), "Vx": np.full(n, 16.7),
            "time": np.arange(n) * 0.02, "run": np.ones(n)}


# --- TYDEX -----------------------------------------------------------------------------
def test_tydex_written_and_read_back_equal():
    data = finalise("rig.tdx", _channels(), constants={"pressure": 2.2e5},
                    comments="! a comment", header={"SUPPLIER": "lab"})
    data = MeasuredData(data.name, data.channels, constant={"pressure": 2.2e5},
                        comments="a comment", header={"SUPPLIER": "lab"},
                        blocks={"MODELDEFINITION": "FITTYP   fit type   6"})
    text = write_tydex(data)
    back = read_tydex(text.encode(), name="back.tdx")
    assert set(back.channels) == set(data.channels)
    for key, values in data.channels.items():
        np.testing.assert_allclose(back[key], values, rtol=1e-15, atol=1e-15, err_msg=key)
    assert back.constant == {"pressure": 2.2e5}
    assert back.header["SUPPLIER"] == "lab" and back.header["COORDSYS"] == "W-axis"
    assert "a comment" in back.comments
    assert back.blocks["MODELDEFINITION"].strip() == "FITTYP   fit type   6"
    assert back.warnings == ()


def _tdx(channels: str, rows: str, header: str = "COORDSYS  Coordinate system"
         "                       W-axis\n", constants: str = "") -> bytes:
    return ("**HEADER\n" + header + "**COMMENTS\n! test\n**CONSTANTS\n" + constants
            + "**MEASURCHANNELS\n" + channels + "**MEASURDATA\n" + rows + "**END\n").encode()


def _ch(name: str, unit: str, rest: str = "") -> str:
    return f"{name:<10}{'description':<30}{unit:<10}{rest}\n"


def test_tydex_factor_and_offsets_applied():
    # value = (raw − measurement offset) · factor + physical offset, in the channel's unit
    body = _tdx(_ch("SLIPANGL", "deg") + _ch("FYW", "kN", "0.5 2 0.1")
                + _ch("MZW", "Nm", "-1"), "1 10 3\n-2 4 -5\n",
                constants=_ch("FZW", "kN", "4.2") + _ch("INFLPRES", "kPa", "230"))
    data = read_tydex(body, name="f.tdx")
    np.testing.assert_allclose(data["Fy"], [(10 - 2) * 0.5e3 + 100, (4 - 2) * 0.5e3 + 100])
    np.testing.assert_allclose(data["Mz"], [-3.0, 5.0])  # factor −1, no offsets
    np.testing.assert_allclose(data["alpha"], [1 * DEG, -2 * DEG])
    np.testing.assert_allclose(data["Fz"], [4200.0, 4200.0])  # a constant for the channel
    assert data.constant == {"Fz": 4200.0, "pressure": 230e3}
    assert channel_value(np.array([3.0]), 2.0, 1.0, 0.5)[0] == 4.5


@pytest.mark.parametrize(("body", "line", "words"), [
    (_tdx(_ch("SLIPANGL", "deg") + _ch("FZW", "N"), "1 4000\n2\n"), 11, "1 values"),
    (_tdx(_ch("SLIPANGL", "deg") + _ch("FZW", "N"), "1 4000\nx 4000\n"), 11, "'x'"),
    (_tdx(_ch("SLIPANGL", "furlong") + _ch("FZW", "N"), "1 4000\n"), 7, "'furlong'"),
    (_tdx(_ch("SLIPANGL", "N") + _ch("FZW", "N"), "1 4000\n"), 7, "angle"),
    (_tdx(_ch("SLIPANGL", "deg") + _ch("FZW", "N", "1 x"), "1 4000\n"), 8, "'x'"),
    (_tdx(_ch("SLIPANGL", "deg") + _ch("FZW", "N"), "1 4000\n",
          header="COORDSYS  Coordinate system                       C-axis\n"), 2, "W-axis"),
])
def test_tydex_bad_input_names_file_and_line(body, line, words):
    with pytest.raises(TyreFileError) as err:
        read_tydex(body, name="bad.tdx")
    assert err.value.line == line, str(err.value)
    assert str(err.value).startswith(f"bad.tdx:{line}:")
    assert words in str(err.value)


def test_tydex_missing_blocks_and_coordsys():
    with pytest.raises(TyreFileError, match="no \\*\\*MEASURDATA"):
        read_tydex(b"**HEADER\n**MEASURCHANNELS\n" + _ch("FZW", "N").encode(), name="x")
    data = read_tydex(_tdx(_ch("FZW", "N"), "4000\nNOTAVAIL\n4100\n", header=""), name="x")
    assert any("no COORDSYS" in w for w in data.warnings)
    assert data.dropped_nan == 1 and len(data) == 2
    assert any("1 row(s)" in w for w in data.warnings)
    assert data.assumed == {"kappa": 0.0, "alpha": 0.0, "gamma": 0.0}
    # comments, blank and white lines among the rows: skipped, each row keeps its line
    data = read_tydex(_tdx(_ch("FZW", "N"), "4000\n\n! note\n   \n4100\nnotavail\n\n"),
                      name="x")
    np.testing.assert_array_equal(data["Fz"], [4000.0, 4100.0])
    np.testing.assert_array_equal(data.lines, [9, 13])


# --- CSV / TSV -------------------------------------------------------------------------
def test_csv_with_units_row_converts_to_si():
    text = ("SA,SL,IA,FZ,FX,FY,MZ,MX,V,P,ET\n"
            "deg,-,deg,N,N,N,N-m,N-m,kph,kPa,s\n"
            "2,0.1,1,4000,100,-2000,30,5,72,220,0.5\n"
            "-4,0,0,3000,0,1500,-20,-3,72,230,1.0\n")
    data = read_data(text.encode(), name="rig.csv")
    np.testing.assert_allclose(data["alpha"], [2 * DEG, -4 * DEG])
    np.testing.assert_allclose(data["gamma"], [1 * DEG, 0.0])
    np.testing.assert_allclose(data["Vx"], [20.0, 20.0])
    np.testing.assert_allclose(data["pressure"], [220e3, 230e3])
    np.testing.assert_allclose(data["Mz"], [30.0, -20.0])
    assert data.source_units["alpha"] == "SA [deg]"
    assert data.warnings == ()


def test_tsv_and_whitespace_and_mapping():
    tsv = "LOAD\tANGLE\tLAT\nkN\trad\tkN\n4\t0.1\t-2.5\n"
    mapping = "Fz=LOAD,alpha=ANGLE,Fy=LAT"
    data = read_data(tsv.encode(), name="m.tsv", mapping=mapping)
    assert data["Fz"][0] == 4000.0 and data["Fy"][0] == -2500.0 and data["alpha"][0] == 0.1
    data = read_data(b"a b\n4 0.1\n", name="w.txt", mapping="Fz=a:kN,alpha=b:deg")
    assert data["Fz"][0] == 4000.0 and data["alpha"][0] == pytest.approx(0.1 * DEG)
    with pytest.raises(TyreFileError, match="no column 'NOPE'"):
        read_data(b"a,b\n1,2\n", name="m.csv", mapping="Fz=NOPE")
    with pytest.raises(TyreFileError, match="unknown channel 'force'"):
        read_data(b"a,b\n1,2\n", name="m.csv", mapping="force=a")


def test_csv_project_names_are_si_and_rig_names_without_unit_are_said():
    data = read_data(b"Fz,alpha\n4000,0.1\n", name="si.csv")
    assert data["alpha"][0] == 0.1 and data.warnings[-1].endswith("assumed")
    data = read_data(b"FZ,SA\n4000,2\n", name="rig.csv")
    assert data["alpha"][0] == pytest.approx(2 * DEG)
    assert any("column SA has no unit: deg assumed" in w for w in data.warnings)


@pytest.mark.parametrize(("text", "line", "words"), [
    (b"FZ,SA\nN,deg\n4000,1\n4000,x\n", 4, "'x' is not a number"),
    (b"FZ,SA\nN,deg\n4000,1\n4000\n", 4, "1 cells, the header has 2"),
    (b"FZ,SA\nN,parsec\n4000,1\n", 2, "'parsec'"),
    (b"FZ,SA\nN,deg\n", 1, "no data rows"),
    (b"WHAT,EVER\n1,2\n", 1, "no known column"),
    (b"FZ,SA\nN,deg\n4000,\xff\n", 3, "UTF-8"),
])
def test_csv_bad_input_names_file_and_line(text, line, words):
    with pytest.raises(TyreFileError) as err:
        read_data(text, name="bad.csv")
    assert err.value.line == line, str(err.value)
    assert words in str(err.value)


def test_csv_nan_rows_dropped_with_count():
    data = read_data(b"FZ,SA,FY\nN,deg,N\n4000,1,100\n4000,,200\nnan,2,3\n4000,3,300\n",
                     name="n.csv")
    assert len(data) == 2 and data.dropped_nan == 2
    np.testing.assert_allclose(data["Fy"], [100, 300])
    np.testing.assert_array_equal(data.lines, [3, 6])


def test_shared_malformed_csv_are_read_or_refused(tmp_path):
    folder = SHARED / "malformed" / "csv"
    if not folder.is_dir():
        pytest.skip(f"malformed inputs not available: {folder} is absent")
    for path in sorted(folder.glob("*.csv")):
        try:
            data = read_data(path)
        except TyreFileError as err:
            assert str(err).startswith(str(path)), str(err)
            continue
        for key in ("Fz", "kappa", "alpha", "gamma"):
            assert np.all(np.isfinite(data[key])), (path, key)


# --- MATLAB ----------------------------------------------------------------------------
def test_mat_v5_read_and_v73_refused(tmp_path):
    path = tmp_path / "run.mat"
    scipy.io.savemat(path, {"SA": np.array([1.0, -2.0]), "FZ": np.array([4000.0, 4100.0]),
                            "FY": np.array([-500.0, 900.0]), "note": "text"})
    data = read_data(path)
    np.testing.assert_allclose(data["alpha"], [1 * DEG, -2 * DEG])  # rig names: deg
    np.testing.assert_allclose(data["Fy"], [-500.0, 900.0])
    data = read_data(path, mapping="alpha=SA:rad")
    np.testing.assert_allclose(data["alpha"], [1.0, -2.0])
    v73 = tmp_path / "big.mat"
    v73.write_bytes(b"MATLAB 7.3 MAT-file, Platform: GLNXA64" + b" " * 474 + b"\x89HDF\r\n")
    with pytest.raises(TyreFileError, match=r"v7\.3 \(HDF5\)"):
        read_data(v73)
    bad = tmp_path / "short.mat"
    scipy.io.savemat(bad, {"SA": np.array([1.0, 2.0]), "FZ": np.array([1.0])})
    with pytest.raises(TyreFileError, match=r"FZ has 1 values|SA has 2 values"):
        read_data(bad)


# --- sign conventions --------------------------------------------------------------------
def test_sae_conversion_flips_y_and_z_quantities_only():
    ch = {"alpha": np.array([0.1]), "kappa": np.array([0.05]), "gamma": np.array([0.02]),
          "Fz": np.array([-4000.0]), "Fx": np.array([300.0]), "Fy": np.array([-900.0]),
          "Mx": np.array([5.0]), "My": np.array([-8.0]), "Mz": np.array([40.0])}
    iso = finalise("sae.csv", dict(ch), convention="sae")
    assert iso["Fz"][0] == 4000.0 and iso["alpha"][0] == -0.1 and iso["Fy"][0] == 900.0
    assert iso["My"][0] == 8.0 and iso["Mz"][0] == -40.0
    for same in ("kappa", "gamma", "Fx", "Mx"):
        assert iso[same][0] == ch[same][0], same
    assert iso.warnings == ()
    adapted = finalise("a.csv", {**ch, "Fz": np.array([4000.0])}, convention="adapted-sae")
    assert adapted["Fz"][0] == 4000.0 and adapted["alpha"][0] == -0.1
    assert adapted["Mz"][0] == -40.0 and adapted["Mx"][0] == 5.0
    back = to_iso(to_iso(ch, "sae"), "sae")
    for key in ch:
        assert back[key][0] == ch[key][0]


def test_mostly_negative_load_is_flagged_not_converted():
    data = read_data(b"FZ,SA\nN,deg\n-4000,1\n-4100,2\n", name="sae.csv")
    assert data["Fz"][0] == -4000.0
    assert any("probably SAE" in w and "nothing was converted" in w for w in data.warnings)
    with pytest.raises(TyreFileError, match="unknown sign convention"):
        read_data(b"FZ\n1\n", name="x.csv", convention="jis")
