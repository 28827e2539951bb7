"""Time integration of the rigid-ring model: a second-order exponential scheme (ETD2RK).

Why a fixed-step exponential scheme rather than ``solve_ivp``: the model couples lightly
damped belt modes (40–75 Hz, which the results are about) with very stiff, heavily damped
ones (contact patch 200–400 Hz, contact slip with time constants σc/V down to fractions of
a millisecond at speed). With A ≈ ∂f/∂y and the rest N(y, t) = f(y, t) − A·y, the step of
Cox & Matthews (2002, "ETD2RK")

    a      = y(n) + h·φ1(hA)·f(y(n), t)
    y(n+1) = a + h·φ2(hA)·(N(a, t + h) − N(y(n), t)),   φ1(z) = (eᶻ−1)/z, φ2(z) = (eᶻ−1−z)/z²,

is exact for the linear part — the belt modes ring at their true frequency and damping
whatever the step, the stiff modes are integrated stably — and second order for the rest
(road input, load-dependent springs, slip forces). Each step costs two evaluations of the
float-only right-hand side and two small matrix-vector products; A (a numerical Jacobian)
and the φ matrices are rebuilt only when the operating point has moved — the load, slip
or contact state — which keeps 1 s of rolling over a cleat far below real time. The slip
forces are refreshed on their own criterion (:mod:`models.swift.slip`). The step follows
from the speed so that the road input is resolved (:func:`step_size`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from itertools import chain

import numpy as np

from models.swift.model import INDEX, OUTPUTS, STATES, SwiftModel

# Typical magnitudes of the states, for the finite-difference steps of the Jacobian.
SCALES = {name: 1e-3 for name in STATES} | {
    "theta": 1.0, "omega": 10.0, "v_bx": 0.1, "v_bz": 0.1, "v_btheta": 1.0, "v_rx": 0.1,
    "v_axle": 0.1, "a": 0.05, "v_by": 0.1, "v_bgamma": 1.0, "v_bpsi": 1.0, "v_ry": 0.1,
    "v_rpsi": 1.0,
}  # fmt: skip
_SCALE = np.array([SCALES[name] for name in STATES])
# Largest step [s], and the road length a step may cover [m] (resolves the basic curve).
MAX_STEP = 1.0e-3
ROAD_PER_STEP = 5.0e-3
# Rebuild A when the load left [0.7, 1.3]·(load at A) ± 100 N, contact was lost or made,
# or the contact relaxation length σc = m·a left [0.75, 1.33]·(σc at A): beyond that the
# stiff contact modes of A (slip relaxation V/σc, the slip damping on the patch) could be
# off by a factor the scheme no longer tolerates (it needs 0 < λ/λ_A < 2).
A_LOAD_BAND = (0.3, 100.0)
A_RELAXATION_BAND = (0.75, 1.0 / 0.75)
# Long steps (Integrator.run) need the basic curve level over the follower's reach: half
# the follower spacing for up to LONG_STEP_CONTACT times the present contact length, plus
# LONG_STEP_MARGIN [m], beyond where the belt centre travels during the step.
LONG_STEP_CONTACT = 2.0
LONG_STEP_MARGIN = 0.01
LONG_STEP_MAX = 1.0e-3  # [s]
# Step halving: the ETD2RK correction (y(n+1) − a) must stay below ERROR_SCALE times the
# typical magnitude of each state (SCALES), else the step is halved, at most MAX_HALVINGS
# times. Calibrated so that 10 m/s over the 10 mm cleat needs no halving, and lift-off and
# touch-down at 20–40 m/s get it.
ERROR_SCALE = 0.05
MAX_HALVINGS = 3
# Where the correction of a long step (level road) is below QUIET_FRACTION of the
# tolerance (the ringing has died out), the next QUIET_STEPS long steps leave the second
# stage out (exponential Euler, one right-hand side per step); any refresh of the slip
# forces or of A, or a change of step, ends this.
QUIET_FRACTION = 0.01
QUIET_STEPS = 4
LONG_STEP_RATIO = 2  # at most this many fine steps in one long step


def as_array(values: Iterable[float], count: int) -> np.ndarray:
    """``count`` floats as an array (np.fromiter: for lists of Python floats about twice
    as fast as np.asarray, which first discovers their type and shape)."""
    return np.fromiter(values, dtype=float, count=count)


def long_step_ticks(h: float, every: int) -> int:
    """The long step in fine steps: the largest divisor k ≤ LONG_STEP_RATIO of ``every``
    with k·h ≤ LONG_STEP_MAX."""
    best = 1
    for k in range(1, min(every, LONG_STEP_RATIO) + 1):
        if every % k == 0 and k * h <= LONG_STEP_MAX * (1 + 1e-9):
            best = k
    return best


def step_size(speed: float, output_interval: float) -> float:
    """The fixed step: ≤ MAX_STEP, ≤ ROAD_PER_STEP/V, and an integer fraction of the output."""
    h = min(MAX_STEP, ROAD_PER_STEP / max(abs(speed), 1e-9), output_interval)
    return output_interval / math.ceil(output_interval / h - 1e-9)


def numerical_jacobian(rhs: Callable, t: float, y: Sequence[float] | np.ndarray, *,
                       frozen: Sequence[int] = (), central: bool = False,
                       f0: Sequence[float] | None = None) -> np.ndarray:
    """∂f/∂y by finite differences of ``rhs(t, y)``; ``frozen`` columns/rows are zero.

    ``f0``: ``rhs(t, y)`` when the caller has it already (forward differences).
    """
    y = np.asarray(y, dtype=float)
    n = y.size
    steps = 1e-6 * (_SCALE[:n] + np.abs(y))
    h = steps.tolist()
    base = y.tolist()
    skip = sorted(set(frozen))
    moved = [i for i in range(n) if i not in skip]
    # f(y) first (the right-hand side's probe then ends at the last column, as it did)
    at_y = None if central else as_array(rhs(t, base) if f0 is None else f0, n)
    zero = [0.0] * n

    def rows(sign: float) -> np.ndarray:
        """Row i: f at y + sign·h_i·e_i (zero for frozen i)."""
        out = [zero] * n
        for i in moved:
            probe = base.copy()
            probe[i] += sign * h[i]
            out[i] = rhs(t, probe)
        return as_array(chain.from_iterable(out), n * n).reshape(n, n)

    up = rows(1.0)
    if central:
        down = rows(-1.0)
        A = ((up - down) / (2.0 * steps)[:, None]).T
    else:
        assert at_y is not None
        A = ((up - at_y) / steps[:, None]).T
    A[:, skip] = 0.0
    A[skip, :] = 0.0
    return np.ascontiguousarray(A)


def phi_matrices(A: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(e^{hA}, h·φ1(hA), h·φ2(hA)) by scaling and squaring.

    Taylor series at h/2^s with ‖(h/2^s)·A‖ ≤ 1/2, then s doublings with
    e^{2Z} = (e^Z)², φ1(2Z) = φ1(Z)·(e^Z + I)/2 and φ2(2Z) = (2·φ2(Z) + φ1(Z)²)/4.
    """
    n = A.shape[0]
    norm = float(np.max(np.sum(np.abs(A), axis=1))) * h if n else 0.0
    s = max(0, math.ceil(math.log2(norm / 0.5))) if norm > 0.5 else 0
    hs = h / 2.0**s
    Z = hs * A
    eye = np.eye(n)
    # φ1(Z) = Σ Z^k/(k+1)!, φ2(Z) = Σ Z^k/(k+2)!  (‖Z‖ ≤ 1/2: 14 terms reach 1e-17)
    # (ndarray.dot and in-place sums: the same arithmetic as @ and +, fewer temporaries)
    term = eye.copy()
    phi1 = eye.copy()
    phi2 = eye / 2.0
    scaled = np.empty_like(eye)
    for k in range(1, 15):
        term = term.dot(Z)
        phi1 += np.divide(term, math.factorial(k + 1), out=scaled)
        phi2 += np.divide(term, math.factorial(k + 2), out=scaled)
    E = eye + Z.dot(phi1)
    P1, P2 = hs * phi1, hs * phi2  # h·φ(hA) at the small step
    for _ in range(s):
        P2 += P1.dot(P1) / (2.0 * hs)
        P1 = P1.dot(E + eye)
        E = E.dot(E)
        hs *= 2.0
    return E, P1, P2


