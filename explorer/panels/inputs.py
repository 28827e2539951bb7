"""The Inputs tab: the operating point's sliders, the model and USE_MODE, the families.

The inflation-pressure slider and pressure family (models that take pressure) and the
turn-slip switch with its φ_t (models with turn slip) are shown only for such models
(their registry spec says so).

Slider callbacks run on viser's event loop (``guard(..., on_loop=True)``: cheap state
changes, see explorer.view); the others in viser's thread pool.
"""

from __future__ import annotations

import functools
import math

from explorer.compute import (
    CAMBER_FAMILY_DEG,
    CAMBER_FAMILY_WIDE_DEG,
    LOAD_FAMILY,
    PRESSURE_FAMILY,
)
from explorer.session import default_point

PRESSURE_STEP_KPA = 1.0
PHIT_LIMIT = 1.0  # 1/m: |φ_t| of the φ_t box (a 1 m path radius)

USE_MODES = {  # dropdown label -> steady-state USE_MODE (Table 18); None: the file's
    "4: combined slip": 4,
    "3: all, not combined": 3,
    "2: Fy, Mx, Mz only": 2,
    "1: Fx, My only": 1,
    "0: Fz only": 0,
    "−4: combined, mirrored": -4,
    "−3: not combined, mirrored": -3,
    "−2: lateral only, mirrored": -2,
}
SLIDERS = (  # name, label, unit, hint
    ("alpha", "α (deg)", "deg", "Slip angle α (10); ISO: α > 0 gives Fy < 0"),
    ("kappa", "κ (–)", "", "Longitudinal slip κ (9); κ > 0 drives"),
    ("gamma", "γ (deg)", "deg", "Camber (inclination) angle γ"),
    ("Fz", "Fz (N)", "N", "Vertical load Fz"),
    ("Vx", "Vx (m/s)", "m/s", "Forward speed Vx (rolling resistance (84))"),
)
ANGLES = ("alpha", "gamma")


