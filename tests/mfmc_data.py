"""An MF-MCTyre 1.1 parameter set for the tests, and where the preset motorcycle tyre is.

``DOCUMENTED`` is a plausible front motorcycle tyre (120/70 R17 class) in the W-axis
system (ISO): P_Dy1, P_Ky1 < 0, camber stiffness P_Ky6 < 0, C_y + C_γ = 1.58 < 2, validity
range up to ±1.1 rad camber. The values are ours, chosen in the ranges the manual and
Pacejka's book give; they are used where the preset is absent and where a test needs every
term switched on. :func:`mc_params` prefers the project's preset when it is there.
"""

from __future__ import annotations

from pathlib import Path

from tests.conftest import PRESETS

DOCUMENTED: dict[str, float] = {
    # [MODEL], [DIMENSION], [VERTICAL]
    "LONGVL": 16.7, "FNOMIN": 1600.0, "UNLOADED_RADIUS": 0.30, "WIDTH": 0.12,
    "VERTICAL_STIFFNESS": 1.5e5, "VERTICAL_DAMPING": 100.0,
    "BREFF": 8.4, "DREFF": 0.27, "FREFF": 0.045,
    # validity ranges
    "FZMIN": 100.0, "FZMAX": 4000.0, "KPUMIN": -1.5, "KPUMAX": 1.5,
    "ALPMIN": -0.3, "ALPMAX": 0.3, "CAMMIN": -1.1, "CAMMAX": 1.1,
    # Table 31, longitudinal pure slip
    "PCX1": 1.6, "PDX1": 1.3, "PDX2": -0.1, "PDX3": 0.2,
    "PEX1": 0.3, "PEX2": -0.1, "PEX3": 0.02, "PEX4": 0.1,
    "PKX1": 25.0, "PKX2": -2.0, "PKX3": 0.2, "PVX1": 0.01, "PVX2": -0.005,
    # Table 32, lateral pure slip
    "PCY1": 0.93, "PCY2": 0.65, "PDY1": -1.3, "PDY2": -0.1, "PDY3": 0.2,
    "PEY1": 0.2, "PEY2": -0.5, "PEY3": 0.05, "PEY4": -0.1, "PEY5": -1.5,
    "PKY1": -22.0, "PKY2": 2.0, "PKY3": 1.2, "PKY4": 0.5, "PKY5": 0.3,
    "PKY6": -0.9, "PKY7": -0.15, "PHY1": 0.002,
    # Table 33, aligning pure slip
    "QBZ1": 8.0, "QBZ2": -1.0, "QBZ3": 0.5, "QBZ4": 0.3, "QBZ5": -0.2, "QBZ9": 10.0,
    "QCZ1": 1.2, "QDZ1": 0.1, "QDZ2": -0.01, "QDZ3": -0.3, "QDZ4": 0.2,
    "QDZ6": -0.005, "QDZ7": 0.002, "QDZ8": -0.08, "QDZ9": 0.01, "QDZ10": 0.02,
    "QDZ11": -0.005, "QEZ1": -2.0, "QEZ2": 0.5, "QEZ3": 0.1, "QEZ4": 0.2, "QEZ5": -0.5,
    "QHZ1": 0.002, "QHZ2": 0.001, "QHZ3": 0.05, "QHZ4": -0.01,
    # Tables 34–36, combined slip
    "RBX1": 12.0, "RBX2": -9.0, "RBX3": 2.0, "RCX1": 1.05, "REX1": -0.5, "REX2": 0.1,
    "RHX1": 0.005, "RBY1": 7.0, "RBY2": 2.5, "RBY3": 0.01, "RBY4": 3.0, "RCY1": 1.05,
    "REY1": -0.2, "REY2": 0.1, "RHY1": 0.01, "RHY2": 0.005,
    "RVY1": 0.05, "RVY2": 0.02, "RVY3": -0.3, "RVY4": 20.0, "RVY5": 1.9, "RVY6": 10.0,
    "SSZ1": 0.01, "SSZ2": -0.02, "SSZ3": 0.3, "SSZ4": -0.1,
    # Tables 37–38
    "QSX1": 0.002, "QSX2": 0.5, "QSX3": 0.05,
    "QSY1": 0.015, "QSY2": 0.002, "QSY3": 0.001, "QSY4": 0.0005,
    # Table 39, transient
    "PTX1": 1.5, "PTX2": 0.2, "PTX3": 0.1, "PTY1": 0.8, "PTY2": 2.0, "PTY3": 1.0,
    "QTZ1": 0.3, "MBELT": 3.0,
}  # fmt: skip


MOTORCYCLE_PRESET = PRESETS / "tyres" / "mfmc_120_70R17_front.tir"


def motorcycle_preset() -> Path:
    """The project's MF-MCTyre 1.1 preset (presets/tyres)."""
    return MOTORCYCLE_PRESET
