"""The `tyre-explorer` entry point: every listed subcommand is there, a missing one is an
error (not a silent gap), and bad input exits 2 with a one-line message."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from explorer import cli

COMMANDS = {"check", "edit", "eval", "serve", "envelope", "swift", "transient", "data", "fit"}


def _listed_commands(help_text: str) -> set[str]:
    """The subcommand names argparse lists under COMMAND, one per (indented) line."""
    return set(re.findall(r"^    ([a-z]+)(?= |$)", help_text, re.MULTILINE))


def test_help_lists_every_subcommand(capsys) -> None:
    with pytest.raises(SystemExit) as exit_:
        cli.main(["--help"])
    assert exit_.value.code == 0
    out = capsys.readouterr().out
    assert _listed_commands(out) == COMMANDS


def test_installed_entry_point_lists_them_too() -> None:
    script = Path(sys.executable).with_name("tyre-explorer")
    if not script.exists() and shutil.which("tyre-explorer") is None:
        pytest.skip("the tyre-explorer script is not installed (pip install -e .)")
    exe = str(script) if script.exists() else shutil.which("tyre-explorer")
    done = subprocess.run([exe, "--help"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert _listed_commands(done.stdout) == COMMANDS


def test_a_missing_command_module_is_an_error(monkeypatch) -> None:
    monkeypatch.setattr(cli, "COMMANDS", (*cli.COMMANDS, "no_such_command"))
    with pytest.raises(ModuleNotFoundError, match="no_such_command"):
        cli.build_parser()


def test_bad_input_exits_2_with_the_file_named(capsys, tmp_path) -> None:
    missing = tmp_path / "absent.tir"
    assert cli.main(["eval", str(missing), "--input", "-"]) == 2
    err = capsys.readouterr().err
    assert "absent.tir" in err and "Traceback" not in err


def test_swift_commands_warn_when_sampling_misses_a_cleat(tmp_path, capsys) -> None:
    """A 50 mm cleat and the manual tyre's ROAD_INCREMENT 0.1 m: sampled at 0.01 m and said
    (issue 10); flagged when --increment 0.1 asks for the coarse hold."""
    from explorer.cli import main
    from tests.conftest import MANUAL_TYRE, PRESETS

    cleat = PRESETS / "roads" / "cleat_10x50mm.rdf"
    out = tmp_path / "env.csv"
    assert main(["envelope", str(MANUAL_TYRE), "--road", str(cleat), "-o", str(out)]) == 0
    assert "sampled every 0.01 m" in capsys.readouterr().err
    assert main(["envelope", str(MANUAL_TYRE), "--road", str(cleat), "-o", str(out),
                 "--increment", "0.1"]) == 0
    assert "misses or stretches" in capsys.readouterr().err
    assert main(["envelope", str(MANUAL_TYRE), "--road", str(cleat), "-o", str(out),
                 "--increment", "0.01"]) == 0
    assert "note" not in capsys.readouterr().err
    polyline = PRESETS / "roads" / "manual_polyline.rdf"  # 0.1 m data at 0.1 m: resolved
    assert main(["envelope", str(MANUAL_TYRE), "--road", str(polyline), "-o", str(out)]) == 0
    assert "note" not in capsys.readouterr().err
