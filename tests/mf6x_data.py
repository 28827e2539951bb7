"""Parameter sets for the MF-Tyre 6.x tests.

- :func:`synthetic`: the manual's 205/60 R15 (presets, MF-Tyre 5.2 values) with 6.x terms
  added (pressure, PKY4–7, PEY5, RBX3, RBY4, QDZ10–11, QSX4–11, QSY5–8, structural
  stiffnesses, 6.2 radius keys): always available, every 6.x term non-zero.
- :func:`tir6_params`: one of the two MFeval example files of ../shared/tyre-files/tir6
  (the test is skipped, with the reason, when ../shared is absent).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from models import mf6x
from models.tir import read_tir
from tests.conftest import MANUAL_TYRE, SHARED

TIR6 = SHARED / "tyre-files" / "tir6"
MF61_FILE = TIR6 / "mfeval_mf61_example_pressure_turnslip_crlf.tir"
MF62_FILE = TIR6 / "mfeval_mf62_example_pressure_camber_radius_crlf.tir"

SIX_X_TERMS = {
    "FITTYP": 61.0, "NOMPRES": 220000.0, "INFLPRES": 230000.0,
    "PRESMIN": 150000.0, "PRESMAX": 350000.0,
    "PPX1": -0.35, "PPX2": 0.4, "PPX3": -0.05, "PPX4": -0.3,
    "PPY1": 0.3, "PPY2": 0.9, "PPY3": 0.1, "PPY4": -0.12, "PPY5": -0.6,
    "PPZ1": 0.6, "PPZ2": 0.4, "PPMX1": -0.04, "PFZ1": 0.7, "QSY8": -0.3,
    "PKY4": 2.2, "PKY5": 10.0, "PKY6": -0.9, "PKY7": 0.2, "PEY5": 5.0,
    "RBX3": 100.0, "RBY4": 200.0, "QDZ10": 0.5, "QDZ11": -1.0,
    "QSX4": 2.0, "QSX5": -0.2, "QSX6": 1.3, "QSX7": -0.9, "QSX8": 4.5, "QSX9": -0.03,
    "QSX10": 0.7, "QSX11": -1.7, "QSY5": 0.001, "QSY6": 0.002, "QSY7": 0.85,
    "LONGITUDINAL_STIFFNESS": 350000.0, "LATERAL_STIFFNESS": 150000.0,
    "PCFX1": 0.14, "PCFX2": -0.16, "PCFX3": 0.2, "PCFY1": -0.23, "PCFY2": 0.07,
    "PCFY3": 0.7, "Q_RA1": 0.6, "Q_RA2": 0.8, "Q_RB1": 1.26, "Q_RB2": -1.4,
    "Q_FZ2": 15.0, "Q_V2": 0.03, "Q_V1": 6e-4, "Q_RE0": 0.9997,
    "Q_FCY2": -0.47, "Q_CAM1": 85.0, "Q_CAM2": 257.0, "Q_CAM3": 0.5,
    "Q_FYS1": -20000.0, "Q_FYS2": -60000.0, "Q_FYS3": 88000.0,
    "LHX": 1.0, "LVX": 1.0, "LHY": 1.0, "LVY": 1.0, "LRES": 1.0,
    "SSZ1": 0.01, "SSZ2": 0.02, "SSZ3": 0.03, "SSZ4": -0.02,
}  # fmt: skip


def synthetic_params(**changes: float) -> dict[str, float]:
    params = read_tir(MANUAL_TYRE).numeric_params()
    params.update(SIX_X_TERMS)
    params.update(changes)
    return params


def synthetic(**changes: float) -> mf6x.MF6Parameters:
    return mf6x.prepare(synthetic_params(**changes), source="<synthetic 6.x>")


def tir6_params(path: Path) -> dict[str, float]:
    if not path.is_file():
        pytest.skip(f"MF-Tyre 6.x example files not available: {path} is absent")
    return read_tir(path).numeric_params()
