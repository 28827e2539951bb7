"""Draw the README's before/after picture of a fit on the synthetic data set.

    python presets/data/plot_fit.py      # writes static/fit-synthetic.png

Fits, in sequence as the README shows with the CLI, pure Fy coefficients and then pure Mz
coefficients of the MF-Tyre 5.2 car preset to presets/data/synthetic_205_60R15.tdx, and
draws Fy–α and Mz–α at the four loads (γ = 0): the measured points (grey), the preset
before the fit (dashed) and the fitted tyre (solid).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))


def main() -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from models import load_tyre
    from models.fit import fit
    from models.measured import read_data, split_sweeps
    from models.measured.sweeps import pure_lateral

    base = load_tyre(ROOT / "presets" / "tyres" / "mf52_205_60R15_car.tir")
    data = read_data(ROOT / "presets" / "data" / "synthetic_205_60R15.tdx")
    fy = fit(base, data, mode="pure-fy")
    mz = fit(fy.tyre, data, mode="pure-mz")
    fitted = mz.tyre
    sweeps = split_sweeps(data)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), dpi=110)
    colours = ["#1565c0", "#2e7d32", "#ef6c00", "#6a1b9a"]
    groups = sorted((g for g in sweeps.groups if abs(g.gamma) < 0.01), key=lambda g: g.Fz)
    alpha = np.linspace(-math.radians(12), math.radians(12), 241)
    for colour, group in zip(colours, groups, strict=False):
        rows = group.rows[pure_lateral(data.subset(group.rows))]
        for ax, channel in zip(axes, ("Fy", "Mz"), strict=True):
            ax.plot(np.degrees(data["alpha"][rows]), data[channel][rows], ".", ms=2.5,
                    color="#9e9e9e", zorder=1)
            before = base.evaluate(group.Fz, 0.0, alpha, 0.0, use_mode=4)[channel]
            after = fitted.evaluate(group.Fz, 0.0, alpha, 0.0, use_mode=4)[channel]
            ax.plot(np.degrees(alpha), before, "--", color=colour, lw=1.2, zorder=2)
            ax.plot(np.degrees(alpha), after, "-", color=colour, lw=1.8, zorder=3,
                    label=f"Fz {group.Fz / 1e3:.0f} kN")
    for ax, channel, unit, report in ((axes[0], "Fy", "N", fy.report),
                                      (axes[1], "Mz", "Nm", mz.report)):
        ax.set_xlabel("α [deg]")
        ax.set_ylabel(f"{channel} [{unit}]")
        ax.grid(alpha=0.3)
        ax.set_title(f"{channel}: RMS {report.rms_before[channel]:.0f} → "
                     f"{report.rms_after[channel]:.1f} {unit} "
                     f"({report.nrms('after')[channel]:.1%} of peak)", fontsize=10)
    axes[0].legend(fontsize=8, loc="upper right")
    fig.suptitle("Fit on the synthetic data set (grey: data; dashed: preset before the "
                 "fit; solid: fitted)", fontsize=10)
    fig.tight_layout()
    out = ROOT / "static" / "fit-synthetic.png"
    fig.savefig(out)
    print(f"wrote {out}")
    print(fy.report.text())
    print(mz.report.text())


if __name__ == "__main__":
    main()