class InputsPanel:
    """Operating point, model, USE_MODE and families, in the current container."""

    def __init__(self, view, gui) -> None:
        self.view = view
        self.session = view.session
        guard = view.guard
        s = self.session
        ranges = s.ranges()
        self.sliders = {}
        with gui.add_folder("Operating point"):
            for name, label, _unit, hint in SLIDERS:
                r = ranges[name]
                value = r.clamp(self._point_value(name))
                handle = gui.add_slider(label, min=r.lo, max=r.hi, step=r.step,
                                        initial_value=value, hint=hint)
                handle.on_update(guard(functools.partial(self._on_slider, name),
                                       on_loop=True))
                self.sliders[name] = handle
            lo, hi, now = self._pressure_kpa()
            self.pressure = gui.add_slider(
                "p (kPa)", min=lo, max=hi, step=PRESSURE_STEP_KPA, initial_value=now,
                visible=s.spec.takes_pressure, hint=self._pressure_hint())
            self.pressure.on_update(guard(self._on_pressure, on_loop=True))
            self.turn_slip = gui.add_checkbox(
                "Turn slip", initial_value=s.settings.turn_slip,
                visible=s.spec.takes_turn_slip,
                hint="The turn-slip equations of the file's [TURNSLIP_COEFFICIENTS] (they "
                     "also route camber through spin, so γ acts differently even at "
                     "φt = 0); off: every ζ = 1")
            self.turn_slip.on_update(guard(self._on_turn_slip))
            self.phit = gui.add_number(
                "φt (1/m)", initial_value=s.point.phit, min=-PHIT_LIMIT, max=PHIT_LIMIT,
                step=0.001, visible=s.spec.takes_turn_slip and s.settings.turn_slip,
                hint="Turn slip φt: the path curvature 1/R (1/m), with the switch on")
            self.phit.on_update(guard(self._on_phit))
            self.beyond = gui.add_checkbox(
                "Beyond validity", initial_value=False,
                hint="Let the sliders go beyond the file's validity range (×1.5)")
            self.beyond.on_update(guard(self._on_beyond))
            self.limits = gui.add_checkbox(
                "Clip to validity", initial_value=True,
                hint="Clip κ, α, γ, Fz to the file's validity range before the formulas "
                     "(the manual's 'extreme input values'); off: extrapolate")
            self.limits.on_update(guard(self._on_limits))
            reset = gui.add_button("Straight running at Fz0", icon=None,
                                   hint="α = κ = γ = 0, Fz = FNOMIN, Vx = LONGVL")
            reset.on_click(guard(self._on_point_reset))
        with gui.add_folder("Model"):
            self.model_dropdown = gui.add_dropdown(
                "Model", options=s.model_labels(), initial_value=s.spec.label,
                hint="The file's model is detected; the models offered are those its "
                     "parameters may be evaluated as, which are not interchangeable")
            self.model_dropdown.on_update(guard(self._on_model))
            self.use_mode = gui.add_dropdown(
                "USE_MODE", options=[self._file_mode_label(), *USE_MODES],
                initial_value=self._file_mode_label(),
                hint="Table 18: which outputs, combined or not; negative mirrors the tyre")
            self.use_mode.on_update(guard(self._on_use_mode))
        with gui.add_folder("Families"):
            self.load_family = gui.add_checkbox(
                "Load family", initial_value=False,
                hint="Curves at " + ", ".join(f"{f:g}" for f in LOAD_FAMILY) + " × FNOMIN")
            self.load_family.on_update(guard(self._on_family))
            self.camber_family = gui.add_checkbox(
                "Camber family", initial_value=False,
                hint="Curves at γ = " + ", ".join(f"{g:+g}°" for g in CAMBER_FAMILY_DEG)
                     + " (" + ", ".join(f"{g:+g}°" for g in CAMBER_FAMILY_WIDE_DEG)
                     + " when the file's camber range reaches ±30°: motorcycle tyres)")
            self.camber_family.on_update(guard(self._on_family))
            self.pressure_family = gui.add_checkbox(
                "Pressure family", initial_value=False, visible=s.spec.takes_pressure,
                hint="Curves at " + ", ".join(PRESSURE_FAMILY) + " (models with "
                     "inflation pressure)")
            self.pressure_family.on_update(guard(self._on_family))
            gui.add_markdown("Drawn on Fy–α, Fx–κ, Mz–α, Mx–α and (loads, pressures) Fy–γ: "
                             "the views Forces, Moments and Camber & load.")
        gui.add_markdown(
            "<small>Plots: **solid** the tyre with its edits, **dashed** the file as "
            "loaded, **red dot** this operating point; families in colour. Axes of "
            "TYDEX W / ISO: α > 0 gives F<sub>y</sub> < 0, κ > 0 drives.</small>")

    def _file_mode_label(self) -> str:
        mode = self.session.tyre.use_mode
        try:
            steady = self.session.spec.steady_use_mode(mode)  # the model's reading
        except ValueError:
            return f"file: {mode}"
        return f"file: {mode} → {steady}"

    def _pressure_hint(self) -> str:
        s = self.session
        made_up = (s.spec.pressure_range_note(s.tyre.params) if s.spec.takes_pressure
                   else None)
        return ("Inflation pressure p, PRESMIN…PRESMAX of the file; starts at INFLPRES "
                "(dp_i = (p − NOMPRES)/NOMPRES)" + (f". Note: {made_up}" if made_up else ""))

    def _pressure_kpa(self) -> tuple[float, float, float]:
        """(lo, hi, now) of the pressure slider in kPa (a placeholder range while the
        model takes no pressure and the slider is hidden)."""
        s = self.session
        if not s.spec.takes_pressure:
            return 100.0, 300.0, 200.0
        lo, hi, default = s.spec.pressure_range(s.tyre.params)
        now = default if s.point.p is None else s.point.p
        lo_k, hi_k = math.floor(lo / 1e3), math.ceil(hi / 1e3)
        return lo_k, hi_k, min(max(now / 1e3, lo_k), hi_k)

    # -- the tyre changed ----------------------------------------------------------------
    def refresh(self) -> None:
        """Model choices, USE_MODE and sliders for a new tyre or model (GUI lock held)."""
        self.model_dropdown.options = self.session.model_labels()
        self.model_dropdown.value = self.session.spec.label
        self.use_mode.options = [self._file_mode_label(), *USE_MODES]
        if self.session.settings.use_mode is None:
            self.use_mode.value = self._file_mode_label()
        self.sync_sliders()
        self._sync_model_inputs()

    def _sync_model_inputs(self) -> None:
        """The pressure and turn-slip controls for the current model (shown or hidden)."""
        spec, s = self.session.spec, self.session
        lo, hi, now = self._pressure_kpa()
        self.pressure.min, self.pressure.max = lo, hi
        self.pressure.value = now
        self.pressure.visible = spec.takes_pressure
        self.pressure.hint = self._pressure_hint()
        self.pressure_family.visible = spec.takes_pressure
        self.turn_slip.visible = spec.takes_turn_slip
        self.phit.visible = spec.takes_turn_slip and s.settings.turn_slip

    # -- operating point -----------------------------------------------------------------
    def _point_value(self, name: str) -> float:
        value = getattr(self.session.point, name)
        return math.degrees(value) if name in ANGLES else value

    def _on_slider(self, name: str, event) -> None:
        r = self.session.ranges()[name]
        value = float(event.target.value)
        if not math.isfinite(value):
            raise ValueError(f"{name}: {value} is not a number")
        value = r.clamp(value)
        self.session.set_point(**{name: math.radians(value) if name in ANGLES else value})
        self.view.request_redraw()

    def sync_sliders(self) -> None:
        """Slider ranges and values from the session (after beyond/limits/new tyre)."""
        ranges = self.session.ranges()
        point = {}
        for name, handle in self.sliders.items():
            r = ranges[name]
            value = r.clamp(self._point_value(name))
            handle.min, handle.max, handle.step = r.lo, r.hi, r.step
            handle.value = value
            point[name] = math.radians(value) if name in ANGLES else value
        self.session.set_point(**point)

    def _on_beyond(self, event) -> None:
        self.session.set_settings(beyond=bool(event.target.value))
        with self.view.gui_lock:
            self.sync_sliders()
        self.view.request_redraw()

    def _on_limits(self, event) -> None:
        self.session.set_settings(limits=bool(event.target.value))
        self.view.request_redraw()

    def _on_point_reset(self, _event) -> None:
        p = default_point(self.session.tyre)
        self.session.set_point(Fz=p.Fz, Vx=p.Vx, alpha=0.0, kappa=0.0, gamma=0.0)
        with self.view.gui_lock:
            self.sync_sliders()
        self.view.request_redraw()

    # -- model and settings --------------------------------------------------------------
    def _on_model(self, event) -> None:
        try:
            self.session.set_model(event.target.value)
        except Exception:
            self.model_dropdown.value = self.session.spec.label  # show what is evaluated
            raise
        self.view.tyre_changed(rebuild=True)
        tyre = self.session.tyre
        defaults = [w for w in tyre.warnings if "take their defaults" in w]
        note = ("" if tyre.model == self.session.detected_model else
                f"The file is {self.session.detected_model}: its parameters are not "
                "interchangeable with this model's. ")
        self.view.notify(f"Evaluated as {tyre.model}",
                         note + (f"{len(defaults)} section(s) with keys taking schema "
                                 "defaults (File tab)." if defaults else ""))

    def _on_use_mode(self, event) -> None:
        self.session.set_settings(use_mode=USE_MODES.get(event.target.value))
        self.view.request_redraw()

    def _on_family(self, _event) -> None:
        self.session.set_settings(load_family=bool(self.load_family.value),
                                  camber_family=bool(self.camber_family.value),
                                  pressure_family=bool(self.pressure_family.value))
        self.view.request_redraw()

    # -- pressure and turn slip ------------------------------------------------------------
    def _on_pressure(self, event) -> None:
        value = float(event.target.value)
        if not math.isfinite(value):
            raise ValueError(f"p: {value} is not a number")
        lo, hi, _ = self._pressure_kpa()
        self.session.set_point(p=min(max(value, lo), hi) * 1e3)
        self.view.request_redraw()

    def _on_turn_slip(self, event) -> None:
        on = bool(event.target.value)
        self.session.set_settings(turn_slip=on)
        with self.view.gui_lock:
            self.phit.visible = on
        self.view.request_redraw()

    def _on_phit(self, event) -> None:
        value = float(event.target.value)
        if not (math.isfinite(value) and abs(value) <= PHIT_LIMIT):
            raise ValueError(f"φt = {value}: give a path curvature within ±{PHIT_LIMIT:g} 1/m")
        self.session.set_point(phit=value)
        self.view.request_redraw()