class Integrator:
    """ETD2RK on a :class:`SwiftModel`, recording at a fixed output interval."""

    def __init__(self, model: SwiftModel, h: float, coarse: int = 1) -> None:
        self.model = model
        self.h = h
        self.coarse = max(int(coarse), 1)  # long step = coarse·h where the road is level
        self.jacobian_updates = 0
        self.long_steps = 0
        self.steps = 0
        self.rejected = 0
        self.single_stage = 0
        self.guard_masks = np.zeros(0, dtype=np.int64)  # per output sample, set by run()
        self._A: np.ndarray | None = None
        self._matrices: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        self._at = (math.nan, math.nan)  # (load, σc) where A was built

    def _step_matrices(self, level: int) -> tuple[np.ndarray, np.ndarray]:
        """(P1, [Q | P2]) for the step h·2^−level (level −1: the long step), cached."""
        found = self._matrices.get(level)
        if found is None:
            A = self._A
            assert A is not None  # (set before any step)
            h = self.coarse * self.h if level < 0 else self.h / 2**level
            with np.errstate(over="ignore", invalid="ignore"):
                _, P1, P2 = phi_matrices(A, h)
                Q = P1 - P2 - P2 @ A @ P1  # y(n+1) = y(n) + Q·f(y(n)) + P2·f(a)
            if not (np.all(np.isfinite(P1)) and np.all(np.isfinite(Q))):
                raise FloatingPointError(
                    "SWIFT integration: the linearised model grows faster than the step can "
                    f"follow (step {h:.3g} s); the state left the model's range")
            found = self._matrices[level] = (P1, np.hstack([Q, P2]))
        return found

    def update_matrix(self, t: float, y: Sequence[float],
                      f: Sequence[float] | None = None) -> None:
        """Rebuild A at (t, y) (``f``: the right-hand side there, if known); the step
        matrices follow on demand."""
        model = self.model
        self._A = numerical_jacobian(model.rhs, t, y, frozen=model.frozen(), f0=f)
        self._matrices = {}
        self._at = (model.probe[0], model.probe[3])
        self.jacobian_updates += 1

    def run(self, y0: Sequence[float] | np.ndarray, t0: float, n_out: int, every: int) -> tuple[
            np.ndarray, np.ndarray, np.ndarray]:
        """Integrate from (t0, y0); record ``n_out`` samples, one every ``every`` steps.

        Returns (t, states, outputs) arrays of shapes (n_out,), (n_out, states),
        (n_out, outputs); :attr:`guard_masks` holds, per sample, the bits of the guards
        (:mod:`models.swift.guards`) that acted since the sample before.

        Steps: the basic step h; twice as long (``coarse``·h) where the basic curve under
        the follower is level for the whole step (:data:`LONG_STEP_MARGIN` around it) —
        the road input is then constant and ETD2RK exact for the linear part; and halved
        down to h/2^MAX_HALVINGS where the second-order correction of ETD2RK (its
        embedded error estimate against exponential Euler) exceeds :data:`ERROR_SCALE`
        — at lift-off and touch-down, where the right-hand side changes abruptly.
        """
        model, h = self.model, self.h
        rhs, slip, probe = model.rhs, model.slip, model.probe
        refresh = slip.refresh
        isfinite = math.isfinite
        rel, absolute = A_LOAD_BAND
        s_lo, s_hi = A_RELAXATION_BAND
        inv_tol = 1.0 / (ERROR_SCALE * _SCALE)
        y = np.asarray(y0, dtype=float).copy()
        ys = y.tolist()  # the state as floats, for the right-hand side
        # the samples, collected in lists (cheaper than writing array rows one by one)
        times: list[float] = []
        states: list[np.ndarray] = []
        outputs: list[list[float]] = []
        size = y.size
        out = [0.0] * len(OUTPUTS)
        hits = model.guard_hits
        hits[:] = [False] * len(hits)  # marks left by the steady-state search
        masks = np.zeros(n_out, dtype=np.int64)
        deepest = MAX_HALVINGS
        unit = h / 2**deepest  # time is counted in the smallest step
        fine = 2**deepest  # units per basic step
        out_units = every * fine
        total = (n_out - 1) * out_units
        coarse = self.coarse
        long_units = coarse * fine
        level_road = model.level_between
        rig, p = model.rig, model.p
        V, x0, i_a, i_bx = rig.speed, rig.x0, INDEX["a"], INDEX["rho_bx"]
        q_limp1, q_limp2 = p.q_limp1, p.q_limp2
        k = 0
        n = 0
        depth = 0  # present halving depth; relaxes back one level per accepted step
        quiet = 0  # steps that may leave out the second stage (see QUIET_FRACTION)
        last = 0  # level of the previous step
        steps = long_steps = rejected = single_stage = 0
        matrices = self._matrices  # the step matrices of the present A (by level)
        while True:
            t = t0 + n * unit
            record = out if n % out_units == 0 else None
            f = rhs(t, ys, record)
            Fn, kappa, alpha, sigma = probe
            pt, tol = slip.point, slip.tol  # SlipForces.stale, inline; no force off the road
            if (pt[0] != pt[0] or ((Fn > 0.0 or pt[0] > 0.0) and (
                    abs(Fn - pt[0]) > tol[0] or abs(kappa - pt[1]) > tol[1]
                    or abs(alpha - pt[2]) > tol[2]))):
                refresh(Fn, kappa, alpha)
                f = rhs(t, ys, record)
                quiet = 0
            Fa, sa = self._at  # is A stale? (inline for speed)
            if (Fa != Fa or (Fn > 0.0) != (Fa > 0.0) or abs(Fn - Fa) > rel * Fa + absolute
                    or not sa * s_lo < sigma < sa * s_hi):
                self.update_matrix(t, ys, f)
                matrices = self._matrices
                quiet = 0
            if record is not None:
                times.append(t)
                states.append(y)  # (never changed in place: a new array every step)
                outputs.append(out.copy())
                if True in hits:
                    masks[k] = sum(1 << i for i, hit in enumerate(hits) if hit)
                    hits[:] = [False] * len(hits)
                k += 1
            if n == total:
                break
            fn = as_array(f, size)
            # after halving, lengthen again by one level once aligned to the longer step
            lvl = depth
            if lvl > 0 and n % (fine >> (lvl - 1)) == 0:
                lvl -= 1
            if lvl == 0 and coarse > 1 and n % long_units == 0 and n + long_units <= total:
                a_max = LONG_STEP_CONTACT * ys[i_a]
                reach = q_limp1 * a_max + q_limp2 * a_max * a_max + LONG_STEP_MARGIN
                xb = x0 + V * t + ys[i_bx]
                if level_road(xb - reach, xb + V * coarse * h + reach):
                    lvl = -1
            if quiet and lvl == last == -1:
                # the last corrections were negligible: exponential Euler alone
                P1, _ = matrices.get(lvl) or self._step_matrices(lvl)
                units = long_units if lvl < 0 else fine >> lvl
                y = y + P1.dot(fn)  # (ndarray.dot: the same product as @, less overhead)
                quiet -= 1
                single_stage += 1
            else:
                while True:
                    P1, QP2 = matrices.get(lvl) or self._step_matrices(lvl)
                    units = long_units if lvl < 0 else fine >> lvl
                    a = y + P1.dot(fn)
                    fa = rhs(t + units * unit, a.tolist())
                    y_new = y + QP2.dot(as_array(chain(f, fa), 2 * size))
                    if lvl >= deepest:
                        break
                    # the ETD2RK correction (against exponential Euler) in tolerances
                    # (max and min of a list: cheaper than two numpy reductions)
                    d = ((a - y_new) * inv_tol).tolist()
                    err = max(max(d), -min(d))
                    if err <= 1.0:
                        if err < QUIET_FRACTION and lvl < 0:
                            quiet = QUIET_STEPS
                        break
                    rejected += 1
                    lvl = lvl + 1 if lvl >= 0 else 0
                y = y_new
            last = lvl
            depth = lvl if lvl > 0 else 0
            steps += 1
            if lvl < 0:
                long_steps += 1
            n += units
            ys = y.tolist()
            if not isfinite(sum(ys)):
                raise FloatingPointError(f"SWIFT integration diverged at t = {t:.6f} s")
        self.steps += steps
        self.long_steps += long_steps
        self.rejected += rejected
        self.single_stage += single_stage
        self.guard_masks = masks
        n_outputs = len(OUTPUTS)
        return (np.array(times), np.array(states),
                as_array(chain.from_iterable(outputs), k * n_outputs).reshape(k, n_outputs))


