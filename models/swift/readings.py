"""Every reading of SWIFT-Tyre 1.0 that the manual leaves open, in one list for the UI.

Each entry names the constant or function that implements it (change it there); the
reasons are in the comments next to them and in docs/readings.md. The guards (where
the model departs from an equation to stay defined) are in :mod:`models.swift.guards`:
each reported in the run's notes with the time spans where it acted, or exempt with its
reason; :data:`READINGS` lists them too.
"""

from __future__ import annotations

from models.swift import guards, integrate, model, parameters, ring, road, vertical

READINGS: dict[str, str] = {
    "masses and inertias": "fractions of m0 = MASS and I0 = m0·R0² (note)",
    "damping": "k = 2·κ·√(m·c) with the mode's own m and c (note; parameters.mode_damping)",
    "rigid wheel length": "λ_RIGID(h) = √(2·R0·|h| − h²) (note step 2; road.rigid_wheel_length)",
    "basic function placement": road.BASIC_FUNCTION_PLACEMENT,
    "basic function offset": (
        f"λ_os = Q_LOS2·λ_RIGID(|h| − Q_LOS1·R0) (226); {road.OFFSET_PLACEMENT} "
        "(road.OFFSET_PLACEMENT, the note's ruling): fore-aft symmetric"),
    "road sampling": (
        f"zero-order hold every ROAD_INCREMENT, at least {road.MIN_ROAD_INCREMENT} m "
        f"(manual); {road.MIN_ROAD_INCREMENT} m when the road has features shorter than "
        "twice the file's, said in the run (road.choose_increment); a vertical edge is a "
        "step, not a feature; steps ≥ R0 refused"),
    "speed term of (220)": parameters.SPEED_TERM_READING,
    "contact length": model.CONTACT_LENGTH_READING,
    "contact length filter": "FLT_A as the bandwidth [rad/s] of a first-order lag",
    "vertical force": (
        "(220) with its bracket; Q_FZ1 from (221); residual spring in series with the belt "
        "reproducing (220) statically; where (220) is stiffer than "
        f"{vertical.MAX_SERIES_STIFFNESS_RATIO}·c_bz it is capped there and the run says so "
        "(vertical.MAX_SERIES_STIFFNESS_RATIO, a reported guard)"),
    "bottoming": "max of (220) and the BOTTOM_STIFF spring, C¹ over BOTTOM_TRNSF",
    "belt stiffness correction": (
        "(208)–(210) at the belt's load deflection |F_b|/c_bx0, low-passed "
        f"({model.BELT_STIFFNESS_LAG} s, model.BELT_STIFFNESS_LAG), at least "
        f"{ring.BELT_STIFFNESS_FLOOR} of nominal (ring.BELT_STIFFNESS_FLOOR, a reported "
        "guard)"),
    "contact slip": (
        "from the rates of the belt and residual deflections, as (236)–(237) imply "
        "(model.SLIP_FROM_DEFLECTION_RATES); the patch hangs on the belt's bottom point"),
    "adhesion level": (
        "m = 1 − composite slip / brush-model full-sliding slip (3·D/K), rounded within "
        "Q_AMIN, at least contact.ADHESION_MIN (contact.adhesion_level; a reported guard)"),
    "left out": (
        "rolling-radius variation over obstacles and the aligning-moment phase-leading "
        "network (no formula in the manual); ROAD_DIRECTION (the rig drives toward +x)"),
    "slip forces": "MF-Tyre 5.2 (Tyre.evaluate), second-order expansion refreshed on the go",
    "integration": (
        f"ETD2RK, step ≤ {integrate.MAX_STEP * 1e3:g} ms and ≤ "
        f"{integrate.ROAD_PER_STEP * 1e3:g} mm of road, halved on its error estimate, "
        "doubled where the road is level"),
    "guards reported in the run": "; ".join(guards.REPORTED),
    "guards exempt": "; ".join(f"{name}: {why}" for name, why in guards.EXEMPT.items()),
}
