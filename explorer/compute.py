"""Everything the explorer plots, as plain arrays, from one vectorised evaluation per tyre.

:func:`compute_curves` lays the curves, markers and families of the plots asked for (the
GUI asks for the plots on screen) end to end in one input array (a :class:`Batch` of
named blocks, always led by the operating point itself), evaluates the tyre once on it
and slices the result back into plots. The baseline (the file as loaded) is evaluated
the same way, on the main curves only, and can be passed in again when only the edits
changed (the session caches it), so an edit costs exactly one ``Tyre.evaluate`` call.

Conventions of the plots (one place):
- every curve is a cut through the current operating point: Fy–α runs at the current κ,
  γ, Fz and Vx, Fx–κ at the current α, and so on, so the point's marker lies on it;
- each plot's x grid is sorted and contains the operating point's own x, where the
  ``marker`` series holds the value (NaN elsewhere: uPlot draws nothing there);
- the friction-circle plot (Fy–Fx) is parametric: each constant-α curve is its own
  block of the x array with NaN outside it, and the x array starts and ends with an
  unplotted point just beyond the data, so uPlot's x auto-range covers every block;
- the teaching plot is the pure-slip curve (κ = 0, where Gyκ = 1 and SVyκ = 0, so
  Fy = Fy0 of (29)) with the construction of (12) drawn from the point's coefficients.
Angles on the plots are degrees; the model is evaluated in radians.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Collection, Mapping
from dataclasses import dataclass, field, replace
from types import MappingProxyType

import numpy as np

from explorer.batch import Batch
from explorer.construction import Construction
from explorer.plot_specs import OWN_BLOCKS, PLOT_SPECS, PlotSpec
from explorer.ranges import InputRange, nominal_load, slider_ranges

DEG = math.pi / 180.0

N_ALPHA = 181  # points of an α sweep
N_KAPPA = 181  # points of a κ sweep (denser near κ = 0)
N_GAMMA = 91
N_LOAD = 91
N_SPEED = 61
N_ELLIPSE = 61  # κ (α) points of each constant-α (κ) curve of the friction circles
ELLIPSE_ALPHAS_DEG = (-8.0, -4.0, -2.0, 2.0, 4.0, 8.0)  # constant-α curves of Fy–Fx
ELLIPSE_KAPPAS = (-0.1, -0.05, -0.02, 0.02, 0.05, 0.1)  # constant-κ curves of Fy–Fx–α
N_ELLIPSE_RING = 97  # points of the friction ellipse
LOAD_FAMILY = (0.5, 1.0, 1.5)  # × Fz0 (FNOMIN)
PRESSURE_FAMILY = ("PRESMIN", "INFLPRES", "PRESMAX")  # of the model's pressure range
CAMBER_FAMILY_DEG = (-6.0, -3.0, 0.0, 3.0, 6.0)  # car tyres
# Motorcycle tyres (MF-MCTyre files are fitted to ±60°): when the γ slider reaches ±30°.
CAMBER_FAMILY_WIDE_DEG = (-40.0, -20.0, 0.0, 20.0, 40.0)

ROLES = ("current", "baseline", "comparison", "family", "part", "marker", "guide", "level",
         "origin", "measured")  # "part": a term of a sum drawn with it (the M_z parts)
# "measured": the dots of measured data (explorer.overlay).
# "guide": a construction line that does not set the y range; "level": one that does
# (the peaks and asymptotes of the teaching plot stay inside the axes).



# The plots (view, aspect, block, quantity, labels: explorer.plot_specs, one table).
# A plain curve is one quantity along one sweep block (see _Sweeps); the blocks of the
# plots asked for are the only ones evaluated (the GUI asks for the plots on screen),
# and each family block is a copy of its plot's block at another load or camber.
CurvePlot = PlotSpec  # a plot spec with a quantity
CURVE_PLOTS: Mapping[str, PlotSpec] = MappingProxyType(
    {key: spec for key, spec in PLOT_SPECS.items() if spec.quantity})
PLOT_BLOCKS: Mapping[str, str] = MappingProxyType(
    {key: spec.block for key, spec in PLOT_SPECS.items()})
PLOT_KEYS = tuple(PLOT_BLOCKS)
# What "every plot" means when none are named: the plots of the one batch (the
# Transient view's step responses are time simulations, computed only when asked for).
DEFAULT_PLOTS = tuple(k for k in PLOT_KEYS if PLOT_BLOCKS[k] not in OWN_BLOCKS)
FAMILY_PLOTS = frozenset(key for key, c in CURVE_PLOTS.items() if c.families)
# The comparison B is drawn on every plot of a tyre; the playground has no tyre.
PLAYGROUND_NO_B = "B not drawn (the playground has no tyre)"


@dataclass(frozen=True, slots=True)
class OperatingPoint:
    """The inputs of the point being looked at: SI, angles in radians."""

    Fz: float
    kappa: float = 0.0
    alpha: float = 0.0
    gamma: float = 0.0
    Vx: float = 16.7
    p: float | None = None  # inflation pressure (Pa), None: INFLPRES (models that take it)
    phit: float = 0.0  # turn slip φ_t (1/m), used with Settings.turn_slip


@dataclass(frozen=True, slots=True)
class Settings:
    """How the curves are evaluated and which are shown."""

    use_mode: int | None = None  # None: the file's, reduced to its steady-state part
    limits: bool = True  # clip inputs to the validity range
    beyond: bool = False  # sliders and sweeps go beyond the validity range
    load_family: bool = False
    camber_family: bool = False
    pressure_family: bool = False  # models that take pressure: PRESSURE_FAMILY
    turn_slip: bool = False  # models with turn slip: its equations, at OperatingPoint.phit
    sensitivity_key: str = "LMUY"  # the parameter of the Sensitivity view's fan
    sensitivity_plot: str = "Fy_alpha"  # the plot it fans
    # The playground's B, C, D, E, SH, SV (explorer.playground) and the previous setting
    playground: tuple[float, ...] = (10.0, 1.9, 1.0, 0.97, 0.0, 0.0)
    playground_previous: tuple[float, ...] | None = None


@dataclass(frozen=True, slots=True)
class Series:
    label: str
    role: str  # one of ROLES
    y: np.ndarray


@dataclass(frozen=True, slots=True)
class Plot:
    key: str
    title: str
    x_label: str
    y_label: str
    x: np.ndarray
    series: tuple[Series, ...]
    parametric: bool = False  # x unsorted, blocks separated by NaN (Fy–Fx)

    @property
    def layout(self) -> tuple[tuple[str, str], ...]:
        """(label, role) of each series: when this changes the chart must be rebuilt."""
        return tuple((s.label, s.role) for s in self.series)

    @property
    def current(self) -> Series:
        """The current tyre's curve (the one series of role "current")."""
        return next(s for s in self.series if s.role == "current")

    def series_named(self, label: str) -> Series:
        for s in self.series:
            if s.label == label:
                return s
        raise KeyError(label)

    def y_extent(self) -> tuple[float, float]:
        """Min and max over every series but the guides (levels count), NaN ignored;
        (0, 0) if none.

        A series without a finite minimum (maximum) does not count for it."""
        ys = [s.y for s in self.series if s.role != "guide" and len(s.y)]  # levels count
        if not ys:
            return (0.0, 0.0)
        # Fast path, same result: if the NaN-skipping min and max over all the series
        # together are finite, no series holds ±inf, and each bound is attained by a
        # series whose own bound is then that finite value.
        values = np.concatenate(ys)
        lo, hi = float(np.fmin.reduce(values)), float(np.fmax.reduce(values))
        if math.isfinite(lo) and math.isfinite(hi):
            return (lo, hi)
        if all(len(y) == len(ys[0]) for y in ys):  # as every plot here: x's length
            rows = np.vstack(ys)  # one reduction per bound for all the series
            lows, highs = np.fmin.reduce(rows, axis=1), np.fmax.reduce(rows, axis=1)
        else:
            lows = np.array([np.fmin.reduce(y) for y in ys])  # fmin/fmax skip NaN
            highs = np.array([np.fmax.reduce(y) for y in ys])
        lows, highs = lows[np.isfinite(lows)], highs[np.isfinite(highs)]
        lo = float(lows.min()) if lows.size else math.inf
        hi = float(highs.max()) if highs.size else -math.inf
        return (lo, hi) if lo <= hi else (0.0, 0.0)