def steady_state(model: SwiftModel, y0: Sequence[float] | np.ndarray, t: float = 0.0, *,
                 tol: float = 1e-9, max_iter: int = 40) -> np.ndarray:
    """Newton on f(y) = 0 (rim angle excluded, held states kept) with MF refreshes.

    Every iteration rebuilds the slip-force expansion at the current state, so the
    converged state is a steady state of the exact Magic Formula. The road is taken as it
    is under the wheel at time ``t``. ``model.steady_residual`` is set to the largest
    remaining derivative scaled by its state's magnitude (≈ 0 when converged).
    """
    rhs, slip, probe = model.rhs, model.slip, model.probe
    y = np.asarray(y0, dtype=float).copy()
    held = set(model.frozen()) | {INDEX["theta"]}
    free = np.array([i for i in range(len(STATES)) if i not in held])
    scale = _SCALE[free]
    for _ in range(max_iter):
        rhs(t, y.tolist())
        slip.refresh(probe[0], probe[1], probe[2])
        f_all = rhs(t, y.tolist())
        f = np.asarray(f_all)[free]
        A = numerical_jacobian(rhs, t, y, frozen=sorted(held), f0=f_all)[np.ix_(free, free)]
        step = np.linalg.lstsq(A * scale, -f, rcond=1e-12)[0] * scale
        # damp steps that would move a deflection by more than 5 mm at once
        limit = np.max(np.abs(step) / (5.0 * scale))
        if limit > 1.0:
            step /= limit
        y[free] += step
        if np.all(np.abs(step) <= tol * (scale + np.abs(y[free]))):
            break
    rhs(t, y.tolist())
    slip.refresh(probe[0], probe[1], probe[2])
    f = np.asarray(rhs(t, y.tolist()))[free]
    model.steady_residual = float(np.max(np.abs(f) / (scale * 1e3))) if f.size else 0.0
    return y
