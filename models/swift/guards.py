"""Guards of the SWIFT model: where it departs from the manual's equations, said in the run.

A guard keeps the model defined where an equation, taken literally, is not (a spring that
would vanish, a root with an infinite slope, a relaxation length of zero). None of them
may act silently (issue 10): the right-hand side marks each guard that changed a value in
:attr:`models.swift.model.SwiftModel.guard_hits`, the integrator collects the marks at
every output sample (a mark since the last sample counts for that sample), and
:func:`notes` turns them into one line per guard with the time spans where it acted
(``SwiftRun.notes``: the CLI prints them and writes them into the CSV header; they are
what the SWIFT tab is to show). The guards that never change a result of the manual's
equations are listed in :data:`EXEMPT` with the reason.

With the example tyre on the fixed-height rig over the preset obstacles (cleats, step,
plank) at 1–40 m/s none of them acts (tests/test_swift_ruling.py); near a lift-off (light
load, the manual polyline's 20 mm dips at speed) the floors of σc and m and the root blend
of (231) do, and the run says where.
"""

from __future__ import annotations

import numpy as np

from models.swift import contact, ring, vertical

# Index of each reported guard in SwiftModel.guard_hits (bit i of the recorded mask).
SERIES_STIFFNESS = 0
SERIES_FOLD = 1
BELT_FLOOR = 2
ROOT_BLEND = 3
SIGMA_FLOOR = 4
ADHESION_FLOOR = 5

# Lower bound of the contact relaxation length σc = m·a [m] while the tyre is in contact
# (after lift-off a = 0; there no slip force acts, so the bound changes nothing).
SIGMA_MIN = 1.0e-3

REPORTED: tuple[str, ...] = (
    f"vertical.MAX_SERIES_STIFFNESS_RATIO: the stiffness of (220) was capped at "
    f"{vertical.MAX_SERIES_STIFFNESS_RATIO}·c_bz (a residual spring in series with the belt "
    "cannot reproduce a stiffer (220))",
    "vertical.residual_vertical_force: beyond the fold of the series characteristic, the "
    "normal force was continued by (220) itself",
    f"ring.BELT_STIFFNESS_FLOOR: (209)/(210) held the belt stiffness at "
    f"{ring.BELT_STIFFNESS_FLOOR} of nominal",
    f"contact.CONTACT_ROOT_BLEND: (231)'s √(Fz/Fz0) replaced by its C¹ parabola below "
    f"{contact.CONTACT_ROOT_BLEND}·FNOMIN",
    f"guards.SIGMA_MIN: the contact relaxation length σc = m·a (232) held at "
    f"{SIGMA_MIN * 1e3:g} mm",
    f"contact.ADHESION_MIN: the adhesion level m of (232) held at {contact.ADHESION_MIN} "
    "(full sliding)",
)

EXEMPT: dict[str, str] = {
    "model.BELT_STIFFNESS_LAG": (
        "a reading of (208), not a limit: in every steady state the lagged belt load is the "
        "belt's load exactly; the lag only keeps the belt modes at one frequency through a "
        "cleat"),
    "road.MIN_FOLLOWER_SPACING": (
        "1 µm: acts only at a = 0 after lift-off, where it defines β as the basic curve's "
        "slope instead of 0/0; no force depends on it there"),
    "the lever of the contact forces at most R_Ω": (
        "acts only while the belt is off the road (normal force 0); lift-off is reported"),
    "F_n ≥ 0 with VERTICAL_DAMPING": (
        "the road cannot pull the tyre down: this is lift-off, which the run reports"),
    "model.UNFILTERED_BANDWIDTH": (
        "only for FLT_A ≤ 0 (no filter in the file); the run says so when it applies"),
    "road.SAMPLE_DECIMALS": "sample positions rounded to 1e-12 m (below any length here)",
    "contact.full_sliding_slips": (
        "1e-9 floors of a slip stiffness or peak force of zero (no such tyre runs)"),
    "integrate: step halving, Newton step limit": (
        "numerical; they change how a result is computed, not the equations solved"),
}


def spans(t: np.ndarray, x: np.ndarray, flags: np.ndarray, interval: float) -> str:
    """"t 0.412–0.431 s (x 4.620–4.810 m); …" for the runs of True in ``flags`` (a flag at a
    sample covers the interval before it), at most four written out."""
    flags = np.asarray(flags, dtype=bool).astype(np.int8)
    edges = np.diff(np.concatenate(([0], flags, [0])))
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1
    parts = [f"t {max(t[i] - interval, t[0]):.3f}–{t[j]:.3f} s "
             f"(x {x[max(i - 1, 0)]:.3f}–{x[j]:.3f} m)"
             for i, j in zip(starts[:4], ends[:4], strict=True)]
    if starts.size > 4:
        parts.append(f"and {starts.size - 4} more spans")
    return "; ".join(parts)


def notes(t: np.ndarray, x: np.ndarray, masks: np.ndarray, interval: float) -> list[str]:
    """One line per guard that acted: what it did and the spans of time (and position)
    where it did, from the per-sample bit masks the integrator recorded."""
    masks = np.asarray(masks, dtype=np.int64)
    return [f"guard acted: {text}, at {spans(t, x, (masks >> bit) & 1, interval)}"
            for bit, text in enumerate(REPORTED) if ((masks >> bit) & 1).any()]