@dataclass(frozen=True)
class CurveSet:
    """The result of one :func:`compute_curves`: plots plus the point's numbers."""

    plots: dict[str, Plot]
    point: dict[str, float]  # outputs and intermediates at the operating point
    clipped: dict[str, bool]  # which inputs of the operating point the limits changed
    # (a models.result.PointFlags: its low_load says what the model does below FZMIN)
    evaluations: int  # Tyre.evaluate calls made for this set (1, or 2 with a new baseline)
    baseline_samples: Mapping[str, Mapping[str, np.ndarray]] = field(repr=False)
    # The comparison tyre (B): its samples and outputs at the point (to cache), or None
    comparison_samples: tuple | None = field(default=None, repr=False)
    # False: the baseline and comparison curves are those of an earlier operating point
    # whose sweeps are the same (Session.curves(follow=True)); the complete set follows
    complete: bool = True

    @property
    def comparison_point(self) -> Mapping[str, float]:
        """The comparison tyre's outputs at the operating point ({} without one)."""
        return self.comparison_samples[1] if self.comparison_samples else {}



# Quantities read back from an evaluation (the intermediates of the teaching view too).
POINT_QUANTITIES = (
    "Fx", "Fy", "Fz", "Mx", "My", "Mz",
    "Bx", "Cx", "Dx", "Ex", "Kx", "SHx", "SVx", "kappa_x",
    "By", "Cy", "Dy", "Ey", "Ky", "SHy", "SVy", "alpha_y",
    "Bt", "Ct", "Dt", "Et", "SHt", "alpha_t", "t", "Mzr", "Dr", "Br",
    "Gxa", "Gyk", "SVyk", "Fx0", "Fy0", "Re", "dfz", "muy", "mux",
    "Bgam", "Cgam", "Egam", "Kgam", "gamma_y",  # MF-MCTyre's camber part of (128)
    "Fy_prime", "s", "Fy0_gamma0",  # the M_z parts (76), (143)
    "Bxa", "Cxa", "Exa", "SHxa", "Byk", "Cyk", "Eyk", "SHyk", "DVyk",  # (56)–(75)
    "Fz_eval", "kappa_eval", "alpha_eval", "gamma_eval",
    "dpi", "p_eval",  # models with inflation pressure (MF-Tyre 6.x)
)
# What the readout of every view shows; the Teaching view shows them all.
OUTPUT_QUANTITIES = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
TEACHING_PLOTS = frozenset({"teach_Fy", "teach_t", "teach_Fx", "teach_Mz"})
WEIGHTING_PLOTS = frozenset({"Gxa_alpha", "Gyk_kappa"})  # explorer.weighting_view
# Read for the M_z parts: (76) −t·F'_y + M_zr + s·F_x; (41) / (143) −t·F_y0 + M_zr.
MZ_PART_QUANTITIES = ("Mzr", "Fy_prime", "s", "Fy0", "Fy0_gamma0")
CURVE_QUANTITIES = ("Fx", "Fy", "Mx", "My", "Mz", "Gxa", "Gyk", "Re", "t")


@functools.lru_cache(maxsize=64)
def _grid(r: InputRange, n: int, *, dense_near_zero: bool = False) -> np.ndarray:
    """A sweep over the range (cached: ranges change only with the tyre or "beyond")."""
    grid = _make_grid(r, n, dense_near_zero)
    grid.flags.writeable = False
    return grid


def _make_grid(r: InputRange, n: int, dense_near_zero: bool) -> np.ndarray:
    u = np.linspace(-1.0, 1.0, n)
    if dense_near_zero and r.lo < 0.0 < r.hi:
        # κ: sinh spacing puts the points where the slip stiffness acts.
        s = np.sinh(2.5 * u) / math.sinh(2.5)
        return np.where(s < 0, -s * r.lo, s * r.hi)
    return r.lo + (u + 1.0) * 0.5 * (r.hi - r.lo)


