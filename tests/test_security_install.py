"""A plain install works (issue 11): the presets are package data, so a wheel built from
the repository and installed elsewhere serves the default preset from any folder.

One slow test (~10–30 s): it builds the wheel with this venv's setuptools (a test
dependency; no build isolation, so nothing is downloaded) and installs it with
``--no-deps --target`` into a temporary folder (the dependencies come from this venv);
the server then runs from another folder with only that install importable as
``explorer`` (checked)."""

from __future__ import annotations

import http.client
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from tests.conftest import ROOT
from tests.test_security_tree import tree_state

pytestmark = pytest.mark.slow


def test_a_wheel_install_serves_the_default_preset_from_any_folder(tmp_path: Path):
    wheels, target, elsewhere = tmp_path / "wheels", tmp_path / "site", tmp_path / "cwd"
    source = tmp_path / "source"  # a copy: the in-tree build writes build/ and egg-info
    elsewhere.mkdir()
    junk = shutil.ignore_patterns("__pycache__", "*.egg-info", "build")
    source.mkdir()
    for name in ("pyproject.toml", "setup.py", "README.md", "LICENSE", "presets", "explorer",
                 "models"):
        if (ROOT / name).is_dir():
            shutil.copytree(ROOT / name, source / name, ignore=junk)
        elif (ROOT / name).is_file():
            shutil.copy2(ROOT / name, source / name)
    build = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps", "--no-build-isolation",
         "-w", str(wheels), str(source)], capture_output=True, text=True, timeout=300)
    assert build.returncode == 0, build.stderr[-2000:]
    wheel = next(wheels.glob("delft_tyre_explorer-*.whl"))
    names = zipfile.ZipFile(wheel).namelist()
    for preset in (ROOT / "presets").rglob("*"):
        if preset.suffix in (".tir", ".rdf"):
            assert f"explorer/presets/{preset.relative_to(ROOT / 'presets')}" in names
    subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps",
                    "--target", str(target), str(wheel)], check=True, timeout=300)
    env = {**os.environ, "PYTHONPATH": str(target), "PYTHONSAFEPATH": "1"}
    where = subprocess.run(
        [sys.executable, "-c",
         "import explorer.app as a; print(a.__file__); print(a.DEFAULT_TYRE)"],
        cwd=elsewhere, env=env, capture_output=True, text=True, check=True)
    module, default = where.stdout.split()
    assert Path(module).is_relative_to(target) and Path(default).is_relative_to(target)
    assert Path(default).is_file()
    installed = tree_state(target)
    server = subprocess.Popen(
        [sys.executable, "-m", "explorer.cli", "serve", "--port", "0"], cwd=elsewhere,
        env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = ""
        while "open http" not in line:
            line = server.stdout.readline()
            assert line or server.poll() is None, server.stderr.read()[-2000:]
        url = line.split("open ", 1)[1].split()[0]
        port = int(url.split(":")[2].split("/")[0])
        conn = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
        conn.request("GET", "/")
        assert conn.getresponse().status == 200
    finally:
        server.terminate()
        server.wait(timeout=30)
    assert tree_state(target) == installed, "the server wrote into its install"
