"""Tyre-dependent controls: the scaling factors (λ) and the parameter editor.

Both are rebuilt when the tyre or its model changes (MF-Tyre 5.2 and MF-MCTyre 1.1 have
different λ sets, Tables 6–8 and 28–30). Each λ slider is labelled with the manual's
symbol and its file key ("λμy (LMUY)") and carries the explanation as its hint; the
editor reaches every numeric parameter of the file, filtered by key or meaning.

Exact numbers: viser's slider number box clamps to the slider's range and rounds to its
step in the browser, before the server sees the value. So each λ has an exact-entry
text field of its own ("LMUY ="): what is typed there is taken as typed; outside the
slider's range the slider goes to its end and the tab says "outside the usual range";
a value the model refuses (e.g. LFZO ≤ 0, (15)) changes nothing and the tab says why.
Callbacks go through the owning :class:`explorer.view.TabView`'s guard (a panel of
explorer.panels).
"""

from __future__ import annotations

import functools
import logging
import math
from typing import TYPE_CHECKING, TypedDict

from explorer.gui_types import InputHandle, Removable
from explorer.markup import md_text
from models.errors import TyreFileError
from models.schema import find

if TYPE_CHECKING:
    import viser

log = logging.getLogger(__name__)

LAMBDA_GROUPS = ("pure slip", "combined slip", "transient")  # first, in this order


def lambda_groups(specs) -> list[str]:
    """The GUI groups of a model's λ: LAMBDA_GROUPS first, then any other group its
    schema tables give (MF 6.x: "turn slip"), in table order."""
    present = list(dict.fromkeys(spec.group for spec in specs))
    return [g for g in LAMBDA_GROUPS if g in present] + [
        g for g in present if g not in LAMBDA_GROUPS]


def _si_unit(spec) -> str:
    """The SI unit of a parameter from its schema dimension ('' for coefficients)."""
    if spec is None or spec.dimension.is_dimensionless:
        return ""
    symbols = {"length": "m", "angle": "rad", "force": "N", "mass": "kg", "time": "s"}
    parts = []
    for name, exp in vars(spec.dimension).items():
        if exp:
            parts.append(symbols[name] + ("" if exp == 1 else f"^{exp}"))
    return "·".join(parts)


LFZO_MIN = 0.1  # λFz0 slider floor: F'z0 = Fz0·λFz0 (15) divides df_z (14)


def symbol_text(symbol: str) -> str:
    """The schema's symbol as plain label text: 'λ_μy' -> 'λμy'."""
    return symbol.replace("_", "")


def lambda_label(spec) -> str:
    """The slider label: symbol and key, e.g. 'λμy (LMUY)'."""
    return f"{symbol_text(spec.symbol)} ({spec.key})" if spec.symbol else spec.key


def exact_label(key: str) -> str:
    """The label of a λ's exact-entry field."""
    return f"{key} ="


def number_text(value: float) -> str:
    """A value as the exact field shows it (round-trips through float)."""
    return repr(float(value))


class _ParamEditor(TypedDict, total=False):
    """The parameter editor's controls (empty until built)."""

    search: InputHandle
    dropdown: InputHandle
    info: viser.GuiMarkdownHandle
    value: InputHandle