def _with_point(grid: np.ndarray, x_now: float) -> tuple[np.ndarray, int]:
    """The grid with the operating point's x inserted (sorted) and its index."""
    i = int(np.searchsorted(grid, x_now))
    out = np.empty(len(grid) + 1)  # np.insert does the same with much more Python around it
    out[:i] = grid[:i]
    out[i] = x_now
    out[i + 1:] = grid[i:]
    return out, i


@functools.lru_cache(maxsize=256)
def _swept(r: InputRange, n: int, x_now: float, dense_near_zero: bool = False
           ) -> tuple[np.ndarray, int]:
    """:func:`_grid` with the point inserted (cached: a slider moves one input at a
    time, so the other sweeps are the same as last time)."""
    grid, i = _with_point(_grid(r, n, dense_near_zero=dense_near_zero), x_now)
    grid.flags.writeable = False
    return grid, i


@functools.lru_cache(maxsize=256)
def _swept_from_zero(hi: float, n: int, x_now: float) -> tuple[np.ndarray, int]:
    """0 … hi in n steps with the point inserted (speed and load sweeps; cached)."""
    grid, i = _with_point(_from_zero(hi, n), x_now)
    grid.flags.writeable = False
    return grid, i


@functools.lru_cache(maxsize=64)
def _from_zero(hi: float, n: int) -> np.ndarray:
    grid = np.linspace(0.0, hi, n)
    grid.flags.writeable = False
    return grid


def camber_family(r: InputRange) -> tuple[float, ...]:
    """The camber angles (deg) of the camber family, within the γ slider range."""
    family = CAMBER_FAMILY_WIDE_DEG if min(-r.lo, r.hi) >= 30.0 else CAMBER_FAMILY_DEG
    return tuple(g for g in family if r.lo - 1e-9 <= g <= r.hi + 1e-9)


class _Sweeps:
    """The x grids (plot units) and the index of the operating point in each, each made
    when first asked for (a redraw asks only for those of the plots on screen)."""

    def __init__(self, point: OperatingPoint, ranges: Mapping[str, InputRange]) -> None:
        self._point, self._ranges = point, ranges

    @functools.cached_property
    def _alpha(self) -> tuple[np.ndarray, int]:
        return _swept(self._ranges["alpha"], N_ALPHA, self._point.alpha / DEG)

    @functools.cached_property
    def _kappa(self) -> tuple[np.ndarray, int]:
        return _swept(self._ranges["kappa"], N_KAPPA, self._point.kappa, dense_near_zero=True)

    @functools.cached_property
    def _gamma(self) -> tuple[np.ndarray, int]:
        return _swept(self._ranges["gamma"], N_GAMMA, self._point.gamma / DEG)

    @functools.cached_property
    def _speed(self) -> tuple[np.ndarray, int]:
        vx = self._point.Vx
        return _swept_from_zero(max(self._ranges["Vx"].hi, vx), N_SPEED, vx)

    @functools.cached_property
    def _load(self) -> tuple[np.ndarray, int]:
        fz = self._point.Fz
        return _swept_from_zero(max(self._ranges["Fz"].hi, fz), N_LOAD, fz)

    alpha = property(lambda self: self._alpha[0])  # deg
    i_alpha = property(lambda self: self._alpha[1])
    kappa = property(lambda self: self._kappa[0])
    i_kappa = property(lambda self: self._kappa[1])
    gamma = property(lambda self: self._gamma[0])  # deg
    i_gamma = property(lambda self: self._gamma[1])
    speed = property(lambda self: self._speed[0])  # m/s
    i_speed = property(lambda self: self._speed[1])
    load = property(lambda self: self._load[0])  # N
    i_load = property(lambda self: self._load[1])
    teach_alpha = alpha  # deg: the α grid of the teaching plot (κ = 0)
    i_teach = i_alpha

    @property
    def ellipse_kappa(self) -> np.ndarray:
        return _grid(self._ranges["kappa"], N_ELLIPSE, dense_near_zero=True)

    @property
    def ellipse_alphas(self) -> tuple[float, ...]:
        """deg, the current α last."""
        return (*ELLIPSE_ALPHAS_DEG, self._point.alpha / DEG)

    @property
    def ellipse_alpha(self) -> np.ndarray:
        """deg: the α sweep of each constant-κ curve."""
        return _grid(self._ranges["alpha"], N_ELLIPSE)

    @property
    def ellipse_kappas(self) -> tuple[float, ...]:
        """The constant κ of the α sweeps, the current κ last."""
        return (*ELLIPSE_KAPPAS, self._point.kappa)


def _sweeps(point: OperatingPoint, ranges: Mapping[str, InputRange]) -> _Sweeps:
    return _Sweeps(point, ranges)


@dataclass(frozen=True, slots=True)
class Pressure:
    """The inflation pressures of a model that takes pressure (Pa)."""

    now: float  # the operating point's (INFLPRES when the point leaves it open)
    family: tuple[float, ...]  # PRESSURE_FAMILY: PRESMIN, INFLPRES, PRESMAX


def pressure_of(tyre, point: OperatingPoint) -> Pressure | None:
    """The pressures the curves of ``tyre`` are evaluated at; None: it takes none."""
    spec = tyre.spec
    if not spec.takes_pressure:
        return None
    lo, hi, default = spec.pressure_range(tyre.params)
    return Pressure(default if point.p is None else point.p, (lo, default, hi))


def point_inputs(tyre, point: OperatingPoint, settings: Settings) -> dict[str, object]:
    """Every extra keyword input of ``tyre.evaluate`` at the point (p=, phit=, turn_slip=
    for the models that take them): for evaluations outside a Batch."""
    pressure = pressure_of(tyre, point)
    extra = model_inputs(tyre, point, settings)
    return {**extra, "p": pressure.now} if pressure is not None else extra


