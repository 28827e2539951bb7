"""Fit modes, in the order fitting tools use: pure Fx → pure Fy → pure Mz → combined
Fx, Fy → Mx, My → combined Mz.

Each mode names the channels it compares, the rows of the data each channel is compared
on (pure lateral, pure longitudinal, combined or all, see ``models.measured.sweeps``), the
USE_MODE that evaluates just what it needs (Table 18: 1 gives Fx, My; 2 gives Fy, Mx, Mz;
4 everything with combined slip), its default coefficients and its scaling factors λ.

The parameter lists hold the names of every model the explorer evaluates (MF-Tyre 5.2
Tables 9–16, MF-MCTyre 1.1 Tables 31–38); a fit keeps those the tyre has and drops, with a
note, any that do not change the compared channels (see ``models.fit.problem``), so a
model added later (MF 6.x) works without naming it here.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class FitMode:
    name: str
    title: str
    rows: dict[str, str]            # channel → "lateral" | "longitudinal" | "combined" | "all"
    use_mode: int                   # Table 18
    coefficients: tuple[str, ...]   # default coefficient set
    lambdas: tuple[str, ...]        # λ-only fit
    camber: frozenset[str]          # coefficients of camber terms (need ≥ 2 cambers)
    load: frozenset[str]            # coefficients of load terms (need ≥ 2 loads)
    # Intermediates held to their meaningful side over the fitted range (see constraints).
    positive: tuple[str, ...] = ()  # C > 0
    signed: tuple[str, ...] = ()    # D keeps the sign it has in the tyre as loaded
    at_most_one: tuple[str, ...] = ()  # E ≤ 1

    @property
    def channels(self) -> tuple[str, ...]:
        return tuple(self.rows)


MODES: dict[str, FitMode] = {m.name: m for m in (
    FitMode(
        "pure-fx", "pure longitudinal force Fx (κ sweeps at α ≈ 0)",
        {"Fx": "longitudinal"}, 1,
        ("PCX1", "PDX1", "PDX2", "PDX3", "PEX1", "PEX2", "PEX3", "PEX4",
         "PKX1", "PKX2", "PKX3", "PHX1", "PHX2", "PVX1", "PVX2"),
        ("LCX", "LMUX", "LEX", "LKX"),
        camber=frozenset({"PDX3"}),
        load=frozenset({"PDX2", "PEX2", "PEX3", "PKX2", "PKX3", "PHX2", "PVX2"}),
        positive=("Cx",), signed=("Dx",), at_most_one=("Ex",),
    ),
    FitMode(
        "pure-fy", "pure lateral force Fy (α sweeps at κ ≈ 0)",
        {"Fy": "lateral"}, 2,
        ("PCY1", "PDY1", "PDY2", "PDY3", "PEY1", "PEY2", "PEY3", "PEY4",
         "PKY1", "PKY2", "PKY3", "PHY1", "PHY2", "PHY3", "PVY1", "PVY2", "PVY3", "PVY4",
         "PCY2", "PEY5", "PKY4", "PKY5", "PKY6", "PKY7"),
        ("LCY", "LMUY", "LEY", "LKY"),
        camber=frozenset({"PDY3", "PEY4", "PKY3", "PHY3", "PVY3", "PVY4", "PCY2", "PEY5",
                          "PKY5", "PKY6", "PKY7"}),
        load=frozenset({"PDY2", "PEY2", "PKY2", "PHY2", "PVY2", "PKY4"}),
        positive=("Cy",), signed=("Dy",), at_most_one=("Ey",),
    ),
    FitMode(
        "pure-mz", "pure aligning moment Mz (α sweeps at κ ≈ 0; Fy as fitted)",
        {"Mz": "lateral"}, 2,
        ("QBZ1", "QBZ2", "QBZ3", "QBZ4", "QBZ5", "QBZ9", "QBZ10", "QCZ1",
         "QDZ1", "QDZ2", "QDZ3", "QDZ4", "QDZ6", "QDZ7", "QDZ8", "QDZ9",
         "QEZ1", "QEZ2", "QEZ3", "QEZ4", "QEZ5", "QHZ1", "QHZ2", "QHZ3", "QHZ4",
         "QDZ10", "QDZ11"),
        ("LTR", "LRES"),
        camber=frozenset({"QBZ4", "QBZ5", "QDZ3", "QDZ4", "QDZ8", "QDZ9", "QEZ5", "QHZ3",
                          "QHZ4", "QDZ10", "QDZ11"}),
        load=frozenset({"QBZ2", "QBZ3", "QDZ2", "QDZ7", "QEZ2", "QEZ3", "QHZ2"}),
        positive=("Ct",), signed=("Dt",), at_most_one=("Et",),
    ),
    FitMode(
        "combined-fxfy", "combined-slip Fx and Fy (runs with both slips)",
        {"Fx": "combined", "Fy": "combined"}, 4,
        ("RBX1", "RBX2", "RCX1", "REX1", "REX2", "RHX1",
         "RBY1", "RBY2", "RBY3", "RCY1", "REY1", "REY2", "RHY1", "RHY2",
         "RVY1", "RVY2", "RVY3", "RVY4", "RVY5", "RVY6", "RBX3", "RBY4"),
        ("LXAL", "LYKA", "LVYKA"),
        camber=frozenset({"RVY3", "RBY4"}),
        load=frozenset({"REX2", "REY2", "RHY2", "RVY2"}),
    ),
    FitMode(
        "mx-my", "overturning Mx and rolling resistance My",
        {"Mx": "all", "My": "all"}, 4,
        ("QSX1", "QSX2", "QSX3", "QSY1", "QSY2", "QSY3", "QSY4"),
        ("LMX", "LVMX", "LMY"),
        camber=frozenset({"QSX2"}), load=frozenset(),
    ),
    FitMode(
        "combined-mz", "combined-slip Mz (runs with both slips)",
        {"Mz": "combined"}, 4,
        ("SSZ1", "SSZ2", "SSZ3", "SSZ4"),
        ("LS",),
        camber=frozenset({"SSZ3", "SSZ4"}), load=frozenset({"SSZ4"}),
    ),
)}

ORDER = tuple(MODES)

# Scaling factors that must stay positive (a negative peak, stiffness or shape factor is
# not a tyre); the others (shifts, E, camber) may take any sign.
POSITIVE_LAMBDAS = frozenset({"LCX", "LMUX", "LKX", "LCY", "LMUY", "LKY", "LTR", "LRES",
                              "LXAL", "LYKA", "LMX", "LMY", "LS", "LFZO"})
# Shape factors C at nominal load: C > 0.
POSITIVE_COEFFICIENTS = frozenset({"PCX1", "PCY1", "QCZ1", "RCX1", "RCY1"})
# Peak factors μ at nominal load: D keeps the sign it has in the loaded file (the sign
# of a peak depends on the axis convention the data set was fitted in: the manual's
# example has PDY1 < 0), so the bound is on that side of zero.
SIGN_KEPT_COEFFICIENTS = frozenset({"PDX1", "PDY1", "QDZ1"})