class TyreControls:
    """The "Scaling λ" and "Parameters" tabs of one browser tab."""

    def __init__(self, view, lambda_tab, param_tab) -> None:
        self.view = view
        self.session = view.session
        self.lambda_tab = lambda_tab
        self.param_tab = param_tab
        self.lambdas: dict[str, InputHandle] = {}  # key -> slider
        self.exact: dict[str, InputHandle] = {}  # key -> exact-entry text field
        # markdown: what became of the last exact entry
        self.status: viser.GuiMarkdownHandle | None = None
        self._handles: list[Removable] = []  # removed on rebuild
        self._param: _ParamEditor = {}
        self._param_keys: list[str] = []
        self.build()

    def set_lambda_values(self, keys=None) -> None:
        """Put the sliders and exact fields of ``keys`` (default all) on the session's
        values (after a reset, an undo, a parameter edit)."""
        for key in self.lambdas if keys is None else keys:
            handle = self.lambdas.get(key)
            if handle is not None:
                value = self.session.value(key)
                handle.value = min(max(value, handle.min), handle.max)
                text = number_text(value)
                if self.exact[key].value != text:
                    self.exact[key].value = text

    def build(self) -> None:
        """(Re)build both tabs for the current tyre and model."""
        gui = self.view.client.gui
        for handle in self._handles:
            handle.remove()
        self._handles = []
        self.lambdas = {}
        self.exact = {}
        s = self.session
        tyre = s.tyre
        spec = s.spec
        specs = spec.scaling_factors()
        where = f" ({spec.scaling_tables})" if spec.scaling_tables else ""
        others = ", ".join(f"{p.key} {p.default:g}" for p in specs
                           if isinstance(p.default, float) and p.default != 1.0)
        with self.lambda_tab:
            top = gui.add_markdown(
                f"Scaling factors of **{spec.label}**{where}; hover a key for its "
                f"meaning. Default 1{f' ({others})' if others else ''}. The field under "
                "each slider takes a value exactly as typed (the slider's own box rounds "
                "to 0.01 and stops at its ends).")
            self.status = gui.add_markdown("")
            self._handles += [top, self.status]
            reset_all = gui.add_button("Reset all λ")
            reset_all.on_click(self.view.guard(lambda _e: self._reset_lambdas(None)))
            self._handles.append(reset_all)
            for group in lambda_groups(specs):
                members = [spec for spec in specs if spec.group == group]
                if not members:
                    continue
                folder = gui.add_folder(f"{group.capitalize()} ({len(members)})",
                                        expand_by_default=group == "pure slip")
                self._handles.append(folder)
                with folder:
                    for spec in members:
                        value = float(tyre.params.get(spec.key, 1.0))
                        hi = max(2.0, math.ceil(abs(value) * 1.5 * 10) / 10)
                        lo = min(0.0, math.floor(value * 1.5 * 10) / 10)
                        if spec.key == "LFZO":  # (15): a nominal load must stay positive
                            lo = LFZO_MIN
                        handle = gui.add_slider(
                            lambda_label(spec), min=lo, max=hi, step=0.01,
                            initial_value=min(max(value, lo), hi),
                            hint=f"{spec.key}: {spec.explanation}")
                        handle.on_update(self.view.guard(
                            functools.partial(self._on_lambda, spec.key), on_loop=True))
                        self.lambdas[spec.key] = handle
                        exact = gui.add_text(
                            exact_label(spec.key), number_text(value),
                            hint=f"{lambda_label(spec)} exactly as typed (any number the "
                                 "model takes)")
                        exact.on_update(self.view.guard(
                            functools.partial(self._on_exact, spec.key)))
                        self.exact[spec.key] = exact
                    button = gui.add_button(f"Reset {group} λ")
                    button.on_click(self.view.guard(functools.partial(
                        self._on_reset_group, [m.key for m in members])))
        with self.param_tab:
            self._build_param_editor(gui)

    def _build_param_editor(self, gui) -> None:
        tyre = self.session.tyre
        keys = sorted(k for k, v in tyre.params.items() if isinstance(v, float | int))
        self._param_keys = keys
        intro = gui.add_markdown(
            "Any parameter of the file (SI units; the export writes the file's own "
            "[UNITS]). Type part of a key or of its meaning to filter.")
        search = gui.add_text("Search", "")
        options = self._param_options("")
        dropdown = gui.add_dropdown("Parameter", options=options, initial_value=options[0])
        info = gui.add_markdown("")
        value = gui.add_text("Value (SI)", "")
        apply = gui.add_button("Apply value")
        reset = gui.add_button("Reset to file value")
        self._handles += [intro, search, dropdown, info, value, apply, reset]
        self._param = {"search": search, "dropdown": dropdown, "info": info, "value": value}
        search.on_update(self.view.guard(self._on_param_search))
        dropdown.on_update(self.view.guard(self._on_param_select))
        apply.on_click(self.view.guard(self._on_param_apply))
        reset.on_click(self.view.guard(self._on_param_reset))
        self._show_param(self._selected_key())

    def _param_options(self, text: str) -> list[str]:
        needle = text.strip().lower()
        out = []
        for key in self._param_keys:
            spec = find(key)
            explanation = spec.explanation if spec else ""
            if needle and needle not in key.lower() and needle not in explanation.lower():
                continue
            out.append(f"{key} — {explanation[:48]}" if explanation else key)
        return out[:200] or ["(no match)"]

    def _selected_key(self) -> str | None:
        choice = self._param["dropdown"].value
        key = choice.split(" — ")[0].strip()
        return key if key in self.session.tyre.params else None

    def _show_param(self, key: str | None) -> None:
        if key is None:
            self._param["info"].content = "No parameter matches."
            return
        spec = find(key)
        s = self.session
        now = s.value(key)
        loaded = s.baseline.params.get(key)
        lines = [f"**{md_text(key)}**" + (f" ({spec.symbol}), [{spec.section}]" if spec else "")]
        if spec:
            lines.append(spec.explanation)
        unit = _si_unit(spec)
        lines.append(f"as loaded: `{loaded:.10g}` {unit}, now: `{now:.10g}` {unit}"
                     if loaded is not None else f"not in the file; now `{now:.10g}` {unit}")
        reading = model_reading(key, s.tyre)
        if reading:
            lines.append(reading)
        self._param["info"].content = "  \n".join(lines)
        self._param["value"].value = repr(now)

    def _on_lambda(self, key: str, event) -> None:
        value = float(event.target.value)
        if not math.isfinite(value):
            raise ValueError(f"{key}: {value} is not a number")
        try:
            self.session.edit(key, value)
        except TyreFileError:  # refused (the checker's message is the notice): the slider
            with self.view.gui_lock:  # goes back to the value in force
                self.set_lambda_values([key])
            raise
        self.exact[key].value = number_text(value)
        self.view.request_redraw()

    def _on_exact(self, key: str, event) -> None:
        """A value typed into the exact field: taken as typed, or refused (see module)."""
        text = str(event.target.value).strip()
        try:
            value = float(text)
        except ValueError:
            self._say(f"**{key}**: `{text}` is not a number (nothing changed).")
            return
        if not math.isfinite(value):
            self._say(f"**{key}**: `{text}` is not a finite number (nothing changed).")
            return
        try:
            self.session.edit(key, value)
        except TyreFileError as err:
            self._say(f"⛔ **{key} = {text} refused**: {err.message} "
                      f"(still {number_text(self.session.value(key))}).")
            return
        slider = self.lambdas[key]
        shown = min(max(value, slider.min), slider.max)
        with self.view.gui_lock:
            slider.value = shown
        if shown != value:
            self._say(f"**{key} = {text}** taken as typed: outside the usual range "
                      f"{slider.min:g} … {slider.max:g} of the slider (it stands at its "
                      "end).")
        else:
            self._say("")
        self.view.request_redraw()

    def _say(self, text: str) -> None:
        if self.status is not None and self.status.content != text:
            self.status.content = text

    def _reset_lambdas(self, keys: list[str] | None) -> None:
        keys = list(self.lambdas) if keys is None else keys
        self.session.reset(keys)
        with self.view.gui_lock:
            self.set_lambda_values(keys)
        self.view.request_redraw()

    def _on_reset_group(self, keys: list[str], _event) -> None:
        self._reset_lambdas(keys)

    def _on_param_search(self, event) -> None:
        options = self._param_options(str(event.target.value))
        dropdown = self._param["dropdown"]
        dropdown.options = options
        dropdown.value = options[0]
        self._show_param(self._selected_key())

    def show_selected_param(self) -> None:
        """The parameter editor's text for the session's present values."""
        if self._param:
            self._show_param(self._selected_key())

    def _on_param_select(self, _event) -> None:
        self._show_param(self._selected_key())

    def _on_param_apply(self, _event) -> None:
        key = self._selected_key()
        if key is None:
            raise ValueError("choose a parameter first")
        text = str(self._param["value"].value).strip()
        try:
            value = float(text)
        except ValueError:
            raise ValueError(f"{key}: {text!r} is not a number") from None
        self.session.edit(key, value)
        self._after_param_edit(key)

    def _on_param_reset(self, _event) -> None:
        key = self._selected_key()
        if key is not None:
            self.session.reset([key])
            self._after_param_edit(key)

    def _after_param_edit(self, key: str) -> None:
        with self.view.gui_lock:
            self._show_param(key)
            self.set_lambda_values([key])
        self.view.request_redraw()


def model_reading(key: str, tyre) -> str:
    """What the model uses for ``key`` where that is not the value itself: Q_V2 of a
    SWIFT-Tyre 1.0 file enters (220) as Q_V2/Ω0 (models.swift.effective_q_v2)."""
    if key != "Q_V2" or tyre.params.get("Q_V2") is None:
        return ""
    try:
        from models.swift import effective_q_v2

        used = float(effective_q_v2(tyre))
    except Exception as err:  # a file without what the reading needs: nothing to add
        log.debug("effective Q_V2 not available: %s", err)
        return ""
    written = float(tyre.params["Q_V2"])
    if used == written:
        return f"SWIFT uses it in (220) as written: `{used:.6g}`"
    return (f"SWIFT uses `{used:.6g}` in (220): Q_V2/Ω0 with Ω0 = LONGVL/UNLOADED_RADIUS "
            "(the SWIFT-Tyre 1.0 reading; the file's value is kept as written)")