def model_inputs(tyre, point: OperatingPoint, settings: Settings) -> dict[str, object]:
    """The turn-slip inputs of a model with turn slip (the batch passes p itself)."""
    if not tyre.spec.takes_turn_slip:
        return {}
    return {"phit": point.phit, "turn_slip": settings.turn_slip}


def _add_blocks(batch: Batch, sw: _Sweeps, point: OperatingPoint, settings: Settings,
                fz0: float, ranges: Mapping[str, InputRange], blocks: frozenset[str],
                family_blocks: frozenset[str], *, all_ellipse_rows: bool,
                pressure: Pressure | None = None) -> None:
    """The operating point itself (one point, block "point"), then the sweeps in
    ``blocks`` and the load, camber and pressure families of ``family_blocks``
    (``pressure``: the model's, None for a model without pressure)."""
    p = point
    add = functools.partial(batch.add, p=pressure.now if pressure else None)
    add("point", Fz=p.Fz, kappa=p.kappa, alpha=p.alpha, gamma=p.gamma, Vx=p.Vx)
    a = sw.alpha * DEG if blocks & {"alpha", "teach"} or family_blocks else None
    g = sw.gamma * DEG if "gamma" in blocks else None
    if "alpha" in blocks:
        add("alpha", Fz=p.Fz, kappa=p.kappa, alpha=a, gamma=p.gamma, Vx=p.Vx)
    if "kappa" in blocks:
        add("kappa", Fz=p.Fz, kappa=sw.kappa, alpha=p.alpha, gamma=p.gamma, Vx=p.Vx)
    if "gamma" in blocks:
        add("gamma", Fz=p.Fz, kappa=p.kappa, alpha=p.alpha, gamma=g, Vx=p.Vx)
    if "speed" in blocks:
        add("speed", Fz=p.Fz, kappa=p.kappa, alpha=p.alpha, gamma=p.gamma, Vx=sw.speed)
    if "load" in blocks:
        add("load", Fz=sw.load, kappa=p.kappa, alpha=p.alpha, gamma=p.gamma, Vx=p.Vx)
    if "ellipse" in blocks:
        # Friction circle: κ sweeps at constant α (rows), the current α last.
        ea = np.asarray(sw.ellipse_alphas if all_ellipse_rows else sw.ellipse_alphas[-1:])
        add("ellipse", Fz=p.Fz, kappa=sw.ellipse_kappa[None, :],
            alpha=ea[:, None] * DEG, gamma=p.gamma, Vx=p.Vx)
    if "ellipse_a" in blocks:
        # Friction circle: α sweeps at constant κ (rows), the current κ last.
        ek = np.asarray(sw.ellipse_kappas if all_ellipse_rows else sw.ellipse_kappas[-1:])
        add("ellipse_a", Fz=p.Fz, kappa=ek[:, None],
            alpha=sw.ellipse_alpha[None, :] * DEG, gamma=p.gamma, Vx=p.Vx)
    if "teach" in blocks and p.kappa != 0.0:  # pure slip (κ = 0); else the α block is it
        add("teach", Fz=p.Fz, kappa=0.0, alpha=a, gamma=p.gamma, Vx=p.Vx)
    if "teachx" in blocks and p.alpha != 0.0:  # pure slip (α = 0); else the κ block is it
        add("teachx", Fz=p.Fz, kappa=sw.kappa, alpha=0.0, gamma=p.gamma, Vx=p.Vx)
    # Each family curve is its plot's sweep at another load or camber (like= its block).
    sweeps = {"alpha": dict(kappa=p.kappa, alpha=a), "kappa": dict(kappa=sw.kappa, alpha=p.alpha),
              "gamma": dict(kappa=p.kappa, alpha=p.alpha)}
    if settings.load_family:
        for j, f in enumerate(LOAD_FAMILY):
            for block in ("alpha", "kappa", "gamma"):
                if block in family_blocks:
                    add(f"{block}.load{j}", like=block, Fz=f * fz0, Vx=p.Vx,
                        gamma=g if block == "gamma" else p.gamma, **sweeps[block])
    if settings.camber_family:
        for j, gd in enumerate(camber_family(ranges["gamma"])):
            for block in ("alpha", "kappa"):  # (a camber family of Fy–γ makes no sense)
                if block in family_blocks:
                    add(f"{block}.camber{j}", like=block, Fz=p.Fz, gamma=gd * DEG,
                        Vx=p.Vx, **sweeps[block])
    if settings.pressure_family and pressure is not None:
        for j, pj in enumerate(pressure.family):
            for block in ("alpha", "kappa", "gamma"):
                if block in family_blocks:
                    add(f"{block}.pressure{j}", like=block, p=pj, Fz=p.Fz, Vx=p.Vx,
                        gamma=g if block == "gamma" else p.gamma, **sweeps[block])


def blocks_of(plots: frozenset[str], kappa: float, alpha: float = 0.0
              ) -> tuple[frozenset[str], frozenset[str]]:
    """(sweep blocks, family blocks) that ``plots`` are drawn from at this κ and α."""
    unknown = plots - PLOT_BLOCKS.keys()
    if unknown:
        raise KeyError(f"no plot {sorted(unknown)[0]!r}")
    blocks = {PLOT_BLOCKS[k] for k in plots}
    if "teach" in blocks and kappa == 0.0:
        blocks.add("alpha")  # at κ = 0 the α sweep is the pure-slip curve
    if "teachx" in blocks and alpha == 0.0:
        blocks.add("kappa")  # at α = 0 the κ sweep is the pure-slip curve
    return frozenset(blocks), frozenset(PLOT_BLOCKS[k] for k in plots & FAMILY_PLOTS)


def _marker(n: int, i: int, y: np.ndarray) -> np.ndarray:
    m = np.full(n, np.nan)
    m[i] = y[i]
    return m


