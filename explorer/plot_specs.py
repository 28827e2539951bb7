"""Every plot of the Plots tab described once: its view, its chart's aspect, the sweep
block of the batch it is drawn from, and (for a plain curve) the quantity and labels.

The compute layer reads the block, quantity, labels and families (explorer.compute),
the view buttons the view (explorer.plot_views) and the plot panel the aspect
(explorer.panels.curves); nothing else keeps a table of plots. The order of
:data:`PLOT_SPECS` is the order on screen, view by view, top to bottom.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

PAIR_ASPECT = 2.65  # two charts of this aspect fill the plot panel at 900 px height
TRIPLE_ASPECT = 4.2
WEIGHTING_ASPECT = 3.7  # the two weighting plots and their table fill the panel at 900 px


@dataclass(frozen=True, slots=True)
class Measured:
    """The measured points a plot shows as dots when data is loaded (explorer.overlay):
    channel ``y`` of the data against channel ``x`` (in the plot's units: angles in
    degrees), from the rows of one kind of slip of the group nearest the operating point."""

    x: str  # a data channel: "alpha", "kappa", "Fx"
    y: str  # "Fy", "Fx", "Mz", "Mx"
    rows: str  # "lateral" (κ ≈ 0), "longitudinal" (α ≈ 0) or "combined" (both slips)


@dataclass(frozen=True, slots=True)
class PlotSpec:
    """One plot: where it is shown and what it draws.

    ``quantity`` names the output drawn along the sweep ``block`` for a plain curve; an
    empty quantity marks a plot drawn by a builder of its own in explorer.compute (the
    friction circle, the teaching construction), which still declares its block.
    """

    view: str
    aspect: float  # chart width / height
    # "alpha" | "kappa" | "gamma" | "speed" | "load" | "ellipse" | "teach" (κ = 0, α
    # sweep) | "teachx" (α = 0, κ sweep) of the batch;
    # "transient", "sensitivity", "playground" (OWN_BLOCKS): computed by their modules
    block: str
    quantity: str = ""
    title: str = ""
    x_label: str = ""
    y_label: str = ""
    families: str = ""  # "load+camber", "load" (no camber family of Fy–γ), "": none
    scale: float = 1.0  # plot units per SI unit
    measured: Measured | None = None  # the measured dots drawn behind the curves


PLOT_SPECS: Mapping[str, PlotSpec] = MappingProxyType({
    # Forces
    "Fy_alpha": PlotSpec("Forces", PAIR_ASPECT, "alpha", "Fy", "Lateral force Fy–α",
                         "α (deg)", "Fy (N)", "load+camber",
                         measured=Measured("alpha", "Fy", "lateral")),
    "Fx_kappa": PlotSpec("Forces", PAIR_ASPECT, "kappa", "Fx", "Longitudinal force Fx–κ",
                         "κ (–)", "Fx (N)", "load+camber",
                         measured=Measured("kappa", "Fx", "longitudinal")),
    # Moments
    "Mz_alpha": PlotSpec("Moments", 3.3, "alpha", "Mz", "Aligning moment Mz–α",
                         "α (deg)", "Mz (N·m)", "load+camber",
                         measured=Measured("alpha", "Mz", "lateral")),
    "Mx_alpha": PlotSpec("Moments", 4.6, "alpha", "Mx", "Overturning moment Mx–α",
                         "α (deg)", "Mx (N·m)", "load+camber",
                         measured=Measured("alpha", "Mx", "lateral")),
    "My_Vx": PlotSpec("Moments", 4.6, "speed", "My", "Rolling resistance moment My–Vx (84)",
                      "Vx (m/s)", "My (N·m)"),
    # Combined: the weighting functions, with their construction (explorer.weighting_view)
    "Gxa_alpha": PlotSpec("Combined", WEIGHTING_ASPECT, "alpha", "Gxa",
                          "Weighting Gxα–α at the point's κ: Fx = Fx0·Gxα", "α (deg)", "Gxα (–)"),
    "Gyk_kappa": PlotSpec("Combined", WEIGHTING_ASPECT, "kappa", "Gyk",
                          "Weighting Gyκ–κ at the point's α: Fy = Fy0·Gyκ + SVyκ", "κ (–)",
                          "Gyκ (–)"),
    # Friction: Fy–Fx with κ sweeping at constant α, and α sweeping at constant κ
    "Fy_Fx": PlotSpec("Friction", PAIR_ASPECT, "ellipse",
                      measured=Measured("Fx", "Fy", "combined")),
    "Fy_Fx_alpha": PlotSpec("Friction", PAIR_ASPECT, "ellipse_a",
                            measured=Measured("Fx", "Fy", "combined")),
    # Camber & load
    "Fy_gamma": PlotSpec("Camber & load", PAIR_ASPECT, "gamma", "Fy",
                         "Lateral force Fy–γ (camber)", "γ (deg)", "Fy (N)", "load"),
    "Re_Fz": PlotSpec("Camber & load", PAIR_ASPECT, "load", "Re",
                      "Effective rolling radius Re–Fz (4)", "Fz (N)", "Re (mm)", scale=1000.0),
    # Teaching
    "teach_Fy": PlotSpec("Teaching", 2.6, "teach"),
    "teach_t": PlotSpec("Teaching", TRIPLE_ASPECT, "teach"),
    # Fx0 & Mz: the formula taught for F_x0 (Fx–κ at α = 0) and M_z as its parts (κ = 0)
    "teach_Fx": PlotSpec("Fx0 & Mz", PAIR_ASPECT, "teachx"),
    "teach_Mz": PlotSpec("Fx0 & Mz", PAIR_ASPECT, "teach"),
    # Transient: step responses of the relaxation model (explorer.transient_view)
    "tr_Fy": PlotSpec("Transient", TRIPLE_ASPECT, "transient"),
    "tr_Mz": PlotSpec("Transient", TRIPLE_ASPECT, "transient"),
    "tr_Fx": PlotSpec("Transient", TRIPLE_ASPECT, "transient"),
    # Sensitivity: a fan of one plot for one parameter (explorer.sensitivity)
    "sens": PlotSpec("Sensitivity", PAIR_ASPECT, "sensitivity"),
    # Playground: the Magic Formula from six numbers, no tyre (explorer.playground)
    "play": PlotSpec("Playground", 2.0, "playground"),
})

# Blocks that are not sweeps of the one batch (computed by their own modules).
OWN_BLOCKS = frozenset({"transient", "sensitivity", "playground"})


def views_of(specs: Mapping[str, PlotSpec]) -> dict[str, tuple[str, ...]]:
    """View name -> its plot keys, in the order of ``specs`` (first appearance)."""
    views: dict[str, list[str]] = {}
    for key, spec in specs.items():
        views.setdefault(spec.view, []).append(key)
    return {name: tuple(keys) for name, keys in views.items()}
