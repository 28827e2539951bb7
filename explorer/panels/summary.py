"""The top of the control panel: the tyre's header line and the readout at the point."""

from __future__ import annotations

import math

from explorer.markup import md_text
from explorer.teaching import fmt
from models.result import LOW_LOAD_SCALED

CLIPPED_NAMES = {"kappa": "κ", "alpha": "α", "gamma": "γ", "p": "pressure p",
                 "Fz_high": "Fz > FZMAX", "Fz_low": "Fz < FZMIN", "lift_off": "lift-off (Fz ≤ 0)"}


class SummaryPanel:
    """Header (file, model, FNOMIN, R0, edit count) and the outputs at the point."""

    def __init__(self, view, gui) -> None:
        self.view = view
        self.header = gui.add_markdown("")
        self.readout = gui.add_markdown("")

    def draw_text(self, state, curves, *, new_tyre: bool) -> None:
        self.readout.content = readout(state, curves)
        if new_tyre:
            self.header.content = header(state)


def header(state) -> str:
    tyre = state.tyre
    n = len(tyre.edits)
    edits = f" · **{n} edit{'s' if n != 1 else ''}**" if n else ""
    return (f"**{md_text(tyre.document.name)}**  \n{tyre.model} · FNOMIN "
            f"{fmt(tyre.params.get('FNOMIN', math.nan))} N · R0 "
            f"{fmt(tyre.params.get('UNLOADED_RADIUS', math.nan) * 1000.0)} mm{edits}")


READOUT = ("Fx", "Fy", "Mz", "Mx", "My")


def readout(state, curves) -> str:
    p = curves.point
    b = curves.comparison_point
    cells = " | ".join(f"{fmt(p.get(k, math.nan), 4)}" for k in READOUT)
    if b:  # A, B and the difference A − B at the operating point
        table = ("| | Fx (N) | Fy (N) | Mz (N·m) | Mx (N·m) | My (N·m) |\n"
                 "|---|---|---|---|---|---|\n| A | " + cells + " |\n| B | "
                 + " | ".join(fmt(b.get(k, math.nan), 4) for k in READOUT) + " |\n| A − B | "
                 + " | ".join(fmt(p.get(k, math.nan) - b.get(k, math.nan), 4)
                              for k in READOUT) + " |")
    else:
        table = ("| Fx (N) | Fy (N) | Mz (N·m) | Mx (N·m) | My (N·m) |\n"
                 "|---|---|---|---|---|\n| " + cells + " |")
    flags = curves.clipped
    clipped = [name for name, on in flags.items() if on and name != "Fz_low"]
    note = ""
    if clipped:
        note = ("\n\n⚠ **Clipped to the validity range:** "
                + ", ".join(CLIPPED_NAMES.get(c, c) for c in clipped))
    if flags.get("Fz_low"):  # what the model does there is its own (models.result.Clipped)
        note += (f"\n\n⚠ **{CLIPPED_NAMES['Fz_low']}:** "
                 + getattr(flags, "low_load", LOW_LOAD_SCALED))
    if not state.settings.limits:
        note += "\n\nValidity limits off: extrapolating."
    return table + note
