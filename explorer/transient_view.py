"""The Transient view: step responses of the relaxation model at the operating point.

A step in α (Fy and Mz) and a step in κ (Fx) from straight running, at the point's
load, camber and speed, integrated by models.transient ((86)–(98) for MF-Tyre 5.2,
(187)–(198) for MF-MCTyre 1.1) and plotted against the distance rolled since the step,
s = Vx·(t − t_step): a first-order lag reaches 1 − 1/e = 63.2 % of its step at s = σ,
so the relaxation length σκ or σα is marked on each force curve (where the tyre's own
curve passes it there, the response is that first-order lag; LSGKP and LSGAL stretch
σ, LGYR scales the gyroscopic part of Mz). The step is the point's α (κ), or 2° (0.02)
when the point has none, said in the chart's title. A model with inflation pressure
(MF-Tyre 6.x) runs at the pressure slider's value, its relaxation lengths too. A
comparison tyre B is run the same way on the same grid and drawn as its own curve
(where B cannot be run, its legend entry says why).
"""

from __future__ import annotations

import functools
import math

import numpy as np

from explorer.compute import OperatingPoint, Plot, Series, Settings, pressure_of

TRANSIENT_PLOTS = ("tr_Fy", "tr_Mz", "tr_Fx")
STEP_ALPHA_DEFAULT = math.radians(2.0)
STEP_KAPPA_DEFAULT = 0.02
LAG_63 = 1.0 - math.exp(-1.0)
SIGMAS_SHOWN = 5.0  # the run covers this many of the longer relaxation length
N_STEPS = 300
V_MIN = 0.5  # m/s: below it the tyre hardly rolls (no relaxation to show); said


def _step_of(value: float, default: float) -> float:
    return value if abs(value) > 1e-9 else default


def _sigmas(tyre, point: OperatingPoint, vx: float, use_mode) -> tuple[float, float]:
    from models.transient import relaxation_lengths, transient_use_mode
    from models.transient.simulate import pressure_input, run_use_mode

    mode = transient_use_mode(run_use_mode(tyre, use_mode))  # the model's reading (124)
    sk, sa, _notes = relaxation_lengths(tyre, point.Fz, point.gamma, vx, use_mode=mode,
                                        **pressure_input(_pressure(tyre, point)))
    return float(sk), float(sa)


def _pressure(tyre, point: OperatingPoint) -> float | None:
    """The slider's inflation pressure (Pa) for a model that takes one, else None."""
    pressure = pressure_of(tyre, point)
    return None if pressure is None else pressure.now


@functools.lru_cache(maxsize=16)
def _runs(tyre, point: OperatingPoint, vx: float, use_mode, limits: bool, duration: float,
          a_step: float, k_step: float):
    """(α-step run, κ-step run) on one grid (cached: the baseline's rarely change)."""
    from models.transient import step_alpha, step_kappa

    common = dict(speed=vx, duration=duration, dt=duration / N_STEPS, at=duration * 0.05,
                  Fz=point.Fz, gamma=point.gamma, use_mode=use_mode, limits=limits,
                  p=_pressure(tyre, point))
    return (step_alpha(tyre, a_step, kappa=0.0, **common),
            step_kappa(tyre, k_step, alpha=0.0, **common))


def transient_plots(tyre, baseline, point: OperatingPoint, settings: Settings,
                    wanted, comparison=None, comparison_label: str = "B") -> dict[str, Plot]:
    """The step-response plots of ``wanted`` (keys of TRANSIENT_PLOTS), with the
    comparison tyre's responses (``comparison``, drawn as ``comparison_label``) if given."""
    vx = max(point.Vx, V_MIN)
    speed_note = (f", Vx = {vx:g} m/s (the point's {point.Vx:g} m/s hardly rolls)"
                  if point.Vx < V_MIN else f", Vx = {vx:.3g} m/s")
    sk, sa = _sigmas(tyre, point, vx, settings.use_mode)
    sk0, sa0 = _sigmas(baseline, point, vx, settings.use_mode)
    sigmas = [sk, sa, sk0, sa0]
    comp_error = ""
    if comparison is not None:
        try:
            sigmas += _sigmas(comparison, point, vx, settings.use_mode)
        except (ValueError, ArithmeticError) as err:  # e.g. a USE_MODE with turn slip
            comp_error = str(err)
    distance = SIGMAS_SHOWN * max(sigmas)
    duration = distance / vx / 0.95  # 5 % straight running before the step
    a_step = _step_of(point.alpha, STEP_ALPHA_DEFAULT)
    k_step = _step_of(point.kappa, STEP_KAPPA_DEFAULT)
    args = (vx, settings.use_mode, settings.limits, duration, a_step, k_step)
    run_a, run_k = _runs(tyre, point, *args)
    base_a, base_k = (run_a, run_k) if baseline is tyre else _runs(baseline, point, *args)
    comp_a = comp_k = None
    if comparison is not None and not comp_error:
        try:
            comp_a, comp_k = _runs(comparison, point, *args)
        except (ValueError, ArithmeticError) as err:
            comp_error = str(err)
    t_step = duration * 0.05
    out: dict[str, Plot] = {}
    a_text = f"α: 0 → {math.degrees(a_step):.3g}°"
    k_text = f"κ: 0 → {k_step:.3g}"
    specs = {
        "tr_Fy": ("Fy", run_a, base_a, sa, "σα", f"Step {a_text}: Fy (87), σα marked"),
        "tr_Mz": ("Mz", run_a, base_a, None, "", f"Step {a_text}: Mz (incl. gyroscopic)"),
        "tr_Fx": ("Fx", run_k, base_k, sk, "σκ", f"Step {k_text}: Fx (86), σκ marked"),
    }
    for key in wanted:
        quantity, run, base, sigma, name, title = specs[key]
        s = vx * (run.t - t_step)  # distance rolled since the step
        y = np.asarray(getattr(run, quantity), dtype=float)
        series = [Series("as loaded", "baseline", np.asarray(getattr(base, quantity), float)),
                  Series(quantity, "current", y)]
        comp = comp_a if run is run_a else comp_k
        if comp is not None:  # after the baseline, under the current curve
            series.insert(1, Series(comparison_label, "comparison",
                                    np.asarray(getattr(comp, quantity), float)))
        elif comparison is not None:  # B could not be run: its legend entry says why
            series.insert(1, Series(f"{comparison_label} (no step response: {comp_error})",
                                    "comparison", np.full(len(s), np.nan)))
        if sigma is not None:
            before, final = float(y[0]), float(y[-1])
            level = before + LAG_63 * (final - before)
            series.append(Series("63.2 % of the step", "guide",
                                 np.where(s >= 0.0, level, np.nan)))
            mark = np.full(len(s), np.nan)
            i = int(np.argmin(np.abs(s - sigma)))
            mark[i] = y[i]
            series.append(Series(f"{name} = {sigma * 1000:.0f} mm", "origin", mark))
        unit = "N·m" if quantity == "Mz" else "N"
        out[key] = Plot(key, title + speed_note, "s = Vx·(t − t_step) (m)",
                        f"{quantity} ({unit})", s, tuple(series))
    return out