def _family_series(cur, block: str, q: str, settings: Settings, fz0: float,
                   gamma_r: InputRange, *, camber: bool = True,
                   pressure: Pressure | None = None) -> list[Series]:
    out: list[Series] = []
    if settings.load_family:
        for j, f in enumerate(LOAD_FAMILY):
            out.append(Series(f"Fz = {f * fz0:.0f} N", "family", cur[f"{block}.load{j}"][q]))
    if settings.camber_family and camber and f"{block}.camber0" in cur:
        for j, gd in enumerate(camber_family(gamma_r)):
            out.append(Series(f"γ = {gd:+.0f}°", "family", cur[f"{block}.camber{j}"][q]))
    if settings.pressure_family and pressure is not None and f"{block}.pressure0" in cur:
        for j, pj in enumerate(pressure.family):
            out.append(Series(f"p = {pj / 1e3:.0f} kPa", "family",
                              cur[f"{block}.pressure{j}"][q]))
    return out


def _curve_plot(key: str, c: CurvePlot, sw: _Sweeps, cur, base,
                families: list[Series]) -> Plot:
    x, i = getattr(sw, c.block), getattr(sw, f"i_{c.block}")
    y, base_y = cur[c.block][c.quantity], base[c.block][c.quantity]
    if c.scale != 1.0:  # else the curves stay views into the evaluation
        y, base_y = y * c.scale, base_y * c.scale
        families = [replace(s, y=s.y * c.scale) for s in families]
    # Drawing order: baseline and families under the current curve, the marker on top.
    series = [Series("as loaded", "baseline", base_y), *families]
    series.append(Series(c.y_label.split(" ")[0], "current", y))
    series.append(Series("operating point", "marker", _marker(len(x), i, y)))
    return Plot(key, c.title, c.x_label, c.y_label, x, tuple(series))


def _ellipse_plot(sw: _Sweeps, cur, base, pt: Mapping[str, float], families: bool,
                  key: str = "Fy_Fx") -> Plot:
    """Fy–Fx (parametric, see module): constant-α curves while κ sweeps ("Fy_Fx") or
    constant-κ curves while α sweeps ("Fy_Fx_alpha"), each a NaN-separated block, and the
    friction ellipse (|μx|·Fz, |μy|·Fz) = (|D_x|, |D_y|) of (20), (33) at the point."""
    if key == "Fy_Fx":
        block, n, values = "ellipse", len(sw.ellipse_kappa), sw.ellipse_alphas
        labels = [f"α = {a:+.0f}°" for a in values[:-1]]
        current, title = "Fy at current α", "Friction circle: Fy–Fx, κ sweeping at constant α"
    else:
        block, n, values = "ellipse_a", len(sw.ellipse_alpha), sw.ellipse_kappas
        labels = [f"κ = {k:+.2f}" for k in values[:-1]]
        current, title = "Fy at current κ", "Friction circle: Fy–Fx, α sweeping at constant κ"
    rows_x = cur[block]["Fx"].reshape(-1, n)
    rows_y = cur[block]["Fy"].reshape(-1, n)
    base_x = base[block]["Fx"].reshape(-1, n)[-1]
    base_y = base[block]["Fy"].reshape(-1, n)[-1]
    point_x, point_y = pt["Fx"], pt["Fy"]
    # x: [pad] rows of the sweeps, the baseline row, the point [pad]; each series is
    # NaN but for its own block (one row of a NaN-filled array).
    rows = len(rows_x)
    total = (rows + 1) * n + 1
    x = np.empty(total + 2)
    xs = x[1:-1]
    xs[:rows * n] = rows_x.reshape(-1)
    xs[rows * n:-1] = base_x
    xs[-1] = point_x
    _pad_ends(x)
    ys = np.full((rows + 2, total + 2), np.nan)  # family rows…, current, baseline, point
    for k in range(rows):
        ys[k, 1 + k * n:1 + (k + 1) * n] = rows_y[k]
    ys[rows, 1 + rows * n:1 + (rows + 1) * n] = base_y
    ys[rows + 1, total] = point_y

    series: list[Series] = []
    for k, label in enumerate(labels if families else []):
        series.append(Series(label, "family", ys[k]))
    series.append(Series("as loaded", "baseline", ys[rows]))
    series.append(Series(current, "current", ys[rows - 1]))
    series.append(Series("operating point", "marker", ys[rows + 1]))
    plot = Plot(key, title, "Fx (N)", "Fy (N)", x, tuple(series), parametric=True)
    theta = np.linspace(0.0, 2.0 * math.pi, N_ELLIPSE_RING)
    ax, ay = abs(pt.get("Dx", math.nan)), abs(pt.get("Dy", math.nan))
    return _append_parametric(plot, ax * np.cos(theta), ay * np.sin(theta),
                              "friction ellipse (|μx|·Fz, |μy|·Fz)", "level", after="marker")


def _pad_ends(x: np.ndarray) -> None:
    """The unplotted first and last x just beyond the data (the x range covers it)."""
    inner = x[1:-1]
    finite = inner[np.isfinite(inner)]
    lo, hi = (float(finite.min()), float(finite.max())) if finite.size else (-1.0, 1.0)
    pad = 0.005 * max(hi - lo, 1.0)
    x[0], x[-1] = lo - pad, hi + pad


def _append_parametric(plot: Plot, bx: np.ndarray, by: np.ndarray, label: str, role: str,
                       *, after: str) -> Plot:
    """A parametric plot with one more NaN-separated block (bx, by), its series placed
    after the first series of role ``after``."""
    n = len(bx)
    x = np.concatenate([plot.x[:-1], bx, plot.x[-1:]])
    _pad_ends(x)
    gap = np.full(n, np.nan)
    old = [replace(s, y=np.concatenate([s.y[:-1], gap, s.y[-1:]])) for s in plot.series]
    y = np.full(len(x), np.nan)
    y[len(plot.x) - 1:-1] = by
    at = next((i + 1 for i, s in enumerate(old) if s.role == after), len(old))
    old.insert(at, Series(label, role, y))
    return replace(plot, x=x, series=tuple(old))


