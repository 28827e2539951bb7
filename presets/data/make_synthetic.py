"""Write the synthetic flat-track data set of presets/data/ (TYDEX 1.3 and CSV).

    python presets/data/make_synthetic.py

SYNTHETIC DATA, NOT A MEASUREMENT. It is made from the MF-Tyre 5.2 preset
`presets/tyres/mf52_205_60R15_car.tir` with the parameters changed as listed in TRUTH
(a different, plausible tyre), evaluated with the explorer's own MF-Tyre 5.2 equations on
the sweeps of a flat-track test (``models.measured.synthetic.flat_track_programme``):
α sweeps ±12° at 4 loads (0.5, 1, 1.5, 2 × FNOMIN) and 3 cambers (0°, 2°, 4°) at κ = 0;
κ sweeps ±0.2 at α = 0°, 3°, 6° at 3 loads and γ = 0; two combined runs (α sweeps at
κ = ±0.05); 60 km/h, 220 kPa, 50 Hz. Added: 1 % load variation around each level,
white noise of 1 % of Fz on Fx and Fy (moments: 1 % of Fz × 20 mm) and a slow drift of
the force zero reaching 0.3 % of FNOMIN at the end of the test. Fixed seed: the files are
reproducible byte for byte.
"""

from __future__ import annotations

from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
BASE = ROOT / "presets" / "tyres" / "mf52_205_60R15_car.tir"
SEED = 2026

# The tyre the data is made from: the preset with these values (SI).
TRUTH = {
    "LMUY": 0.92, "LKY": 1.08, "LMUX": 0.95, "LKX": 1.1,
    "PDY1": -1.05, "PKY1": -13.6, "PEY1": -0.85, "PCY1": 1.25,
    "PDX1": 1.15, "PKX1": 19.0, "QBZ1": 9.5, "QDZ1": 0.09,
}


def truth_tyre():
    import sys

    sys.path.insert(0, str(ROOT))
    from models import load_tyre

    return load_tyre(BASE).with_params(**TRUTH)


def header_text() -> str:
    lines = [
        "SYNTHETIC DATA - NOT A MEASUREMENT.",
        "Made by presets/data/make_synthetic.py from presets/tyres/mf52_205_60R15_car.tir",
        "with " + ", ".join(f"{k}={v:g}" for k, v in TRUTH.items()) + " (SI),",
        "evaluated with the explorer's MF-Tyre 5.2 equations (USE_MODE 4) on flat-track",
        "sweeps: alpha +-12 deg at 4 loads x 3 cambers (kappa 0), kappa +-0.2 at alpha",
        "0/3/6 deg (3 loads), two combined runs (kappa +-0.05); 60 km/h, 220 kPa, 50 Hz.",
        "Added: 1 % load variation, noise 1 % of Fz on forces (moments x 20 mm), a slow",
        f"drift of the force zero (0.3 % of FNOMIN at the end). Seed {SEED}.",
    ]
    return "\n".join(lines)


def main() -> None:
    import sys

    sys.path.insert(0, str(ROOT))
    import numpy as np

    from models.measured import write_tydex
    from models.measured.data import MeasuredData
    from models.measured.synthetic import synthetic_measurement

    data = synthetic_measurement(truth_tyre(), seed=SEED, name="synthetic_205_60R15")
    data = MeasuredData(data.name, data.channels, comments=header_text(),
                        constant={"pressure": 220e3},
                        header={"SUPPLIER": "Delft-Tyre Explorer (synthetic)"})
    (HERE / "synthetic_205_60R15.tdx").write_text(write_tydex(data), encoding="ascii")
    columns = [("ET", "s", "time", 1.0), ("RUN", "-", "run", 1.0),
               ("V", "kph", "Vx", 3.6), ("P", "kPa", "pressure", 1e-3),
               ("SA", "deg", "alpha", 180 / np.pi), ("SL", "-", "kappa", 1.0),
               ("IA", "deg", "gamma", 180 / np.pi), ("FZ", "N", "Fz", 1.0),
               ("FX", "N", "Fx", 1.0), ("FY", "N", "Fy", 1.0), ("MX", "N-m", "Mx", 1.0),
               ("MY", "N-m", "My", 1.0), ("MZ", "N-m", "Mz", 1.0)]
    table = np.column_stack([data.channels[key] * factor for _, _, key, factor in columns])
    with open(HERE / "synthetic_205_60R15.csv", "w", encoding="ascii", newline="\n") as out:
        for line in header_text().splitlines():
            out.write(f"# {line}\n")
        out.write(",".join(name for name, *_ in columns) + "\n")
        out.write(",".join(unit for _, unit, *_ in columns) + "\n")
        np.savetxt(out, table, fmt="%.6g", delimiter=",")
    print(f"wrote {len(data)} rows to {HERE}/synthetic_205_60R15.tdx and .csv")


if __name__ == "__main__":
    main()
