"""Table: SWIFT-Tyre peak forces over the cleats and the step (issue 10's before/after).

The example tyre (presets/tyres/swift_205_60R15_manual.tir) on the fixed-height rig at the
default height (the one carrying FNOMIN in steady free rolling), ROAD_INCREMENT 0.01 m,
over the 10 mm × 50 mm and 20 mm × 50 mm cleats and the 10 mm step (up at 1 m; the run
ends before the step down), at 5, 10 and 20 m/s. Prints per run: the static axle load
(at the start), peak and least axle Fz (the belt's force on the rim, bottoming included),
peak |Fx| on the axle, the least contact force Fn (≤ 0: lift-off), the peak contact Fz
(road axes), the axle height and the run's notes.
Not a timed benchmark: the numbers are the model's.
"""

from __future__ import annotations

import sys

from _timing import ROADS, TYRES

from models import load_tyre, rdf
from models.swift.simulate import simulate

TYRE = TYRES / "swift_205_60R15_manual.tir"
# (label, road file, start x0 [m], end x [m])
CASES = (
    ("10x50 cleat", "cleat_10x50mm.rdf", 0.5, 2.0),
    ("20x50 cleat", "cleat_20x50mm.rdf", 0.5, 2.0),
    ("10 mm step", "step_10mm_up_down.rdf", 0.5, 2.5),
)
SPEEDS = (5.0, 10.0, 20.0)


def table() -> list[dict]:
    tyre = load_tyre(TYRE)
    rows = []
    for label, name, x0, x1 in CASES:
        road = rdf.read_rdf(ROADS / name)
        for v in SPEEDS:
            run = simulate(tyre, road, speed=v, duration=(x1 - x0) / v, x0=x0, increment=0.01)
            d = run.data
            rows.append({
                "road": label, "speed": v, "static": float(d["Fz_axle"][0]),
                "Fz_max": float(d["Fz_axle"].max()), "Fz_min": float(d["Fz_axle"].min()),
                "Fx_max": float(abs(d["Fx_axle"]).max()), "Fn_min": float(d["Fn"].min()),
                "Fc_max": float(d["Fz"].max()),
                "height": run.rig.height, "notes": run.notes,
            })
    return rows


def main() -> int:
    print("SWIFT cleat table: example tyre, fixed-height rig at the default height, "
          "0.01 m increment")
    print(f"  {'road':<12} {'V m/s':>5} {'static N':>9} {'Fz max N':>9} {'Fz min N':>9} "
          f"{'|Fx| max N':>10} {'Fn min N':>9} {'contact Fz max':>14} {'height m':>9}")
    for r in table():
        print(f"  {r['road']:<12} {r['speed']:>5g} {r['static']:>9.0f} {r['Fz_max']:>9.0f} "
              f"{r['Fz_min']:>9.0f} {r['Fx_max']:>10.0f} {r['Fn_min']:>9.0f} {r['Fc_max']:>14.0f} "
              f"{r['height']:>9.4f}")
        for note in r["notes"]:
            print(f"      note: {note}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