def level_series(c: Construction, right: np.ndarray, *, phase: str = "") -> list[Series]:
    """The peak and asymptote guides of one Magic Formula curve, each drawn on its side of
    the shifted origin only (``right``: x at or beyond it); a side whose sine argument never
    passes ±π/2 has no peak (it rises to its asymptote). ``phase`` labels a phase inside
    the sine (MF-MCTyre's φγ)."""
    levels: list[Series] = []
    for sign, keep in ((1, right), (-1, ~right)):
        s = c.side(sign)
        if s.peak is not None:
            levels.append(Series(f"peak {'' if s.peak_sign > 0 else '−'}D", "level",
                                 np.where(keep, s.peak, np.nan)))
        angle = ("" if s.angle - c.phi >= 0.0 else "−") + "Cπ/2"
        levels.append(Series(f"asymptote D·sin({angle}{phase})", "level",
                             np.where(keep, s.asymptote, np.nan)))
    return levels


def fy_construction(pt: Mapping[str, float]) -> Construction:
    """The construction of the pure-slip F_y0 curve from the point's coefficients: (12)
    with (29)–(39) in MF-Tyre 5.2; (128)–(141) in MF-MCTyre 1.1 (no S_Vy, the camber
    phase φγ inside the sine)."""
    return Construction(pt["By"], pt["Cy"], pt["Dy"], pt["Ey"], pt["SHy"],
                        pt.get("SVy", 0.0), camber_phase(pt))


def _teaching_plot(sw: _Sweeps, cur, base, pt: dict[str, float]) -> tuple[Plot, Plot]:
    """Fy0–α at κ = 0 with the construction of (12) / (128), and the trail t–α."""
    block = "teach" if "teach" in cur else "alpha"
    x = sw.teach_alpha
    fy, fy_base = cur[block]["Fy"], base[block]["Fy"]
    c = fy_construction(pt)
    mc = "Cgam" in pt
    x0 = c.origin / DEG  # where α_y = 0 ((30) / (129)): the shifted origin
    right = x >= x0
    V0, slope_k = c.origin_value, c.slope

    levels = level_series(c, right, phase=" + φγ" if mc else "")
    line = V0 + slope_k * (x * DEG + c.SH)  # tangent at the shifted origin
    line = np.where(np.abs(line - V0) <= 1.15 * abs(c.D), line, np.nan)
    origin = np.full(len(x), np.nan)
    origin[int(np.argmin(np.abs(x - x0)))] = V0
    series = (
        Series("as loaded", "baseline", fy_base),
        Series("Fy0 (κ = 0)", "current", fy),
        *levels,
        Series("slope at the shifted origin" + (" K·cos φγ" if mc else " K = BCD"), "guide",
               line),
        Series("D·sin φγ level" if mc else "SV level", "guide", np.full(len(x), V0)),
        Series("shifted origin (α_y = 0)", "origin", origin),
        Series("operating point (κ = 0)", "marker", _marker(len(x), sw.i_teach, fy)),
    )
    title = ("Magic Formula (128) for Fy0 with the camber phase φγ: peak, slope, asymptotes"
             if mc else "Magic Formula (12) for Fy0: peak, slope, asymptote, shifts")
    fy_plot = Plot("teach_Fy", title, "α (deg)", "Fy (N)", x, series)
    t = cur[block]["t"]
    t_series = (
        Series("as loaded", "baseline", base[block]["t"]),
        Series("t", "current", t),
        Series("operating point", "marker", _marker(len(x), sw.i_teach, t)),
    )
    t_plot = Plot("teach_t", "Pneumatic trail t " + ("(144)" if mc else "(42)")
                  + ": cosine version (13)", "α (deg)", "t (m)", x, t_series)
    return fy_plot, t_plot


def fx_construction(pt: Mapping[str, float]) -> Construction:
    """The construction of the pure-slip F_x0 curve: (12) with (17)–(27) (MF-MCTyre
    (115)–(126), the same form); x = κ + S_Hx, K_x = B_x·C_x·D_x (21)."""
    return Construction(pt["Bx"], pt["Cx"], pt["Dx"], pt["Ex"], pt["SHx"], pt.get("SVx", 0.0))


def _teaching_fx_plot(sw: _Sweeps, cur, base, pt: Mapping[str, float]) -> Plot:
    """Fx0–κ at α = 0 with the construction of (12): peaks, asymptotes, slope K_x."""
    block = "teachx" if "teachx" in cur else "kappa"
    x = sw.kappa
    fx, fx_base = cur[block]["Fx"], base[block]["Fx"]
    c = fx_construction(pt)
    right = x >= c.origin
    levels = level_series(c, right)
    V0 = c.origin_value
    line = V0 + c.slope * (x - c.origin)
    line = np.where(np.abs(line - V0) <= 1.15 * abs(c.D), line, np.nan)
    origin = np.full(len(x), np.nan)
    origin[int(np.argmin(np.abs(x - c.origin)))] = V0
    marker = _marker(len(x), sw.i_kappa, fx)
    series = (
        Series("as loaded", "baseline", fx_base),
        Series("Fx0 (α = 0)", "current", fx),
        *levels,
        Series("slope at the shifted origin Kx = BCD", "guide", line),
        Series("SV level", "guide", np.full(len(x), c.SV)),
        Series("shifted origin (κ_x = 0)", "origin", origin),
        Series("operating point (α = 0)", "marker", marker),
    )
    return Plot("teach_Fx", "Magic Formula (12) for Fx0: peak, slope Kx, asymptote, shifts",
                "κ (–)", "Fx (N)", x, series)


def combined_mode(tyre, settings: Settings) -> bool:
    """Whether the curves are evaluated with combined slip (USE_MODE 4)."""
    mode = tyre.use_mode if settings.use_mode is None else settings.use_mode
    return abs(tyre.spec.steady_use_mode(mode)) >= 4  # the model's reading (MF 6.x: 124)


