"""Shared test fixtures: where the repository, its presets and ../shared are."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PRESETS = ROOT / "presets"
SHARED = ROOT.parent / "shared"
SHARED_TIR = SHARED / "tyre-files" / "tir"
MANUAL_TYRE = PRESETS / "tyres" / "swift_205_60R15_manual.tir"
ARTIFACTS = ROOT / "tests" / "artifacts"


def shared_tir_files() -> list[Path]:
    return sorted(SHARED_TIR.glob("*.tir")) if SHARED_TIR.is_dir() else []


@pytest.fixture
def shared_tir_dir() -> Path:
    if not SHARED_TIR.is_dir():
        pytest.skip(f"real .tir files not available: {SHARED_TIR} is absent")
    return SHARED_TIR


@pytest.fixture
def artifacts_dir() -> Path:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    return ARTIFACTS
