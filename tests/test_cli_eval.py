"""`tyre-explorer eval`: CSV in, the model's outputs out; bad CSV → FILE:LINE, exit 2."""

from __future__ import annotations

import csv
import io
import subprocess
import sys

import numpy as np
import pytest

from explorer.cli import main
from models import load_tyre
from tests.conftest import MANUAL_TYRE, PRESETS

TYRE = str(MANUAL_TYRE)


def write(tmp_path, text: str, name: str = "in.csv"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def read_csv(path) -> tuple[list[str], list[list[str]]]:
    rows = list(csv.reader(path.read_text(encoding="utf-8").splitlines()))
    return rows[0], rows[1:]


def test_outputs_are_the_model_values(tmp_path) -> None:
    src = write(tmp_path, "Fz,kappa,alpha,gamma,Vx\n4000,0.05,0.05,0,16.667\n"
                          "3000,-0.1,0.02,0.01,30\n2500,0,-0.2,-0.02,0\n")
    out = tmp_path / "out.csv"
    assert main(["eval", TYRE, "--input", str(src), "--output", str(out)]) == 0
    header, rows = read_csv(out)
    assert header == ["Fz", "kappa", "alpha", "gamma", "Vx", "Fx", "Fy", "Fz_out", "Mx", "My",
                      "Mz"]  # each column once: the output can be read back as an input
    assert main(["eval", TYRE, "--input", str(out), "--output", str(tmp_path / "again.csv")]) == 0
    assert rows[0][:5] == ["4000", "0.05", "0.05", "0", "16.667"]  # input cells as written
    values = np.array([[float(c) for c in row] for row in rows])
    r = load_tyre(MANUAL_TYRE).evaluate(values[:, 0], values[:, 1], values[:, 2], values[:, 3],
                                        values[:, 4])
    for i, name in enumerate(("Fx", "Fy", "Fz", "Mx", "My", "Mz")):
        np.testing.assert_array_equal(values[:, 5 + i], r[name])  # exact: repr round-trips


def test_all_adds_every_intermediate_and_the_flags(tmp_path) -> None:
    src = write(tmp_path, "FZ,Kappa,ALPHA,gamma,label\n4000,2.0,0.05,0,first\n")
    out = tmp_path / "out.csv"
    assert main(["eval", TYRE, "-i", str(src), "-o", str(out), "--all"]) == 0
    header, rows = read_csv(out)
    for name in ("label", "Kx", "Ky", "Bx", "Cy", "SHt", "Gxa", "Gyk", "SVyk", "alpha_t_eq",
                 "mux", "muy", "Re", "sigma_kappa", "sigma_alpha", "Fx0", "Fy0", "Mz0",
                 "clipped_kappa", "clipped_Fz_high"):
        assert name in header, name
    row = dict(zip(header, rows[0], strict=False))
    assert row["label"] == "first"
    assert row["clipped_kappa"] == "1" and row["clipped_alpha"] == "0"
    assert float(row["Kx"]) == pytest.approx(86048.0)


def test_motorcycle_tyre_outputs_and_camber_intermediates(tmp_path, capsys) -> None:
    """MF-MCTyre 1.1 through the same command: its model values, its camber terms."""
    mc_tyre = PRESETS / "tyres" / "mfmc_120_70R17_front.tir"
    src = write(tmp_path, "Fz,kappa,alpha,gamma,Vx\n1500,0.02,0.03,0.6,20\n"
                          "1200,0,-0.05,-0.9,10\n")
    out = tmp_path / "out.csv"
    assert main(["eval", str(mc_tyre), "-i", str(src), "-o", str(out), "--all"]) == 0
    header, rows = read_csv(out)
    for name in ("Bgam", "Cgam", "Egam", "Kgam"):
        assert name in header, name
    values = {h: np.array([float(r[i]) for r in rows]) for i, h in enumerate(header)
              if h not in ("Fz",)}
    tyre = load_tyre(mc_tyre)
    assert tyre.model.value == "MF-MCTyre 1.1"
    r = tyre.evaluate([1500.0, 1200.0], [0.02, 0.0], [0.03, -0.05], [0.6, -0.9], [20.0, 10.0])
    for name in ("Fx", "Fy", "Mx", "My", "Mz", "Kgam"):
        np.testing.assert_array_equal(values[name], r[name])
    bad = write(tmp_path, "Fz,kappa,alpha,gamma\n1500,abc,0,0\n", "bad.csv")
    assert main(["eval", str(mc_tyre), "-i", str(bad), "-o", str(tmp_path / "o.csv")]) == 2
    err = capsys.readouterr().err
    assert f"{bad}:2:" in err and "kappa" in err and "Traceback" not in err


def test_use_mode_and_limits_switches(tmp_path) -> None:
    src = write(tmp_path, "Fz,kappa,alpha,gamma\n4000,2.5,0.05,0.01\n")
    outs = {}
    for flags in ([], ["--use-mode", "2"], ["--no-limits"], ["--use-mode", "-4"]):
        out = tmp_path / f"out{len(outs)}.csv"
        assert main(["eval", TYRE, "-i", str(src), "-o", str(out), *flags]) == 0
        header, rows = read_csv(out)
        outs[" ".join(flags)] = dict(zip(header[4:], map(float, rows[0][4:]), strict=True))
    assert outs["--use-mode 2"]["Fx"] == 0.0 and outs["--use-mode 2"]["Fy"] != 0.0
    assert outs["--no-limits"]["Fx"] != outs[""]["Fx"]  # κ = 2.5 is beyond KPUMAX = 1.5
    tyre = load_tyre(MANUAL_TYRE)
    assert outs["--use-mode -4"]["Fy"] == -float(tyre.evaluate(4000, 2.5, -0.05, -0.01).Fy)


def test_stdin_and_stdout(monkeypatch, capsys) -> None:
    monkeypatch.setattr(sys, "stdin", io.StringIO("Fz,kappa,alpha,gamma\n4000,0,0.1,0\n"))
    assert main(["eval", TYRE, "-i", "-", "-o", "-"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith("Fz,kappa,alpha,gamma,Fx,Fy")
    assert float(lines[1].split(",")[5]) == pytest.approx(
        float(load_tyre(MANUAL_TYRE).evaluate(4000, 0, 0.1, 0).Fy))


def test_clipping_is_reported_on_stderr(tmp_path, capsys) -> None:
    src = write(tmp_path, "Fz,kappa,alpha,gamma\n4000,3,0,0\n0,0,0,0\n")
    assert main(["eval", TYRE, "-i", str(src), "-o", str(tmp_path / "o.csv")]) == 0
    err = capsys.readouterr().err
    assert "clipped (kappa: 1)" in err and "1 point(s) with Fz <= 0" in err


@pytest.mark.parametrize(
    ("text", "where", "message"),
    [("Fz,kappa,alpha\n4000,0,0\n", "in.csv:1:", "missing column 'gamma'"),
     ("# points\nFz,kappa,alpha,gamma\n4000,0,0,0\n3000,abc,0,0\n", "in.csv:4:", "'abc'"),
     ("Fz,kappa,alpha,gamma\n4000,0,0,0\n\n4000,0,,0\n", "in.csv:4:", "'' is not a number"),
     ("Fz,kappa,alpha,gamma\n4000,0,0\n", "in.csv:2:", "3 cells, the header has 4"),
     ("Fz,kappa,alpha,gamma\n4000,0,nan,0\n", "in.csv:2:", "not a finite number"),
     ("Fz,kappa,alpha,gamma,fz\n1,2,3,4,5\n", "in.csv:1:", "appears 2 times"),
     ("", "in.csv", "no header row")],
)  # fmt: skip
def test_bad_csv_gives_file_line_and_exit_2(tmp_path, capsys, text, where, message) -> None:
    src = write(tmp_path, text)
    assert main(["eval", TYRE, "-i", str(src), "-o", str(tmp_path / "o.csv")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(str(src.parent / where)) and message in err, err
    assert "Traceback" not in err
    assert not (tmp_path / "o.csv").exists()


def test_missing_input_file_and_bad_tyre(tmp_path, capsys) -> None:
    assert main(["eval", TYRE, "-i", str(tmp_path / "nope.csv")]) == 2
    assert "nope.csv: cannot read the file" in capsys.readouterr().err
    bad = write(tmp_path, "[MODEL]\n% not a tir line\n", "bad.tir")
    src = write(tmp_path, "Fz,kappa,alpha,gamma\n4000,0,0,0\n")
    assert main(["eval", str(bad), "-i", str(src)]) == 2
    assert f"{bad.name}:2:" in capsys.readouterr().err


def test_tyre_warnings_are_mentioned(tmp_path, capsys) -> None:
    src = write(tmp_path, "Fz,kappa,alpha,gamma\n4000,0,0,0\n")
    assert main(["eval", TYRE, "-i", str(src), "-o", str(tmp_path / "o.csv")]) == 0
    count = len(load_tyre(MANUAL_TYRE).warnings)
    assert count > 0  # the manual's own example has its quirks (FITITYP, "\\$")
    assert f"{count} warning(s) reading the tyre (tyre-explorer check" in capsys.readouterr().err


def test_bad_use_mode_is_a_usage_error(tmp_path, capsys) -> None:
    src = write(tmp_path, "Fz,kappa,alpha,gamma\n4000,0,0,0\n")
    with pytest.raises(SystemExit) as exc:
        main(["eval", TYRE, "-i", str(src), "--use-mode", "7"])
    assert exc.value.code == 2
    assert "not in 0–4" in capsys.readouterr().err


def test_text_columns_pass_through_with_csv_quoting(tmp_path) -> None:
    src = write(tmp_path,
                'note,Fz,kappa,alpha,gamma\n"left, front",4000,0.1,0,0\nplain,3000,0,0,0\n')
    out = tmp_path / "out.csv"
    assert main(["eval", TYRE, "-i", str(src), "-o", str(out)]) == 0
    header, rows = read_csv(out)
    assert header[:5] == ["note", "Fz", "kappa", "alpha", "gamma"]
    assert [r[0] for r in rows] == ["left, front", "plain"]
    Fx = float(load_tyre(MANUAL_TYRE).evaluate(4000, 0.1, 0, 0).Fx)
    assert float(rows[0][5]) == Fx


def _peak_rss_of_eval(tmp_path, rows: int) -> int:
    """Peak resident memory (KiB) of `eval` on ``rows`` rows, in a process of its own."""
    src = tmp_path / f"in{rows}.csv"
    with src.open("w") as out:
        out.write("Fz,kappa,alpha,gamma\n")
        out.writelines(f"{3000 + i % 2000},{(i % 21 - 10) / 100},0.05,0\n" for i in range(rows))
    args = ["eval", TYRE, "-i", str(src), "-o", str(tmp_path / "o.csv")]
    script = ("import resource, sys; from explorer.cli import main; "
              f"rc = main({args!r}); "
              "print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss); sys.exit(rc)")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          check=True)
    with (tmp_path / "o.csv").open() as result:
        assert sum(1 for _ in result) == rows + 1
    return int(done.stdout.split()[-1])


def test_eval_streams_large_inputs_in_bounded_memory(tmp_path) -> None:
    """200 000 rows need no more memory than 20 000 (blocks of BLOCK_ROWS); it was 1.1 KB
    a row (200 MB more here) when the whole table was read first."""
    small = _peak_rss_of_eval(tmp_path, 20_000)
    large = _peak_rss_of_eval(tmp_path, 200_000)
    assert large - small < 20 * 1024, f"{small} KiB -> {large} KiB"