def _mz_parts_plot(sw: _Sweeps, cur, base, combined: bool) -> Plot:
    """M_z–α at κ = 0 drawn as its parts: −t·F_y (the pneumatic trail's moment) and the
    residual torque M_zr (and s·F_x in combined slip): (76) M_z = −t·F'_y + M_zr + s·F_x;
    without combined slip (41) M_z0 = −t·F_y0 + M_zr (MF-MCTyre (143): F_y0 at γ = 0)."""
    block = "teach" if "teach" in cur else "alpha"
    q = cur[block]
    x = sw.teach_alpha
    if combined and "Fy_prime" in q:
        force, force_name = q["Fy_prime"], "F′y"
    else:
        force, force_name = (q["Fy0_gamma0"], "Fy0,γ=0") if "Fy0_gamma0" in q else (
            q["Fy0"], "Fy0")
    series = [Series("as loaded", "baseline", base[block]["Mz"]),
              Series(f"−t·{force_name}", "part", -q["t"] * force),
              Series("Mzr (residual torque)", "part", q["Mzr"])]
    if combined and "s" in q:
        series.append(Series("s·Fx", "part", q["s"] * q["Fx"]))
    series += [Series("Mz", "current", q["Mz"]),
               Series("operating point (κ = 0)", "marker", _marker(len(x), sw.i_teach,
                                                                   q["Mz"]))]
    title = ("Mz = −t·F′y + Mzr + s·Fx (76) as its parts, κ = 0" if combined
             else "Mz0 = −t·Fy + Mzr (41) as its parts, κ = 0")
    return Plot("teach_Mz", title, "α (deg)", "Mz (N·m)", x, tuple(series))


def camber_phase(pt: Mapping[str, float]) -> float:
    """φγ = Cγ·arctan{Bγ·γy − Eγ·(Bγ·γy − arctan(Bγ·γy))} of MF-MCTyre (128); else 0."""
    if "Cgam" not in pt:
        return 0.0
    bg = pt["Bgam"] * pt["gamma_y"]
    return pt["Cgam"] * math.atan(bg - pt["Egam"] * (bg - math.atan(bg)))


@functools.lru_cache(maxsize=16)
def ranges_of(baseline, beyond: bool) -> Mapping[str, InputRange]:
    """The slider ranges of an (immutable) baseline tyre, read-only: built once per tyre
    and "beyond" setting rather than once per redraw."""
    return MappingProxyType(slider_ranges(baseline.params, beyond=beyond))


def baseline_key(point: OperatingPoint, settings: Settings, baseline,
                 plots: frozenset[str] = frozenset(PLOT_KEYS)) -> tuple:
    """What the baseline samples depend on (the session caches them by this key)."""
    s = settings
    return (id(baseline), point, s.use_mode, s.limits, s.beyond, s.load_family,
            s.camber_family, s.pressure_family, s.turn_slip, plots)


def compute_curves(
    tyre,
    baseline,
    point: OperatingPoint,
    settings: Settings,
    *,
    plots: Collection[str] | None = None,
    baseline_samples: Mapping[str, Mapping[str, np.ndarray]] | None = None,
    comparison=None,
    comparison_label: str = "B",
    comparison_samples: tuple | None = None,
) -> CurveSet:
    """The plots ``plots`` (plot keys; default DEFAULT_PLOTS) for ``tyre`` at ``point``,
    against ``baseline``, and the numbers of the operating point.

    One ``tyre.evaluate`` call for the tyre, over the blocks those plots need; a second
    for the baseline unless ``baseline_samples`` (from an earlier set at the same point,
    settings and plots) is given or the tyre is the baseline itself; a third for the
    ``comparison`` tyre (B, drawn on every plot as ``comparison_label``) unless its
    ``comparison_samples`` are given.
    """
    wanted = frozenset(DEFAULT_PLOTS if plots is None else plots)
    blocks, family_blocks = blocks_of(wanted, point.kappa, point.alpha)
    ranges = ranges_of(baseline, settings.beyond)
    fz0 = nominal_load(tyre.params)
    sw = _sweeps(point, ranges)
    pressure = pressure_of(tyre, point)
    inputs = model_inputs(tyre, point, settings)
    batch = Batch()
    _add_blocks(batch, sw, point, settings, fz0, ranges, blocks, family_blocks,
                all_ellipse_rows=True, pressure=pressure)
    # The point's intermediates are read only for the teaching view (or all plots).
    # (and for the weighting functions' construction: their B, C, E, S_H at the point).
    point_names = POINT_QUANTITIES if wanted & (TEACHING_PLOTS | WEIGHTING_PLOTS) \
        or plots is None \
        else OUTPUT_QUANTITIES + (("Dx", "Dy", "mux", "muy")  # the friction ellipse
                                  if wanted & {"Fy_Fx", "Fy_Fx_alpha"} else ())
    quantities = CURVE_QUANTITIES + (MZ_PART_QUANTITIES if "teach_Mz" in wanted else ()) \
        + (("alpha_s", "kappa_s") if wanted & WEIGHTING_PLOTS else ())
    cur, pt, clipped = batch.evaluate(tyre, settings.use_mode, settings.limits,
                                      quantities, point=("point", 0),
                                      point_names=point_names, inputs=inputs)
    evaluations = 1
    if baseline_samples is None:
        if tyre is baseline:
            baseline_samples = cur
        else:
            base_batch = Batch()
            _add_blocks(base_batch, sw, point, settings, fz0, ranges, blocks, frozenset(),
                        all_ellipse_rows=False, pressure=pressure)
            baseline_samples = base_batch.evaluate(baseline, settings.use_mode,
                                                   settings.limits, CURVE_QUANTITIES,
                                                   inputs=inputs)[0]
            evaluations = 2
    base = baseline_samples

    out: dict[str, Plot] = {}
    for key in wanted & CURVE_PLOTS.keys():
        c = CURVE_PLOTS[key]
        families = _family_series(cur, c.block, c.quantity, settings, fz0, ranges["gamma"],
                                  camber="camber" in c.families,
                                  pressure=pressure) if c.families else []
        out[key] = _curve_plot(key, c, sw, cur, base, families)
    if wanted & WEIGHTING_PLOTS:  # G_xα, G_yκ with their construction (one module)
        from explorer.weighting_view import with_construction

        for key, x_name in (("Gxa_alpha", "alpha_s"), ("Gyk_kappa", "kappa_s")):
            if key in out and x_name in cur[PLOT_BLOCKS[key]]:
                out[key] = with_construction(out[key], pt, cur[PLOT_BLOCKS[key]][x_name])
    for key in ("Fy_Fx", "Fy_Fx_alpha"):
        if key in wanted:
            out[key] = _ellipse_plot(sw, cur, base, pt, families=True, key=key)
    if wanted & {"teach_Fy", "teach_t"}:
        teach_fy, teach_t = _teaching_plot(sw, cur, base, pt)
        out.update({p.key: p for p in (teach_fy, teach_t) if p.key in wanted})
    if "teach_Fx" in wanted:
        out["teach_Fx"] = _teaching_fx_plot(sw, cur, base, pt)
    if "teach_Mz" in wanted:
        out["teach_Mz"] = _mz_parts_plot(sw, cur, base, combined_mode(tyre, settings))
    transient = [k for k in PLOT_KEYS if k in wanted and PLOT_BLOCKS[k] == "transient"]
    if transient:
        from explorer.transient_view import transient_plots

        out.update(transient_plots(tyre, baseline, point, settings, transient,
                                   comparison, comparison_label))
    if "sens" in wanted:
        from explorer.sensitivity import fan_plot

        out["sens"] = fan_plot(tyre, baseline, point, settings, settings.sensitivity_key,
                               settings.sensitivity_plot, comparison, comparison_label)
    if "play" in wanted:
        from explorer.playground import playground_plot

        play = playground_plot(settings.playground, settings.playground_previous)
        if comparison is not None:  # said where the user looks, not silently left out
            play = replace(play, title=f"{play.title} · {PLAYGROUND_NO_B}")
        out["play"] = play
    if comparison is not None:
        if comparison_samples is None:
            comp_batch = Batch()
            _add_blocks(comp_batch, sw, point, settings, fz0, ranges, blocks, frozenset(),
                        all_ellipse_rows=False, pressure=pressure_of(comparison, point))
            samples, comp_pt, _ = comp_batch.evaluate(
                comparison, settings.use_mode, settings.limits, CURVE_QUANTITIES,
                point=("point", 0), point_names=OUTPUT_QUANTITIES,
                inputs=model_inputs(comparison, point, settings))
            comparison_samples = (samples, comp_pt)
            evaluations += 1
        # (the transient and sensitivity plots drew B themselves; the playground has none)
        out = {key: _with_comparison(plot, comparison_samples[0], comparison_label)
               if PLOT_BLOCKS[key] not in OWN_BLOCKS else plot for key, plot in out.items()}
    return CurveSet(
        plots={key: out[key] for key in PLOT_KEYS if key in out},
        point=pt,
        clipped=clipped,
        evaluations=evaluations,
        baseline_samples=baseline_samples,
        comparison_samples=comparison_samples,
    )


# What B draws on a teaching plot: ((its pure-slip block, the sweep that is it when the
# point has no other slip), quantity); as the builders _teaching_plot, _teaching_fx_plot
# and _mz_parts_plot read them.
TEACHING_COMPARISON: Mapping[str, tuple[tuple[str, str], str]] = MappingProxyType({
    "teach_Fy": (("teach", "alpha"), "Fy"), "teach_t": (("teach", "alpha"), "t"),
    "teach_Fx": (("teachx", "kappa"), "Fx"), "teach_Mz": (("teach", "alpha"), "Mz")})


def _with_comparison(plot: Plot, comp, label: str) -> Plot:
    """The plot with the comparison tyre's curve drawn after the baseline (see module)."""
    if plot.parametric:  # Fy–Fx: B's current row is one more NaN-separated block
        block = PLOT_SPECS[plot.key].block
        return _append_parametric(plot, comp[block]["Fx"], comp[block]["Fy"], label,
                                  "comparison", after="baseline")
    spec = PLOT_SPECS[plot.key]
    if spec.quantity:
        y = comp[spec.block][spec.quantity]
        if spec.scale != 1.0:
            y = y * spec.scale
    else:  # the teaching plots: B's own pure-slip curve of the plot's quantity
        blocks, quantity = TEACHING_COMPARISON[plot.key]
        y = comp[blocks[0] if blocks[0] in comp else blocks[1]][quantity]
    series = list(plot.series)
    at = next((i + 1 for i, s in enumerate(series) if s.role == "baseline"), 0)
    series.insert(at, Series(label, "comparison", y))
    return replace(plot, series=tuple(series))


def nice_range(lo: float, hi: float, current: tuple[float, float] | None = None,
               *, margin: float = 0.08) -> tuple[float, float]:
    """A y range holding [lo, hi] with a margin, rounded to 1-2-5 steps, with hysteresis.

    The current range is kept while the data still fills more than half of it and lies
    inside it, so the axes do not jump while a slider is dragged.
    """
    if not (math.isfinite(lo) and math.isfinite(hi)):
        lo, hi = 0.0, 1.0
    if hi < lo:
        lo, hi = hi, lo
    span = hi - lo
    if span <= 1e-12 * max(abs(lo), abs(hi), 1e-12):
        # A flat curve: ±10 % around it, or ±1 around zero (an output the USE_MODE masks)
        half = abs(hi) * 0.1 if abs(hi) > 1e-9 else 1.0
        lo, hi, span = lo - half, hi + half, 2 * half
    if current is not None:
        c_lo, c_hi = current
        if c_lo <= lo and hi <= c_hi and span >= 0.5 * (c_hi - c_lo):
            return current
    lo_m, hi_m = lo - margin * span, hi + margin * span
    step = _nice_step((hi_m - lo_m) / 8.0)
    out_lo = math.floor(lo_m / step) * step
    out_hi = math.ceil(hi_m / step) * step
    if lo >= 0.0 and out_lo < 0.0 and lo < 0.25 * span:
        out_lo = 0.0  # a quantity that is never negative keeps zero as its floor
    return (float(out_lo), float(out_hi))


def _nice_step(raw: float) -> float:
    exponent = math.floor(math.log10(raw))
    base = raw / 10.0**exponent
    for nice in (1.0, 2.0, 2.5, 5.0, 10.0):
        if base <= nice:
            return nice * 10.0**exponent
    return 10.0 ** (exponent + 1)
